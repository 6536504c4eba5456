// SPDX-License-Identifier: BSD-3-Clause
// The filters on a cloud distributed over the MPI ranks (run by mpiexec with 1, 2 and 3 ranks):
// on every rank's owned points the distributed results must equal those of the serial run on
// the whole cloud. Round-off is all that may differ (the pieces take the serial coordinates and
// order, and the per-point arrays come out equal bit for bit, but a sum over a piece's own order
// would be allowed), so the bounds are round-off bounds: 1e-12 relative for
// the point arrays (the target; the sums behind them have at most a few hundred terms of
// the array's magnitude, each rounded at 1.1e-16) and 1e-9 for the eigenvalues (the eigensolvers'
// residual tolerance 1e-10 bounds the Ritz values' error by its square times the spectrum's
// scale; 1e-9 relative is the target). Eigenvectors are compared as subspaces of each
// eigenvalue cluster (degenerate on the sphere: any basis of the subspace is right) and, for
// simple eigenvalues, as vectors with the serial sign convention; their error is bounded by the
// residual tolerance over the relative gap to the rest of the spectrum, here 1e-10 / 1e-3 = 1e-7.
// Reconstruction (computed bases, and the Eigenvectors output's) is compared on the owned points
// with a bound derived from the measured agreement of the two bases (see ReconstructionBound);
// so are SpectralFilter (LowPass on computed bases, Heat and BandGain on the Eigenvectors
// output's; SpectralBound) and Signatures (computed, and on the Eigenvectors output's;
// DiagonalBound), whose sums over the points must be reduced over the ranks. SpectralFilter's
// Implicit method (a distributed factorization of the whole cloud's A + t S) is compared with a
// worst-case round-off bound from the serial operator (ImplicitBound), GeodesicDistance with the
// issue's 1e-12 relative target (CheckGeodesic).
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiDistribute.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiGeodesicDistance.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#include "vtkLaplaceBeltramiReconstruction.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "../Cxx/TestLaplaceBeltramiCloud.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDummyController.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace
{
vtkMPIController* Controller = nullptr;

double AllMax(double v)
{
  double r = v;
  Controller->AllReduce(&v, &r, 1, vtkCommunicator::MAX_OP);
  return r;
}

double AllSum(double v)
{
  double r = v;
  Controller->AllReduce(&v, &r, 1, vtkCommunicator::SUM_OP);
  return r;
}

// z = 0.3 sin(2x) cos(2y) over [-1, 1]^2, n jittered grid points: a surface with a boundary.
vtkSmartPointer<vtkPolyData> MakeOpenSurface(int side)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < side; ++i)
  {
    for (int j = 0; j < side; ++j)
    {
      const double x = -1.0 + 2.0 * (i + 0.5 + jitter(rng)) / side;
      const double y = -1.0 + 2.0 * (j + 0.5 + jitter(rng)) / side;
      points->InsertNextPoint(x, y, 0.3 * std::sin(2.0 * x) * std::cos(2.0 * y));
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

// n random points on the unit sphere, four times denser around the north pole than the south:
// the density 1 + 1.5 (1 + z) by rejection.
vtkSmartPointer<vtkPolyData> MakeNonUniform(vtkIdType n)
{
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  while (points->GetNumberOfPoints() < n)
  {
    double x = normal(rng), y = normal(rng), z = normal(rng);
    const double r = std::sqrt(x * x + y * y + z * z);
    x /= r;
    y /= r;
    z /= r;
    if (uniform(rng) * 4.0 < 1.0 + 1.5 * (1.0 + z))
    {
      points->InsertNextPoint(x, y, z);
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

// The 2000-point sphere as a scan gives it: exact copies of 60 of its points (10 of them twice),
// copies of 20 others 1e-9 away (within the 1e-6 spacings that make points coincide), all
// appended after the sphere, so that a copy's global id is far from its original's; and 2
// isolated points at three times the radius, detached as outliers.
vtkSmartPointer<vtkPolyData> MakeScanLike()
{
  vtkSmartPointer<vtkPolyData> cloud = MakeSphereCloud(2000);
  vtkPoints* points = cloud->GetPoints();
  vtkDataArray* tag = cloud->GetPointData()->GetArray("Tag");
  auto copy = [&](vtkIdType i, double offset)
  {
    double x[3];
    points->GetPoint(i, x);
    x[0] += offset;
    points->InsertNextPoint(x);
    tag->InsertNextTuple1(tag->GetTuple1(i));
  };
  for (vtkIdType i = 0; i < 60; ++i)
  {
    copy(7 + 33 * i, 0.0);
  }
  for (vtkIdType i = 0; i < 10; ++i)
  {
    copy(7 + 33 * i, 0.0);
  }
  for (vtkIdType i = 0; i < 20; ++i)
  {
    copy(20 + 97 * i, 1e-9);
  }
  points->InsertNextPoint(3.0, 0.0, 0.0);
  points->InsertNextPoint(0.0, -3.0, 0.0);
  tag->InsertNextTuple1(-1.0);
  tag->InsertNextTuple1(-1.0);
  return cloud;
}

// This rank's points of `cloud` with their arrays, global ids i: the points i with
// rankOf(i) = rank.
vtkSmartPointer<vtkPolyData> Pieces(vtkPolyData* cloud, const std::function<int(vtkIdType)>& rankOf)
{
  const int rank = Controller->GetLocalProcessId();
  vtkNew<vtkIdList> mine;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    if (rankOf(i) == rank)
    {
      mine->InsertNextId(i);
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  cloud->GetPoints()->GetPoints(mine, points);
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  piece->SetPoints(points);
  piece->GetPointData()->CopyAllocate(cloud->GetPointData(), mine->GetNumberOfIds());
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(mine->GetNumberOfIds());
  std::iota(to->begin(), to->end(), vtkIdType(0));
  piece->GetPointData()->CopyData(cloud->GetPointData(), mine, to);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalPointIds");
  for (vtkIdType k = 0; k < mine->GetNumberOfIds(); ++k)
  {
    ids->InsertNextValue(mine->GetId(k));
  }
  piece->GetPointData()->SetGlobalIds(ids);
  return piece;
}

// Pieces that interleave over the whole cloud (point i on rank i % ranks), so that every group
// of coincident points of MakeScanLike is split over the ranks.
vtkSmartPointer<vtkPolyData> Interleaved(vtkPolyData* cloud)
{
  const int ranks = Controller->GetNumberOfProcesses();
  return Pieces(cloud, [ranks](vtkIdType i) { return static_cast<int>(i % ranks); });
}

// With more than one rank, the last rank holds only the copies of MakeScanLike (its points from
// 2000 on, the outliers included) and the others the sphere, interleaved: the last rank holds
// no row of the distributed solves (its copies' groups are represented elsewhere, its outliers
// detached).
vtkSmartPointer<vtkPolyData> CopiesApart(vtkPolyData* cloud)
{
  const int ranks = Controller->GetNumberOfProcesses();
  return Pieces(cloud, [ranks](vtkIdType i)
    { return ranks == 1 ? 0 : i >= 2000 ? ranks - 1 : static_cast<int>(i % (ranks - 1)); });
}

// Adds "Source" = 1 at points 0 and n / 2, else 0, for the geodesic distance.
void AddSources(vtkPolyData* cloud)
{
  vtkNew<vtkDoubleArray> source;
  source->SetName("Source");
  source->SetNumberOfTuples(cloud->GetNumberOfPoints());
  source->Fill(0.0);
  source->SetValue(0, 1.0);
  source->SetValue(cloud->GetNumberOfPoints() / 2, 1.0);
  cloud->GetPointData()->AddArray(source);
}

// Adds the scalar "F" = x y + z^2 for the operator.
void AddFunction(vtkPolyData* cloud)
{
  vtkNew<vtkDoubleArray> f;
  f->SetName("F");
  f->SetNumberOfTuples(cloud->GetNumberOfPoints());
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double x[3];
    cloud->GetPoint(i, x);
    f->SetValue(i, x[0] * x[1] + x[2] * x[2]);
  }
  cloud->GetPointData()->AddArray(f);
}

struct Results
{
  vtkSmartPointer<vtkPointSet> Normals, Areas, Operator, Eigen, Reconstruction, FromEigen;
  // Normals oriented away from the cloud's centroid (the centre reduced over the ranks).
  vtkSmartPointer<vtkPointSet> CentroidNormals;
  // Area elements on the Normals output (the input's normals taken), and the operator without
  // its smoothing (one ghost layer for the normals and the cells).
  vtkSmartPointer<vtkPointSet> AreasOnNormals, Unsmoothed;
  // SpectralFilter: LowPass (defaults) on computed bases; Heat (default Time: the median
  // spacing) and BandGain (defaults) on the Eigenvectors output's. Signatures: computed, and on
  // the Eigenvectors output's.
  vtkSmartPointer<vtkPointSet> LowPass, Heat, Band, Signatures, SignaturesFromEigen;
  // SpectralFilter's Implicit method (Heat, default Time: 10 h^2 from the median spacing) in
  // one step and in three (one factorization for all).
  vtkSmartPointer<vtkPointSet> Implicit, Implicit3;
  // GeodesicDistance from the points where "Source" is nonzero.
  vtkSmartPointer<vtkPointSet> Geodesic;
};

vtkSmartPointer<vtkPointSet> Filter(vtkDataObject* input, int bases, int transfer)
{
  vtkNew<vtkLaplaceBeltramiSpectralFilter> filter;
  filter->SetInputData(input);
  filter->SetNumberOfBases(bases);
  filter->SetTransfer(transfer);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  filter->Update();
  return vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
}

vtkSmartPointer<vtkPointSet> Implicit(vtkDataObject* input, int steps)
{
  vtkNew<vtkLaplaceBeltramiSpectralFilter> filter;
  filter->SetInputData(input);
  filter->SetMethodToImplicit();
  filter->SetTransferToHeat();
  filter->SetImplicitSteps(steps);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  filter->Update();
  return vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
}

vtkSmartPointer<vtkPointSet> Geodesic(vtkDataObject* input)
{
  vtkNew<vtkLaplaceBeltramiGeodesicDistance> filter;
  filter->SetInputData(input);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Source");
  filter->Update();
  return vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
}

vtkSmartPointer<vtkPointSet> Signatures(vtkDataObject* input, int pairs)
{
  vtkNew<vtkLaplaceBeltramiSignatures> signatures;
  signatures->SetInputData(input);
  signatures->SetNumberOfEigenpairs(pairs);
  signatures->SetNumberOfTimes(8);
  signatures->SetNumberOfEnergies(8);
  signatures->SetNumberOfGPSComponents(pairs);
  signatures->Update();
  return vtkPointSet::SafeDownCast(signatures->GetOutputDataObject(0));
}

// Reconstruction of the points and of "F" from `bases` eigenvectors of `input` (computed, or
// the input's Eigenvector_ arrays when it has them).
vtkSmartPointer<vtkPointSet> Reconstruct(vtkDataObject* input, int bases)
{
  vtkNew<vtkLaplaceBeltramiReconstruction> reconstruction;
  reconstruction->SetInputData(input);
  reconstruction->SetNumberOfBases(bases);
  reconstruction->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  reconstruction->Update();
  return vtkPointSet::SafeDownCast(reconstruction->GetOutputDataObject(0));
}

Results RunAll(vtkDataObject* cloud, int pairs)
{
  Results r;
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetInputData(cloud);
  normals->Update();
  r.Normals = vtkPointSet::SafeDownCast(normals->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiNormals> centroid;
  centroid->SetInputData(cloud);
  centroid->SetOrientationToCentroid();
  centroid->Update();
  r.CentroidNormals = vtkPointSet::SafeDownCast(centroid->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputData(cloud);
  areas->Update();
  r.Areas = vtkPointSet::SafeDownCast(areas->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiAreaElements> onNormals;
  onNormals->SetInputData(r.Normals);
  onNormals->Update();
  r.AreasOnNormals = vtkPointSet::SafeDownCast(onNormals->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiOperator> unsmoothed;
  unsmoothed->SetInputData(cloud);
  unsmoothed->SetSmoothing(false);
  unsmoothed->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  unsmoothed->Update();
  r.Unsmoothed = vtkPointSet::SafeDownCast(unsmoothed->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiOperator> op;
  op->SetInputData(cloud);
  op->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  op->Update();
  r.Operator = vtkPointSet::SafeDownCast(op->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(cloud);
  eigen->SetNumberOfEigenpairs(pairs);
  eigen->Update();
  r.Eigen = vtkPointSet::SafeDownCast(eigen->GetOutputDataObject(0));
  r.Reconstruction = Reconstruct(cloud, pairs);
  r.FromEigen = Reconstruct(r.Eigen, pairs);
  r.LowPass = Filter(cloud, pairs, vtkLaplaceBeltramiSpectralFilter::LowPass);
  r.Heat = Filter(r.Eigen, pairs, vtkLaplaceBeltramiSpectralFilter::Heat);
  r.Band = Filter(r.Eigen, pairs, vtkLaplaceBeltramiSpectralFilter::BandGain);
  r.Signatures = Signatures(cloud, pairs);
  r.SignaturesFromEigen = Signatures(r.Eigen, pairs);
  r.Implicit = Implicit(cloud, 1);
  r.Implicit3 = Implicit(cloud, 3);
  r.Geodesic = Geodesic(cloud);
  return r;
}

// max over owned points |distributed - serial| / max |serial| of the array (all components).
double ArrayDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name, bool& missing)
{
  vtkDataArray* s = serial->GetPointData()->GetArray(name);
  vtkDataArray* d = piece->GetPointData()->GetArray(name);
  auto* ids = vtkIdTypeArray::SafeDownCast(piece->GetPointData()->GetGlobalIds());
  int bad = !s || (piece->GetNumberOfPoints() > 0 && (!d || !ids));
  bad = static_cast<int>(AllMax(bad));
  if (bad)
  {
    missing = true;
    return 1.0;
  }
  double scale = 0.0, diff = 0.0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < s->GetNumberOfComponents(); ++c)
    {
      scale = std::max(scale, std::abs(s->GetComponent(i, c)));
    }
  }
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    const vtkIdType g = ids->GetValue(i);
    for (int c = 0; c < s->GetNumberOfComponents(); ++c)
    {
      diff = std::max(diff, std::abs(d->GetComponent(i, c) - s->GetComponent(g, c)));
    }
  }
  return AllMax(diff) / (scale > 0.0 ? scale : 1.0);
}

// G = V_s^T A V_d for the eigenvectors first ... first + m - 1 (m x m, row-major, [a * m + b]
// = sum_i A_i h^s_{first+a}(i) h^d_{first+b}(i)), over the owned points, summed over the ranks.
std::vector<double> Overlap(vtkPointSet* serial, vtkPointSet* distributed, int first, int m)
{
  auto* ids = vtkIdTypeArray::SafeDownCast(distributed->GetPointData()->GetGlobalIds());
  vtkDataArray* area = distributed->GetPointData()->GetArray("AreaElement");
  std::vector<double> overlap(m * m, 0.0), all(m * m, 0.0);
  for (int a = 0; a < m; ++a)
  {
    char sname[32];
    std::snprintf(sname, sizeof(sname), "Eigenvector_%03d", first + a);
    vtkDataArray* s = serial->GetPointData()->GetArray(sname);
    for (int b = 0; b < m; ++b)
    {
      char dname[32];
      std::snprintf(dname, sizeof(dname), "Eigenvector_%03d", first + b);
      vtkDataArray* d = distributed->GetPointData()->GetArray(dname);
      for (vtkIdType i = 0; s && d && ids && area && i < distributed->GetNumberOfPoints(); ++i)
      {
        overlap[a * m + b] +=
          area->GetComponent(i, 0) * s->GetComponent(ids->GetValue(i), 0) * d->GetComponent(i, 0);
      }
    }
  }
  Controller->AllReduce(overlap.data(), all.data(), m * m, vtkCommunicator::SUM_OP);
  return all;
}

// The sine of the largest principal angle between the spans of the serial and distributed
// eigenvectors 0 ... m-1 (both A-orthonormal): ||(I - P_s) V_d||_A <= ||A^1/2 (V_d - V_s G)||_F,
// computed from differences, without the cancellation of 1 - cos^2. Any basis of a complete
// eigenvalue cluster spans the same space, so this is small only when m ends at a cluster edge.
double SubspaceSine(vtkPointSet* serial, vtkPointSet* distributed, int m)
{
  const std::vector<double> g = Overlap(serial, distributed, 0, m);
  auto* ids = vtkIdTypeArray::SafeDownCast(distributed->GetPointData()->GetGlobalIds());
  vtkDataArray* area = distributed->GetPointData()->GetArray("AreaElement");
  std::vector<vtkDataArray*> s(m), d(m);
  bool have = ids && area;
  for (int k = 0; k < m; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    s[k] = serial->GetPointData()->GetArray(name);
    d[k] = distributed->GetPointData()->GetArray(name);
    have = have && s[k] && d[k];
  }
  double sum = 0.0;
  for (vtkIdType i = 0; have && i < distributed->GetNumberOfPoints(); ++i)
  {
    for (int b = 0; b < m; ++b)
    {
      double e = d[b]->GetComponent(i, 0);
      for (int a = 0; a < m; ++a)
      {
        e -= s[a]->GetComponent(ids->GetValue(i), 0) * g[a * m + b];
      }
      sum += area->GetComponent(i, 0) * e * e;
    }
  }
  const bool unusable = AllMax(!have && distributed->GetNumberOfPoints() > 0) > 0.0;
  return unusable ? 1.0 : std::sqrt(AllSum(sum));
}

// max over owned points and components of |distributed - serial| of the points (name null) or
// of a point array, absolute; 1e300 when missing.
double AbsoluteDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name)
{
  auto* ids = vtkIdTypeArray::SafeDownCast(piece->GetPointData()->GetGlobalIds());
  vtkDataArray* s = name ? serial->GetPointData()->GetArray(name) : serial->GetPoints()->GetData();
  vtkDataArray* d = name ? piece->GetPointData()->GetArray(name)
                         : (piece->GetPoints() ? piece->GetPoints()->GetData() : nullptr);
  if (AllMax(!s || (piece->GetNumberOfPoints() > 0 && (!d || !ids))))
  {
    return 1e300;
  }
  double diff = 0.0;
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < s->GetNumberOfComponents(); ++c)
    {
      diff = std::max(
        diff, std::abs(d->GetComponent(i, c) - s->GetComponent(ids->GetValue(i), c)));
    }
  }
  return AllMax(diff);
}

// The bound on |r_d(i) - r_s(i)| (each owned point and component) of the reconstruction of a
// function f from m bases, with |f_i - c| <= range for the centre c the filter subtracts (the
// same in both runs) and X = range sqrt(sum A):
// - the bases: r - c = P (f - c) with P the A-orthogonal projector on their span, so
//   ||r_d - r_s||_A <= ||P_d - P_s||_A ||f - c||_A <= sine X, and one point's value is at most
//   the A-norm over sqrt(A_i): sine X / sqrt(min A) (the smallest positive A: a point without
//   area takes another's values);
// - round-off in each run: the coefficients are sums of N terms (error <= N u ||f - c||_A, the
//   bases being A-normalised) and the values sums of m (error <= m u hmax |c_k|), so at most
//   m hmax (N + m) u X per run (hmax the largest |h_k(i)|), twice;
// - the areas' measured difference dA changes a coefficient by at most (dA / min A) X.
double ReconstructionBound(vtkPointSet* serialEigen, int m, double sine, double areaDifference,
  double range)
{
  vtkDataArray* area = serialEigen->GetPointData()->GetArray("AreaElement");
  const vtkIdType n = serialEigen->GetNumberOfPoints();
  double total = 0.0, smallest = 1e300, hmax = 0.0;
  for (vtkIdType i = 0; area && i < n; ++i)
  {
    total += area->GetComponent(i, 0);
    // Positive areas only: see Scales.
    const double a = area->GetComponent(i, 0);
    smallest = a > 0.0 ? std::min(smallest, a) : smallest;
  }
  for (int k = 0; k < m; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    vtkDataArray* h = serialEigen->GetPointData()->GetArray(name);
    for (vtkIdType i = 0; h && i < n; ++i)
    {
      hmax = std::max(hmax, std::abs(h->GetComponent(i, 0)));
    }
  }
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  const double x = range * std::sqrt(total);
  return x * (sine / std::sqrt(smallest) + 2.0 * m * hmax * static_cast<double>(n + m) * u +
               m * hmax * areaDifference / smallest);
}

// A field-data array of `object` as a vector (empty when missing).
std::vector<double> FieldValues(vtkPointSet* object, const char* name)
{
  std::vector<double> v;
  vtkDataArray* a =
    object ? vtkDataArray::SafeDownCast(object->GetFieldData()->GetAbstractArray(name)) : nullptr;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    v.push_back(a->GetComponent(i, 0));
  }
  return v;
}

// The measured agreement of the serial and distributed eigenvectors 0 ... m-1 of the
// Eigenvectors outputs, from which the bounds below follow: G = V_s^T A V_d (Overlap), and the
// distributed basis V_d = V_s G + E with E A-orthogonal to the serial span, ||E||_A <= sine
// (SubspaceSine). With a weight matrix W = diag(w_k), V_d W V_d^T - V_s W V_s^T =
// V_s (G W G^T - W) V_s^T + V_s G W E^T + E W G^T V_s^T + E W E^T: within the span only the
// measured rotation G matters (nothing when W is constant on every cluster that G mixes, which
// needs m at a cluster edge), outside it the sine.
struct Agreement
{
  int M = 0;
  std::vector<double> G;
  double Sine = 1.0;

  // ||G W G^T - W||_F for the weights w (w_k for k < M).
  double Rotation(const std::vector<double>& w) const
  {
    double sum = 0.0;
    for (int a = 0; a < this->M; ++a)
    {
      for (int b = 0; b < this->M; ++b)
      {
        double e = a == b ? -w[a] : 0.0;
        for (int k = 0; k < this->M; ++k)
        {
          e += this->G[a * this->M + k] * w[k] * this->G[b * this->M + k];
        }
        sum += e * e;
      }
    }
    return std::sqrt(sum);
  }
};

// Sizes of the serial Eigenvectors output used by the bounds: N, min A, sum A, the largest
// |h_k(i)| (hmax) and the largest row norm rho = max_i (sum_k h_k(i)^2)^1/2.
struct BasisScales
{
  vtkIdType N = 0;
  double MinArea = 1e300, TotalArea = 0.0, HMax = 0.0, Rho = 0.0;
};

BasisScales Scales(vtkPointSet* serialEigen, int m)
{
  BasisScales b;
  vtkDataArray* area = serialEigen->GetPointData()->GetArray("AreaElement");
  b.N = serialEigen->GetNumberOfPoints();
  std::vector<double> rows(b.N, 0.0);
  for (vtkIdType i = 0; area && i < b.N; ++i)
  {
    b.TotalArea += area->GetComponent(i, 0);
    // A detached outlier has no area and its distinct point's values, a coincident point its
    // group's values and a share of its mass: the smallest positive area bounds every value.
    const double a = area->GetComponent(i, 0);
    b.MinArea = a > 0.0 ? std::min(b.MinArea, a) : b.MinArea;
  }
  for (int k = 0; k < m; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    vtkDataArray* h = serialEigen->GetPointData()->GetArray(name);
    for (vtkIdType i = 0; h && i < b.N; ++i)
    {
      const double v = h->GetComponent(i, 0);
      b.HMax = std::max(b.HMax, std::abs(v));
      rows[i] += v * v;
    }
  }
  for (double r : rows)
  {
    b.Rho = std::max(b.Rho, std::sqrt(r));
  }
  return b;
}

// The bound on |f'_d(i) - f'_s(i)| of SpectralFilter (each owned point and component), with
// D = diag(T_k - T_inf) the serial transfer less the gain beyond the basis (f' = T_inf f +
// V D V^T A f) and |f_i - c| <= range, X = range sqrt(sum A), as for ReconstructionBound:
// - the bases: ||V_d D V_d^T A f - V_s D V_s^T A f||_A <= (||G D G^T - D|| + (2 sine + sine^2)
//   max |D|) X, plus max |dD| X for the distributed transfer's own difference dD (from its
//   eigenvalues, measured), and one point's value is at most that over sqrt(min A);
// - round-off and the areas' difference dA as in ReconstructionBound, times max |D|, and the
//   T_inf f term's rounding 2 u range.
double SpectralBound(const Agreement& agreement, const BasisScales& b,
  const std::vector<double>& d, double dD, double areaDifference, double range)
{
  const int m = agreement.M;
  double dmax = 0.0;
  for (double v : d)
  {
    dmax = std::max(dmax, std::abs(v));
  }
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  const double x = range * std::sqrt(b.TotalArea);
  const double s = agreement.Sine;
  return x *
      ((agreement.Rotation(d) + (2.0 * s + s * s) * dmax + dD) / std::sqrt(b.MinArea) +
        dmax * (2.0 * m * b.HMax * static_cast<double>(b.N + m) * u +
                 m * b.HMax * areaDifference / b.MinArea)) +
    2.0 * u * range;
}

// The bound on |s_d(i) - s_s(i)| of a signature s(i) = sum_k w_k h_k(i)^2 (HKS, WKS, and the
// squared norm of the GPS, w_k = 1 / lambda_k), each owned point: the weights' rotation term
// rho^2 ||G W G^T - W|| (rows of V_s are at most rho long), the part outside the serial span
// max |w| (2 rho sine / sqrt(min A) + sine^2 / min A) (a row of E is at most ||E||_A /
// sqrt(min A)), the distributed weights' own difference rho^2 dW (measured), and the rounding of
// the m-term sums, 2 m u rho^2 max |w| per run.
double DiagonalBound(
  const Agreement& agreement, const BasisScales& b, const std::vector<double>& w, double dW)
{
  double wmax = 0.0;
  for (double v : w)
  {
    wmax = std::max(wmax, std::abs(v));
  }
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  const double s = agreement.Sine, rho = b.Rho;
  return rho * rho * agreement.Rotation(w) +
    wmax * (2.0 * rho * s / std::sqrt(b.MinArea) + s * s / b.MinArea) + rho * rho * dW +
    4.0 * agreement.M * u * rho * rho * wmax;
}

// max over owned points of |d - s| of component c of a point array (column `c`), or of the
// squared norm of all its components (c < 0); 1e300 when missing.
double ColumnDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name, int c)
{
  auto* ids = vtkIdTypeArray::SafeDownCast(piece->GetPointData()->GetGlobalIds());
  vtkDataArray* s = serial->GetPointData()->GetArray(name);
  vtkDataArray* d = piece->GetPointData()->GetArray(name);
  if (AllMax(!s || (piece->GetNumberOfPoints() > 0 &&
                     (!d || !ids || d->GetNumberOfComponents() != s->GetNumberOfComponents()))))
  {
    return 1e300;
  }
  auto value = [c](vtkDataArray* a, vtkIdType i)
  {
    if (c >= 0)
    {
      return a->GetComponent(i, c);
    }
    double sum = 0.0;
    for (int j = 0; j < a->GetNumberOfComponents(); ++j)
    {
      sum += a->GetComponent(i, j) * a->GetComponent(i, j);
    }
    return sum;
  };
  double diff = 0.0;
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    diff = std::max(diff, std::abs(value(d, i) - value(s, ids->GetValue(i))));
  }
  return AllMax(diff);
}

// The largest relative difference of two field-data arrays (over max |serial|), the largest
// over the ranks holding the distributed one; 1 when the sizes differ.
double FieldDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name)
{
  const std::vector<double> s = FieldValues(serial, name), d = FieldValues(piece, name);
  double diff = 0.0, scale = 0.0;
  for (double v : s)
  {
    scale = std::max(scale, std::abs(v));
  }
  if (piece->GetNumberOfPoints() > 0)
  {
    if (s.size() != d.size() || s.empty())
    {
      diff = 1.0;
    }
    for (std::size_t k = 0; diff < 1.0 && k < s.size(); ++k)
    {
      diff = std::max(diff, std::abs(d[k] - s[k]) / (scale > 0.0 ? scale : 1.0));
    }
  }
  return AllMax(diff);
}

