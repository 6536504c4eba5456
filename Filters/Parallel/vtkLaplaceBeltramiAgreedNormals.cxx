// SPDX-License-Identifier: BSD-3-Clause
// Agreed normals: the normals of a piece's points computed on the piece and made to agree across
// the pieces, as the serial run's on the whole cloud (AgreedNormals: the Consistent orientation
// by whole-piece flips along a spanning tree of the pieces from the one holding the highest
// point, the Centroid orientation from the whole cloud's centroid, GlobalCentroid), and their
// hand-over to the filter's run on the piece (TakeNormals).
#include "vtkLaplaceBeltramiPiece.h"


#include <algorithm>
#include <deque>

namespace vtkLaplaceBeltramiMPI
{
namespace detail
{
namespace
{
// The centroid of the whole cloud's distinct points (the serial Centroid orientation's centre:
// the mean of the points the normals are computed on) in the frame of the piece's geometry `g`:
// each rank adds its owned distinct points, and the ranks' sums are added in rank order, so
// every rank has the same centre. Collective.
Eigen::Vector3d GlobalCentroid(const Piece& piece, const internals::Geometry& g)
{
  Eigen::MatrixXd mine = Eigen::MatrixXd::Zero(4, 1); // the coordinates' sums, the count
  if (piece.Owned > 0)
  {
    const lbo::Points& points = g.Cloud->GetPoints();
    for (lbo::Index d = 0; d < g.Size(); ++d)
    {
      if (piece.ExtendedOwner[g.Map().Source[d]] == piece.Rank)
      {
        mine.topRows(3) += points.col(d) + g.Center;
        mine(3, 0) += 1.0;
      }
    }
  }
  const Eigen::MatrixXd sum = SumOverRanks(mine);
  const Eigen::Vector3d center = sum.topRows(3) / std::max(1.0, sum(3, 0));
  return piece.Owned > 0 ? Eigen::Vector3d(center - g.Center) : center;
}
}

void AgreedNormals(vtkAlgorithm* self, const Piece& piece, bool ghosts, lbo::Normals& normals)
{
  // The filter's normal settings (the defaults, consistent orientation, but for the Normals
  // filter's own).
  lbo::NormalOptions options = Settings(self).Normals;
  if (options.Orientation == lbo::NormalOrientation::Centroid)
  {
    options.Center = GlobalCentroid(piece, piece.Cloud);
  }
  const vtkIdType m = static_cast<vtkIdType>(piece.ExtendedGid.size());
  normals = lbo::Normals::Zero(3, m);
  if (piece.Owned > 0)
  {
    const Scope scope(0.0, piece.Center);
    normals = lbo::ExpandColumns(piece.Cloud.Cloud->ComputeNormals(options), piece.Cloud.Map());
  }
  const bool agree = options.Orientation == lbo::NormalOrientation::Consistent;
  if (!agree && !ghosts)
  {
    return; // each normal's sign is its own (None) or set by the global centroid
  }
  lbo::Normals owned(3, piece.Owned);
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    owned.col(i) = normals.col(piece.OwnedAt[i]);
  }
  // The owners' normals at the piece's points.
  const Eigen::MatrixXd theirs = GhostValues(piece, owned.transpose());
  std::vector<int> flip(piece.Size, 1);
  if (agree)
  {
    // Agreement: this piece's normals at its ghosts within 3 r_k of its owned points' cells
    // against their owners' normals.
    Stage(self, "orientation of the pieces", 0.03);
    std::vector<double> agreement(piece.Size, 0.0), all(piece.Size * piece.Size, 0.0);
    const std::vector<char> near = NearOwnedCells(piece);
    for (vtkIdType e = 0; e < m; ++e)
    {
      const int owner = piece.ExtendedOwner[e];
      if (owner != piece.Rank && near[e])
      {
        agreement[owner] += normals.col(e).dot(theirs.row(e).transpose());
      }
    }
    piece.Controller->AllGather(agreement.data(), all.data(), piece.Size);
    // The seed: the highest owned point of all (ties: the lowest global id), as in serial.
    double top[3] = { -VTK_DOUBLE_MAX, 0.0, 0.0 };
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      double x[3];
      OwnedPoint(piece, i, x);
      if (x[2] > top[0] || (x[2] == top[0] && static_cast<double>(piece.Gid[i]) < top[1]))
      {
        top[0] = x[2];
        top[1] = static_cast<double>(piece.Gid[i]);
      }
    }
    top[2] = piece.Rank;
    std::vector<double> tops(3 * piece.Size);
    piece.Controller->AllGather(top, tops.data(), 3);
    int root = 0;
    for (int r = 1; r < piece.Size; ++r)
    {
      if (tops[3 * r] > tops[3 * root] ||
        (tops[3 * r] == tops[3 * root] && tops[3 * r + 1] < tops[3 * root + 1]))
      {
        root = r;
      }
    }
    // Flips along a breadth-first spanning tree of the pieces that share points.
    std::fill(flip.begin(), flip.end(), 0);
    std::deque<int> queue{ root };
    flip[root] = 1;
    while (!queue.empty())
    {
      const int r = queue.front();
      queue.pop_front();
      for (int s = 0; s < piece.Size; ++s)
      {
        const double w = all[r * piece.Size + s] + all[s * piece.Size + r];
        if (!flip[s] && w != 0.0)
        {
          flip[s] = w > 0.0 ? flip[r] : -flip[r];
          queue.push_back(s);
        }
      }
    }
    for (int& f : flip)
    {
      f = f == 0 ? 1 : f; // a piece sharing no point with the others keeps its orientation
    }
  }
  for (vtkIdType e = 0; e < m; ++e)
  {
    const int owner = piece.ExtendedOwner[e];
    if (owner == piece.Rank || ghosts)
    {
      normals.col(e) = flip[owner] * theirs.row(e).transpose();
    }
  }
  // A far (detached) point: the normal of its nearest kept point, as its owner has it (the piece
  // may hold that point's neighbourhood apart from the rest, oriented on its own).
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    if (piece.Regions.Far[i])
    {
      const lbo::PointMap& map = piece.Cloud.Map();
      const vtkIdType e = piece.OwnedAt[i];
      const vtkIdType t = map.Source[map.Target[e]];
      normals.col(e) = flip[piece.ExtendedOwner[t]] * theirs.row(t).transpose();
    }
  }
}

void TakeNormals(Piece& piece, const lbo::Normals& normals)
{
  piece.Cloud.Normals = lbo::GatherColumns(normals, piece.Cloud.Map());
  piece.Cloud.NormalsComputed = true;
}
}
}