// SpectralFilter and Signatures on the owned points against serial, within the bounds derived
// from the measured agreement of the bases (the Eigenvectors outputs'). Prints the largest
// differences and the bounds.
bool CheckSpectral(const char* shape, const Results& serial, const Results& distributed, int m,
  double diagonal, double fRange, double areaDifference)
{
  const int rank = Controller->GetLocalProcessId();
  Agreement agreement;
  agreement.M = m;
  agreement.G = Overlap(serial.Eigen, distributed.Eigen, 0, m);
  agreement.Sine = SubspaceSine(serial.Eigen, distributed.Eigen, m);
  const BasisScales b = Scales(serial.Eigen, m);
  bool ok = true;

  // SpectralFilter: the filtered points (range: the diagonal, as for the reconstruction),
  // F_Filtered and the Displacement (which moves as the points do).
  double worstRatio = 0.0, worstPoints = 0.0, worstF = 0.0, worstTransfer = 0.0;
  for (const auto& [s, d, beyond] :
    { std::make_tuple(serial.LowPass, distributed.LowPass, 0.0),
      std::make_tuple(serial.Heat, distributed.Heat, 0.0),
      std::make_tuple(serial.Band, distributed.Band, 1.0) })
  {
    // The transfers must agree as the eigenvalues do: T's relative slope lambda |T'| is at
    // most pi (1 + w) / (4 w) = 2.4 for the default taper w = 0.5 (times |G - 1| = 1 for the
    // band), and 1/e for the heat (whose time, from the median spacing, is the same in both
    // runs), so within 2.4 times the eigenvalues' 1e-9.
    const double transferDifference = FieldDifference(s, d, "TransferFunction");
    const double valueDifference = FieldDifference(s, d, "FilterEigenvalues");
    worstTransfer = std::max(worstTransfer, transferDifference);
    std::vector<double> t = FieldValues(s, "TransferFunction");
    const std::vector<double> td = FieldValues(d, "TransferFunction");
    double dD = 0.0;
    for (std::size_t k = 0; k < t.size() && k < td.size(); ++k)
    {
      dD = std::max(dD, std::abs(td[k] - t[k]));
    }
    dD = AllMax(dD);
    t.resize(m, 0.0);
    for (double& v : t)
    {
      v -= beyond;
    }
    const double pointBound = SpectralBound(agreement, b, t, dD, areaDifference, diagonal);
    const double fBound = SpectralBound(agreement, b, t, dD, areaDifference, fRange);
    const double points = AbsoluteDifference(s, d, nullptr);
    const double f = AbsoluteDifference(s, d, "F_Filtered");
    const double displacement = AbsoluteDifference(s, d, "Displacement");
    const double passed = AbsoluteDifference(s, d, "F");
    bool missing = false;
    const double relative = ArrayDifference(s, d, "F_Filtered", missing);
    ok = ok && !missing;
    worstPoints = std::max(worstPoints, points);
    worstF = std::max(worstF, f);
    worstRatio = std::max(
      { worstRatio, points / pointBound, displacement / pointBound, f / fBound });
    ok = ok && points <= pointBound && displacement <= pointBound && f <= fBound &&
      passed == 0.0 && transferDifference <= 2.4e-9 && valueDifference <= 1e-9;
    if (rank == 0)
    {
      std::printf("%-12s ranks %d, SpectralFilter %s: points %.2e (bound %.2e), F_Filtered %.2e "
                  "(bound %.2e; relative %.2e), Displacement %.2e, passed F %.2e, "
                  "TransferFunction %.2e, FilterEigenvalues %.2e\n",
        shape, Controller->GetNumberOfProcesses(),
        beyond > 0.0 ? "BandGain" : (s == serial.Heat ? "Heat" : "LowPass"), points, pointBound, f,
        fBound, relative, displacement, passed, transferDifference, valueDifference);
    }
  }

  // Signatures: each HKS and WKS column, and the GPS's squared norm, within DiagonalBound, with
  // the weights recomputed from the serial and distributed eigenvalues and the recorded times
  // and energies (whose own difference, with the eigenvalues', makes dW).
  const std::vector<double> sv = FieldValues(serial.Eigen, "Eigenvalues");
  std::vector<double> dv = FieldValues(distributed.Eigen, "Eigenvalues");
  if (static_cast<int>(sv.size()) != m)
  {
    return false;
  }
  if (dv.size() != sv.size())
  {
    dv = sv; // a rank without points: its values do not enter (dW is the largest over ranks)
  }
  int first = 0;
  while (first < m && !(sv[first] > 1e-8 * sv[m - 1]))
  {
    ++first;
  }
  double worstHKS = 0.0, worstWKS = 0.0, worstGPS = 0.0, worstSignatureRatio = 0.0;
  double worstParameters = 0.0;
  for (const auto& [s, d] : { std::make_pair(serial.Signatures, distributed.Signatures),
         std::make_pair(serial.SignaturesFromEigen, distributed.SignaturesFromEigen) })
  {
    const std::vector<double> times = FieldValues(s, "HeatKernelTimes");
    std::vector<double> dtimes = FieldValues(d, "HeatKernelTimes");
    const std::vector<double> energies = FieldValues(s, "WaveKernelEnergies");
    std::vector<double> denergies = FieldValues(d, "WaveKernelEnergies");
    const std::vector<double> sigma = FieldValues(s, "WaveKernelSigma");
    std::vector<double> dsigma = FieldValues(d, "WaveKernelSigma");
    const bool have = d->GetNumberOfPoints() > 0;
    if (!have)
    {
      dtimes = times;
      denergies = energies;
      dsigma = sigma;
    }
    const double parameters = std::max({ FieldDifference(s, d, "HeatKernelTimes"),
      FieldDifference(s, d, "WaveKernelEnergies"), FieldDifference(s, d, "WaveKernelSigma") });
    worstParameters = std::max(worstParameters, parameters);
    const bool sizes = times.size() == 8 && dtimes.size() == 8 && energies.size() == 8 &&
      denergies.size() == 8 && sigma.size() == 1 && dsigma.size() == 1;
    if (AllMax(sizes ? 0.0 : 1.0) > 0.0) // on every rank alike: the loop below is collective
    {
      ok = false;
      continue;
    }
    // The weights of column j of every signature, serial and distributed.
    auto weights = [&](const std::vector<double>& values, const std::vector<double>& t,
                     const std::vector<double>& e, double sg, int kind, int j)
    {
      std::vector<double> w(m, 0.0);
      if (kind == 0)
      {
        for (int k = 0; k < m; ++k)
        {
          w[k] = std::exp(-t[j] * std::max(0.0, values[k]));
        }
        return w;
      }
      double sum = 0.0;
      for (int k = first; k < m; ++k)
      {
        const double x = e[j] - std::log(values[k]);
        w[k] = kind == 1 ? std::exp(-x * x / (2.0 * sg * sg)) : 1.0 / values[k];
        sum += w[k];
      }
      for (int k = first; kind == 1 && k < m; ++k)
      {
        w[k] /= sum;
      }
      return w;
    };
    const char* names[3] = { "HeatKernelSignature", "WaveKernelSignature",
      "GlobalPointSignature" };
    for (int kind = 0; kind < 3; ++kind)
    {
      for (int j = 0; j < (kind < 2 ? 8 : 1); ++j)
      {
        const std::vector<double> w = weights(sv, times, energies, sigma[0], kind, j);
        const std::vector<double> wd = weights(dv, dtimes, denergies, dsigma[0], kind, j);
        double dW = 0.0;
        for (int k = 0; have && k < m; ++k)
        {
          dW = std::max(dW, std::abs(wd[k] - w[k]));
        }
        dW = AllMax(dW);
        const double bound = DiagonalBound(agreement, b, w, dW);
        const double diff = ColumnDifference(s, d, names[kind], kind < 2 ? j : -1);
        double& worst = kind == 0 ? worstHKS : (kind == 1 ? worstWKS : worstGPS);
        worst = std::max(worst, diff);
        worstSignatureRatio = std::max(worstSignatureRatio, diff / bound);
        ok = ok && diff <= bound;
      }
    }
    ok = ok && parameters <= 1e-9 && AbsoluteDifference(s, d, "F") == 0.0;
    // Relative to each array's largest value, for the record (the GPS components themselves are
    // unique only for simple eigenvalues, so they are printed, not checked).
    bool missing = false;
    const double hks = ArrayDifference(s, d, names[0], missing);
    const double wks = ArrayDifference(s, d, names[1], missing);
    const double gps = ArrayDifference(s, d, names[2], missing);
    ok = ok && !missing;
    if (rank == 0)
    {
      std::printf("%-12s ranks %d, Signatures (%s): relative differences HKS %.2e, WKS %.2e, GPS "
                  "components %.2e\n",
        shape, Controller->GetNumberOfProcesses(),
        s == serial.Signatures ? "computed" : "from Eigenvectors", hks, wks, gps);
    }
  }
  if (rank == 0)
  {
    std::printf("%-12s ranks %d, %d eigenpairs: sine %.2e, ||G G^T - I|| %.2e; SpectralFilter: "
                "largest difference / bound %.2e, TransferFunction %.2e; Signatures: HKS %.2e, "
                "WKS %.2e, |GPS|^2 %.2e (largest difference / bound %.2e), times and energies "
                "%.2e\n",
      shape, Controller->GetNumberOfProcesses(), m, agreement.Sine,
      agreement.Rotation(std::vector<double>(m, 1.0)), worstRatio, worstTransfer, worstHKS,
      worstWKS, worstGPS, worstSignatureRatio, worstParameters);
  }
  return ok;
}

// The bound on |r_d(i) - r_s(i)| (each owned point, one column f of the functions) of the
// Implicit method's `steps` backward-Euler steps y_{j+1} = M^-1 A y_j, M = A + tau S, from the
// serial operator (S, A: `exported`):
// - a solve with the symmetric factorization of M (CHOLMOD in serial; MUMPS's Cholesky in the
//   distributed run, or SuperLU_dist's LU, whose static pivoting on this diagonally dominant
//   M-matrix is the same elimination as LDL^T) leaves a residual rho = A y_j - M y_{j+1} with |rho| <= gamma |R^T| |R|
//   |y| (Higham, Thm 10.4, gamma = gamma_{3n+1}), and (|R^T| |R|)_pq <= sqrt(M_pp M_qq) by
//   Cauchy-Schwarz (R^T R = M), so |rho_p| <= gamma sqrt(M_pp) sum_q sqrt(M_qq) |y_q|, and
//   |y_q| <= range: M^-1 A is non-negative with unit row sums (M 1 = A 1), a maximum principle;
// - the distributed operator's own round-off difference, taken as the measured relative area
//   difference delta for every entry of M, adds delta (|M| 1)_p range to its residual;
// - a residual rho moves y by M^-1 rho, whose A-norm is at most ||A^-1/2 rho|| (A^1/2 M^-1 A^1/2
//   has norm <= 1 as S >= 0), and one point's value by at most that over sqrt(min A); M^-1 A is a
//   contraction in the A-norm, so the steps' errors add up;
// - the heat times' measured relative difference dt moves the result by at most
//   dt ||f||_A / sqrt(min A) (d/dt of (1 + t lambda / m)^-m is at most 1 / t);
// - adding the centre back and the subtraction of the Displacement: 2 u |x| each run.
double ImplicitBound(vtkPointSet* exported, int steps, double time, double areaDifference,
  double timeDifference, double range, double magnitude)
{
  auto* offsets = vtkIdTypeArray::SafeDownCast(
    exported->GetFieldData()->GetAbstractArray("StiffnessRowOffsets"));
  auto* columns =
    vtkIdTypeArray::SafeDownCast(exported->GetFieldData()->GetAbstractArray("StiffnessColumns"));
  auto* values =
    vtkDataArray::SafeDownCast(exported->GetFieldData()->GetAbstractArray("StiffnessValues"));
  // The operator's rows are the distinct points (coincident points one row), with these masses.
  vtkDataArray* area =
    vtkDataArray::SafeDownCast(exported->GetFieldData()->GetAbstractArray("StiffnessMass"));
  const vtkIdType n = area ? area->GetNumberOfTuples() : 0;
  if (!offsets || !columns || !values || !area || offsets->GetNumberOfTuples() != n + 1)
  {
    return 0.0; // fails the comparison
  }
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  const double gamma = (3.0 * n + 1.0) * u / (1.0 - (3.0 * n + 1.0) * u);
  const double tau = time / steps;
  std::vector<double> diagonal(n, 0.0), absolute(n, 0.0);
  double minArea = 1e300, totalArea = 0.0, delta = 0.0, sumRoots = 0.0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const double a = area->GetComponent(p, 0);
    minArea = std::min(minArea, a);
    totalArea += a;
    diagonal[p] = a;
    absolute[p] = a;
    for (vtkIdType e = offsets->GetValue(p); e < offsets->GetValue(p + 1); ++e)
    {
      const double v = tau * values->GetComponent(e, 0);
      absolute[p] += std::abs(v);
      diagonal[p] += columns->GetValue(e) == p ? v : 0.0;
    }
    sumRoots += std::sqrt(diagonal[p]);
  }
  delta = areaDifference / minArea;
  double sum = 0.0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const double serial = gamma * std::sqrt(diagonal[p]) * sumRoots * range;
    const double distributed = serial + delta * absolute[p] * range;
    sum += (serial + distributed) * (serial + distributed) / area->GetComponent(p, 0);
  }
  return steps * std::sqrt(sum / minArea) +
    timeDifference * range * std::sqrt(totalArea / minArea) + 4.0 * u * magnitude;
}

// SpectralFilter's Implicit method on the owned points against serial: the points, F_Filtered
// and the Displacement within ImplicitBound, the heat time (10 h^2: h a distance between
// points rounded at u |x| after the pieces' centring, so within 4 u D / h relative, D the
// diagonal, twice for h^2), the passed arrays unchanged. Prints the differences.
bool CheckImplicit(const char* shape, vtkPointSet* exported, const Results& serial,
  const Results& distributed, double diagonal)
{
  bool ok = true;
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  double bounds[6];
  exported->GetBounds(bounds);
  double pointRange = 0.0, magnitude = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    pointRange = std::max({ pointRange, bounds[2 * d + 1] - bounds[2 * d], std::abs(bounds[2 * d]),
      std::abs(bounds[2 * d + 1]) });
    magnitude = std::max({ magnitude, std::abs(bounds[2 * d]), std::abs(bounds[2 * d + 1]) });
  }
  vtkDataArray* f = exported->GetPointData()->GetArray("F");
  const double fRange = f ? std::max({ f->GetRange()[1] - f->GetRange()[0],
                              std::abs(f->GetRange()[0]), std::abs(f->GetRange()[1]) })
                          : 0.0;
  for (const auto& [steps, s, d] : { std::make_tuple(1, serial.Implicit, distributed.Implicit),
         std::make_tuple(3, serial.Implicit3, distributed.Implicit3) })
  {
    const std::vector<double> time = FieldValues(s, "HeatTime");
    const double timeDifference = FieldDifference(s, d, "HeatTime");
    const double areaDifference = AbsoluteDifference(s, d, "AreaElement");
    if (time.size() != 1)
    {
      return false;
    }
    const double h = std::sqrt(time[0] / 10.0);
    const double timeBound = 2.0 * 4.0 * u * diagonal / h;
    const double pointBound = ImplicitBound(
      exported, steps, time[0], areaDifference, timeDifference, pointRange, magnitude);
    const double fBound =
      ImplicitBound(exported, steps, time[0], areaDifference, timeDifference, fRange, fRange);
    const double points = AbsoluteDifference(s, d, nullptr);
    const double filtered = AbsoluteDifference(s, d, "F_Filtered");
    const double displacement = AbsoluteDifference(s, d, "Displacement");
    const double passed = AbsoluteDifference(s, d, "F");
    bool missing = false;
    const double relativePoints = points / pointRange;
    const double relativeF = ArrayDifference(s, d, "F_Filtered", missing);
    const double relativeDisplacement = ArrayDifference(s, d, "Displacement", missing);
    ok = ok && !missing && points <= pointBound && displacement <= pointBound &&
      filtered <= fBound && passed == 0.0 && timeDifference <= timeBound;
    if (Controller->GetLocalProcessId() == 0)
    {
      std::printf("%-12s ranks %d, SpectralFilter Implicit, %d step(s): points %.2e (bound "
                  "%.2e; relative %.2e), F_Filtered %.2e (bound %.2e; relative %.2e), "
                  "Displacement %.2e (relative %.2e), passed F %.2e, HeatTime %.2e (bound %.2e)\n",
        shape, Controller->GetNumberOfProcesses(), steps, points, pointBound, relativePoints,
        filtered, fBound, relativeF, displacement, relativeDisplacement, passed, timeDifference,
        timeBound);
    }
  }
  return ok;
}

// GeodesicDistance on the owned points against serial: relative to the largest distance within
// the target 1e-12, not a derived bound (the unit field X = -grad u / |grad u| of the
// heat method has no finite round-off bound where the gradient vanishes, at the cut locus); the
// heat time as in CheckImplicit (t = TimeFactor h^2, h within 4 u D / h relative), the source
// array passed through unchanged.
bool CheckGeodesic(
  const char* shape, const Results& serial, const Results& distributed, double diagonal)
{
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  vtkPointSet* s = serial.Geodesic;
  vtkPointSet* d = distributed.Geodesic;
  const std::vector<double> time = FieldValues(s, "HeatTime");
  if (time.size() != 1)
  {
    return false;
  }
  const double timeDifference = FieldDifference(s, d, "HeatTime");
  const double timeBound = 2.0 * 4.0 * u * diagonal / std::sqrt(time[0]); // TimeFactor 1: h^2
  const double difference = AbsoluteDifference(s, d, "GeodesicDistance");
  bool missing = false;
  const double relative = ArrayDifference(s, d, "GeodesicDistance", missing);
  const double passed = AbsoluteDifference(s, d, "Source");
  const bool ok = !missing && passed == 0.0 && timeDifference <= timeBound && relative <= 1e-12;
  if (Controller->GetLocalProcessId() == 0)
  {
    std::printf("%-12s ranks %d, GeodesicDistance: %.2e (relative %.2e), passed Source %.2e, "
                "HeatTime %.2e (bound %.2e)\n",
      shape, Controller->GetNumberOfProcesses(), difference, relative, passed, timeDifference,
      timeBound);
  }
  return ok;
}

// Errors on distributed input stop every rank (none waits for another) with an empty output:
// SpectralFilter's Implicit method with a Transfer other than Heat, an empty band (decided from
// the whole cloud's eigenvalues, alike on every rank), Signatures' MinimumTime above
// MaximumTime.
bool CheckErrors(const char* shape, vtkPolyData* piece, vtkPointSet* eigen)
{
  vtkObject::GlobalWarningDisplayOff(); // the expected errors
  vtkNew<vtkLaplaceBeltramiSpectralFilter> implicit;
  implicit->SetInputData(piece);
  implicit->SetMethodToImplicit();
  implicit->SetTransferToLowPass();
  implicit->Update();
  vtkNew<vtkLaplaceBeltramiSpectralFilter> band;
  band->SetInputData(eigen);
  band->SetTransferToBandGain();
  band->SetBandLow(5.0);
  band->SetBandHigh(4.0);
  band->Update();
  vtkNew<vtkLaplaceBeltramiSignatures> times;
  times->SetInputData(eigen);
  times->SetMinimumTime(2.0);
  times->SetMaximumTime(1.0);
  times->Update();
  vtkObject::GlobalWarningDisplayOn();
  // Points in each output over all ranks.
  double points[3];
  int j = 0;
  for (vtkAlgorithm* a : { static_cast<vtkAlgorithm*>(implicit), static_cast<vtkAlgorithm*>(band),
         static_cast<vtkAlgorithm*>(times) })
  {
    auto* out = vtkPointSet::SafeDownCast(a->GetOutputDataObject(0));
    points[j++] = AllSum(out ? out->GetNumberOfPoints() : 1);
  }
  const bool ok = points[0] == 0.0 && points[1] == 0.0 && points[2] == 0.0;
  if (Controller->GetLocalProcessId() == 0)
  {
    std::printf("%-12s ranks %d: points out of Implicit LowPass %g, empty band %g, MinimumTime > "
                "MaximumTime %g (expected 0, 0, 0)\n",
      shape, Controller->GetNumberOfProcesses(), points[0], points[1], points[2]);
  }
  return ok;
}

// Reconstruction of an array that no piece has: the error comes after the distributed
// Eigenbasis filled the output, which must then be empty on every rank, as in serial.
bool CheckReconstructionError(const char* shape, vtkPointSet* eigen)
{
  vtkObject::GlobalWarningDisplayOff(); // the expected error
  vtkNew<vtkLaplaceBeltramiReconstruction> reconstruction;
  reconstruction->SetInputData(eigen);
  reconstruction->SetNumberOfBases(4);
  reconstruction->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "NoSuchArray");
  reconstruction->Update();
  vtkObject::GlobalWarningDisplayOn();
  auto* out = vtkPointSet::SafeDownCast(reconstruction->GetOutputDataObject(0));
  const double points = AllSum(out ? out->GetNumberOfPoints() : 1);
  if (Controller->GetLocalProcessId() == 0)
  {
    std::printf("%-12s ranks %d: points out of Reconstruction of a missing array %g (expected 0)\n",
      shape, Controller->GetNumberOfProcesses(), points);
  }
  return points == 0.0;
}

// ExportOperator on the pieces: each rank's rows of the whole cloud's S in global numbering
// (StiffnessFirstRow, the rows' points as global ids) must be the serial export's rows of the
// same points, entry by entry (1e-12 relative to the largest entry), with the same masses, and
// the ranks' rows together exactly the serial rows.
bool CheckExport(const char* shape, vtkPointSet* exported, vtkPolyData* piece)
{
  vtkNew<vtkLaplaceBeltramiOperator> op;
  op->SetInputData(piece);
  op->ExportOperatorOn();
  op->Update();
  auto* out = vtkPointSet::SafeDownCast(op->GetOutputDataObject(0));
  auto ids = [](vtkPointSet* o, const char* name)
  { return vtkIdTypeArray::SafeDownCast(o->GetFieldData()->GetAbstractArray(name)); };
  auto doubles = [](vtkPointSet* o, const char* name)
  { return vtkDataArray::SafeDownCast(o->GetFieldData()->GetAbstractArray(name)); };
  vtkIdTypeArray* so = ids(exported, "StiffnessRowOffsets");
  vtkIdTypeArray* sc = ids(exported, "StiffnessColumns");
  vtkIdTypeArray* sp = ids(exported, "StiffnessPointIds");
  vtkDataArray* sv = doubles(exported, "StiffnessValues");
  vtkDataArray* sm = doubles(exported, "StiffnessMass");
  const bool has = piece->GetNumberOfPoints() > 0;
  vtkIdTypeArray* dofs = has ? ids(out, "StiffnessRowOffsets") : nullptr;
  vtkIdTypeArray* dc = has ? ids(out, "StiffnessColumns") : nullptr;
  vtkIdTypeArray* dp = has ? ids(out, "StiffnessPointIds") : nullptr;
  vtkDataArray* dv = has ? doubles(out, "StiffnessValues") : nullptr;
  vtkDataArray* dm = has ? doubles(out, "StiffnessMass") : nullptr;
  vtkIdTypeArray* df = has ? ids(out, "StiffnessFirstRow") : nullptr;
  bool ok = so && sc && sp && sv && sm && (!has || (dofs && dc && dp && dv && dm && df));
  if (AllMax(ok ? 0.0 : 1.0) > 0.0)
  {
    if (Controller->GetLocalProcessId() == 0)
    {
      std::printf("%-12s ExportOperator on the pieces: arrays missing\n", shape);
    }
    return false;
  }
  // The global rows' points (every rank's StiffnessPointIds, in rank order).
  const int ranks = Controller->GetNumberOfProcesses();
  vtkIdType mine = dp ? dp->GetNumberOfTuples() : 0;
  std::vector<vtkIdType> counts(ranks), offsets(ranks, 0);
  Controller->AllGather(&mine, counts.data(), 1);
  vtkIdType total = 0;
  for (int r = 0; r < ranks; ++r)
  {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<vtkIdType> local(dp ? dp->GetPointer(0) : nullptr, dp ? dp->GetPointer(0) + mine : nullptr);
  std::vector<vtkIdType> rowPoint(total);
  Controller->AllGatherV(local.data(), rowPoint.data(), mine, counts.data(), offsets.data());
  std::map<vtkIdType, vtkIdType> serialRow;
  double largest = 0.0;
  for (vtkIdType r = 0; r < sp->GetNumberOfTuples(); ++r)
  {
    serialRow[sp->GetValue(r)] = r;
  }
  for (vtkIdType e = 0; e < sv->GetNumberOfTuples(); ++e)
  {
    largest = std::max(largest, std::abs(sv->GetComponent(e, 0)));
  }
  double worst = 0.0;
  ok = total == sp->GetNumberOfTuples() &&
    (!df || df->GetValue(0) == offsets[Controller->GetLocalProcessId()]);
  for (vtkIdType k = 0; ok && k < mine; ++k)
  {
    const auto found = serialRow.find(dp->GetValue(k));
    ok = found != serialRow.end();
    if (!ok)
    {
      break;
    }
    const vtkIdType r = found->second;
    std::map<vtkIdType, double> serialEntries, entries;
    for (vtkIdType e = so->GetValue(r); e < so->GetValue(r + 1); ++e)
    {
      serialEntries[sp->GetValue(sc->GetValue(e))] = sv->GetComponent(e, 0);
    }
    for (vtkIdType e = dofs->GetValue(k); e < dofs->GetValue(k + 1); ++e)
    {
      const vtkIdType c = dc->GetValue(e);
      ok = ok && c >= 0 && c < total;
      entries[ok ? rowPoint[c] : -1] = dv->GetComponent(e, 0);
    }
    ok = ok && entries.size() == serialEntries.size() &&
      dm->GetComponent(k, 0) == sm->GetComponent(r, 0);
    for (const auto& [column, value] : serialEntries)
    {
      const auto other = entries.find(column);
      ok = ok && other != entries.end();
      worst = std::max(worst, ok ? std::abs(other->second - value) : 1e300);
    }
  }
  worst = AllMax(ok ? worst / largest : 1e300);
  if (Controller->GetLocalProcessId() == 0)
  {
    std::printf("%-12s ranks %d, ExportOperator on the pieces: %lld rows (serial %lld), largest "
                "entry difference %.2e relative\n",
      shape, ranks, static_cast<long long>(total), static_cast<long long>(sp->GetNumberOfTuples()),
      worst);
  }
  return worst <= 1e-12;
}

// Collects the warnings of the filters it observes.
class WarningCatcher : public vtkCommand
{
public:
  static WarningCatcher* New() { return new WarningCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += data ? static_cast<const char*>(data) : "";
    this->Text += "\n";
  }
  std::string Text;
};

// The merge warnings of a distributed run count the whole cloud of MakeScanLike, once (rank 0),
// as the serial run does: 90 of its 2092 points coincide with another (the first of higher id is
// 2000) and its 2 far points (2090, 2091) are left out.
bool CheckMergeWarnings(const char* shape, vtkPolyData* piece)
{
  vtkNew<WarningCatcher> catcher;
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->AddObserver(vtkCommand::WarningEvent, catcher);
  areas->SetInputData(piece);
  areas->Update();
  const std::string& text = catcher->Text;
  const bool coincident =
    text.find("90 of the 2092 points coincide with another point") != std::string::npos &&
    text.find("the first is point 2000") != std::string::npos;
  // (On one process the serial warning, which tells outliers from background.)
  const bool detached =
    text.find("2 of the 2092 points are isolated outliers") != std::string::npos &&
    text.find("the first is point 2090") != std::string::npos;
  // The far points' r_k (at least 2, their distance to the sphere) spans the whole cloud, so
  // every piece holds all the others' points as ghosts, more than the owned ones from 3 ranks
  // on, and its spacing r_k sqrt(pi / 20.5) >= 0.78 is 9.9 times the median (0.079 on 2000
  // points of the unit sphere), beyond twice the outlier factor 4.4: the wide band's warning.
  const int ranks = Controller->GetNumberOfProcesses();
  const bool wide = text.find("ghost points per owned point") != std::string::npos;
  const bool rank0 = Controller->GetLocalProcessId() == 0;
  const bool ok = rank0 ? coincident && detached && (ranks < 3 || wide) : text.empty();
  if (rank0)
  {
    std::printf("%-12s ranks %d: merge warnings for the whole cloud on rank 0: %s; wide ghost "
                "band warned: %s\n",
      shape, ranks, coincident && detached ? "yes" : "NO", wide ? "yes" : "no");
  }
  return AllMax(ok ? 0.0 : 1.0) == 0.0;
}

// The distributed filters on `cloud` against serial; with `pieces` on the pieces it makes
// (Interleaved, CopiesApart), else on those of vtkLaplaceBeltramiDistribute. A `merged` cloud is
// MakeScanLike's:
// its expected merge warnings are checked once (CheckMergeWarnings) and kept out of the log.
bool CheckShape(const char* shape, vtkSmartPointer<vtkPolyData> cloud, int pairs,
  vtkSmartPointer<vtkPolyData> (*pieces)(vtkPolyData*) = nullptr, bool merged = false)
{
  const int rank = Controller->GetLocalProcessId();
  AddFunction(cloud);
  AddSources(cloud);
  // Serial reference on every rank: the filters see a one-process controller.
  vtkNew<vtkDummyController> dummy;
  vtkMultiProcessController::SetGlobalController(dummy);
  if (merged)
  {
    vtkObject::GlobalWarningDisplayOff();
  }
  const Results serial = RunAll(cloud, pairs);
  vtkNew<vtkLaplaceBeltramiOperator> exporter; // S for the Implicit method's bound
  exporter->SetInputData(cloud);
  exporter->ExportOperatorOn();
  exporter->Update();
  vtkPointSet* exported = vtkPointSet::SafeDownCast(exporter->GetOutputDataObject(0));
  vtkMultiProcessController::SetGlobalController(Controller);

  // The cloud on rank 0 only (as a serial reader gives it), spread over the ranks; or
  // interleaved pieces.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkLaplaceBeltramiDistribute> distribute;
  distribute->SetInputData(rank == 0 ? cloud.Get() : empty.Get());
  vtkSmartPointer<vtkPolyData> piece = pieces ? pieces(cloud) : nullptr;
  if (!pieces)
  {
    distribute->Update();
    piece = distribute->GetOutput();
  }
  const double total = AllSum(piece->GetNumberOfPoints());
  bool ok = total == cloud->GetNumberOfPoints();
  const Results distributed = RunAll(piece, pairs);
  vtkObject::GlobalWarningDisplayOn();
  ok = (!merged || CheckMergeWarnings(shape, piece)) && ok;

  bool missing = false;
  const double normals = ArrayDifference(serial.Normals, distributed.Normals, "Normals", missing);
  const double centroidNormals =
    ArrayDifference(serial.CentroidNormals, distributed.CentroidNormals, "Normals", missing);
  const double areas = ArrayDifference(serial.Areas, distributed.Areas, "AreaElement", missing);
  const double boundary =
    ArrayDifference(serial.Areas, distributed.Areas, "BoundaryPoints", missing);
  const double laplacian =
    ArrayDifference(serial.Operator, distributed.Operator, "F_Laplacian", missing);
  const double curvature =
    ArrayDifference(serial.Operator, distributed.Operator, "MeanCurvature", missing);
  const double eigenAreas =
    ArrayDifference(serial.Eigen, distributed.Eigen, "AreaElement", missing);
  const double areasOnNormals =
    ArrayDifference(serial.AreasOnNormals, distributed.AreasOnNormals, "AreaElement", missing);
  const double unsmoothed =
    ArrayDifference(serial.Unsmoothed, distributed.Unsmoothed, "F_Laplacian", missing);

#if !defined(LAPLACEBELTRAMI_HAVE_SLEPC)
  // A build without PETSc/SLEPc: the distributed eigensolve is refused (an error, empty output).
  if (Controller->GetNumberOfProcesses() > 1)
  {
    const bool refused = AllMax(distributed.Eigen->GetNumberOfPoints()) == 0.0;
    if (rank == 0)
    {
      std::printf("%-12s ranks %d: Normals %.2e, AreaElement %.2e, BoundaryPoints %.2e, "
                  "F_Laplacian %.2e, MeanCurvature %.2e; eigensolve refused: %s\n",
        shape, Controller->GetNumberOfProcesses(), normals, areas, boundary, laplacian, curvature,
        refused ? "yes" : "NO");
    }
    // ... and so are the reconstruction, the spectral filter and the signatures that need it.
    const bool noBases = AllMax(distributed.Reconstruction->GetNumberOfPoints()) == 0.0 &&
      AllMax(distributed.LowPass->GetNumberOfPoints()) == 0.0 &&
      AllMax(distributed.Signatures->GetNumberOfPoints()) == 0.0 &&
      AllMax(distributed.Implicit->GetNumberOfPoints()) == 0.0 &&
      AllMax(distributed.Geodesic->GetNumberOfPoints()) == 0.0;
    if (rank == 0)
    {
      std::printf("%-12s reconstruction, spectral filter, signatures, geodesic refused: %s\n",
        shape, noBases ? "yes" : "NO");
    }
    return ok && refused && noBases && !missing && normals <= 1e-12 && areas <= 1e-12 &&
           boundary == 0.0 &&
           laplacian <= 1e-12 && curvature <= 1e-12;
  }
#endif
  // Eigenvalues: the same on every rank, equal to serial.
  auto* sv = vtkDataArray::SafeDownCast(serial.Eigen->GetFieldData()->GetArray("Eigenvalues"));
  auto* dv = vtkDataArray::SafeDownCast(distributed.Eigen->GetFieldData()->GetArray("Eigenvalues"));
  double values = 1.0;
  if (sv && dv && sv->GetNumberOfTuples() == pairs && dv->GetNumberOfTuples() == pairs)
  {
    const double top = sv->GetComponent(pairs - 1, 0);
    values = 0.0;
    for (int j = 0; j < pairs; ++j)
    {
      const double s = sv->GetComponent(j, 0);
      values =
        std::max(values, std::abs(dv->GetComponent(j, 0) - s) / std::max(std::abs(s), 1e-3 * top));
    }
  }
  values = AllMax(values);
  // Eigenvectors: clusters of eigenvalues within 1e-3 relative; per cluster the A-weighted
  // overlaps G = V_serial^T A V_distributed (over the owned points, summed over the ranks) must
  // be orthogonal, |G^T G - I| small; a simple eigenvalue's G is 1 with the sign convention.
  double vectors = 0.0, signs = 0.0;
  for (int j = 0; sv && j < pairs;)
  {
    int end = j + 1;
    while (end < pairs && sv->GetComponent(end, 0) - sv->GetComponent(end - 1, 0) <
                            1e-3 * std::max(1.0, sv->GetComponent(end, 0)))
    {
      ++end;
    }
    const int m = end - j;
    const std::vector<double> all = Overlap(serial.Eigen, distributed.Eigen, j, m);
    for (int a = 0; a < m; ++a)
    {
      for (int b = 0; b < m; ++b)
      {
        double gtg = 0.0;
        for (int c = 0; c < m; ++c)
        {
          gtg += all[c * m + a] * all[c * m + b];
        }
        vectors = std::max(vectors, std::abs(gtg - (a == b ? 1.0 : 0.0)));
      }
    }
    if (m == 1)
    {
      signs = std::max(signs, std::abs(all[0] - 1.0));
    }
    j = end;
  }
  // Reconstruction, from the computed bases and from the Eigenvectors output's (the same
  // problem, so the same bases as serial.Eigen and distributed.Eigen): points, F_Reconstruction
  // and ReconstructionError (|r - x| moves at most as much as r) within the derived bound;
  // the input's arrays passed through unchanged.
  const double sine = SubspaceSine(serial.Eigen, distributed.Eigen, pairs);
  const double dA = AbsoluteDifference(serial.Eigen, distributed.Eigen, "AreaElement");
  double bounds[6];
  serial.Eigen->GetBounds(bounds);
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) +
    std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
  vtkDataArray* fs = serial.Eigen->GetPointData()->GetArray("F");
  const double pointBound = ReconstructionBound(serial.Eigen, pairs, sine, dA, diagonal);
  const double fRange =
    fs ? std::max(std::abs(fs->GetRange()[0]), std::abs(fs->GetRange()[1])) : 0.0;
  const double fBound = ReconstructionBound(serial.Eigen, pairs, sine, dA, fRange);
  double worstPoints = 0.0, worstF = 0.0, worstError = 0.0, passed = 0.0;
  for (const auto& [s, d] :
    { std::make_pair(serial.Reconstruction, distributed.Reconstruction),
      std::make_pair(serial.FromEigen, distributed.FromEigen) })
  {
    worstPoints = std::max(worstPoints, AbsoluteDifference(s, d, nullptr));
    worstF = std::max(worstF, AbsoluteDifference(s, d, "F_Reconstruction"));
    worstError = std::max(worstError, AbsoluteDifference(s, d, "ReconstructionError"));
    passed = std::max(passed, AbsoluteDifference(s, d, "F"));
  }
  const double reconstructionAreas =
    ArrayDifference(serial.Reconstruction, distributed.Reconstruction, "AreaElement", missing);
  if (rank == 0)
  {
    std::printf("%-12s ranks %d, %d bases: reconstruction subspace sine %.2e; largest difference "
                "to serial: points %.2e (bound %.2e), F_Reconstruction %.2e (bound %.2e), "
                "ReconstructionError %.2e, passed arrays %.2e, AreaElement %.2e\n",
      shape, Controller->GetNumberOfProcesses(), pairs, sine, worstPoints, pointBound, worstF,
      fBound, worstError, passed, reconstructionAreas);
  }
  ok = ok && sine <= 1e-7 && worstPoints <= pointBound && worstF <= fBound &&
       worstError <= pointBound && passed == 0.0 && reconstructionAreas <= 1e-12;
  ok = CheckSpectral(shape, serial, distributed, pairs, diagonal, fRange, dA) && ok;
  ok = CheckImplicit(shape, exported, serial, distributed, diagonal) && ok;
  ok = CheckGeodesic(shape, serial, distributed, diagonal) && ok;
  ok = CheckErrors(shape, piece, distributed.Eigen) && ok;
  ok = CheckExport(shape, exported, piece) && ok;
  ok = CheckReconstructionError(shape, distributed.Eigen) && ok;
  if (rank == 0)
  {
    std::printf("%-12s ranks %d, %d points: relative differences to serial: Normals %.2e "
                "(Centroid orientation %.2e), AreaElement %.2e (on the Normals output %.2e), "
                "BoundaryPoints %.2e, F_Laplacian %.2e (unsmoothed %.2e), MeanCurvature %.2e, "
                "eigen AreaElement %.2e, Eigenvalues %.2e, eigenspaces %.2e, simple vectors "
                "%.2e\n",
      shape, Controller->GetNumberOfProcesses(), static_cast<int>(total), normals,
      centroidNormals, areas, areasOnNormals, boundary, laplacian, unsmoothed, curvature,
      eigenAreas, values, vectors, signs);
  }
  ok = ok && !missing && normals <= 1e-12 && centroidNormals <= 1e-12 && areas <= 1e-12 &&
    areasOnNormals <= 1e-12 && boundary == 0.0 && laplacian <= 1e-12 && unsmoothed <= 1e-12 &&
    curvature <= 1e-12 && eigenAreas <= 1e-12 && values <= 1e-9 && vectors <= 1e-7 &&
    signs <= 1e-7;
  if (!ok && rank == 0)
  {
    std::printf("%s: FAILED\n", shape);
  }
  return ok;
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv, 0);
  vtkMultiProcessController::SetGlobalController(controller);
  Controller = controller;
  // Linked with the parallel module, whose object factory gives the filters its back-end.
  vtkNew<vtkLaplaceBeltramiNormals> probe;
  bool ok = std::string(probe->GetDistributionClassName()) == "vtkLaplaceBeltramiMPIDistribution";
  if (!ok)
  {
    std::cerr << "the filters use " << probe->GetDistributionClassName()
              << ", not the parallel back-end\n";
  }
  ok = CheckShape("sphere", MakeSphereCloud(2000), 16) && ok;
  ok = CheckShape("open surface", MakeOpenSurface(40), 12) && ok;
  ok = CheckShape("non-uniform", MakeNonUniform(2000), 12) && ok;
  ok = CheckShape("scan-like", MakeScanLike(), 12, nullptr, true) && ok;
  ok = CheckShape("interleaved", MakeScanLike(), 12, Interleaved, true) && ok;
  ok = CheckShape("copies apart", MakeScanLike(), 12, CopiesApart, true) && ok;
  int failed = ok ? 0 : 1, any = 0;
  controller->AllReduce(&failed, &any, 1, vtkCommunicator::MAX_OP);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return any;
}
