// SPDX-License-Identifier: BSD-3-Clause
// Row exchange: matrices distributed by global row over the ranks (rank r holding rows first[r]
// to first[r + 1] - 1, in the rank-offset numbering of Piece::RowFirst or the distinct points'
// of Piece::DistinctFirst), and the one MPI exchange (RowExchange) that FetchRows, its transpose
// AddToRows and GhostValues (the owners' values at a piece's ghosts) are built on.
#include "vtkLaplaceBeltramiPiece.h"

#include "vtkMPI.h"
#include "vtkMPICommunicator.h"

#include <algorithm>

namespace vtkLaplaceBeltramiMPI
{
namespace detail
{
namespace
{
// The rank holding global row `row` of a numbering in which rank r holds rows first[r] to
// first[r + 1] - 1: -1 or the number of ranks when none does.
int Holder(const std::vector<vtkIdType>& first, vtkIdType row)
{
  return static_cast<int>(std::upper_bound(first.begin(), first.end(), row) - first.begin()) - 1;
}

// One exchange of global row numbers between every pair of ranks (`rows[r]` sent to rank r; what
// the others sent arrives in Received, in rank order), then of `columns` doubles per row along
// it: Forward sends a block per sent row and returns a block per received row, Back the
// reverse. Collective, and so is each of Forward and Back.
class RowExchange
{
public:
  RowExchange(const Piece& piece, const std::vector<std::vector<long long>>& rows)
    : Comm(*static_cast<vtkMPICommunicator*>(piece.Controller->GetCommunicator())
               ->GetMPIComm()
               ->GetHandle())
    , SendCounts(piece.Size)
    , SendOffsets(piece.Size)
    , ReceiveCounts(piece.Size)
    , ReceiveOffsets(piece.Size)
  {
    std::vector<long long> send;
    for (int r = 0; r < piece.Size; ++r)
    {
      this->SendCounts[r] = static_cast<int>(rows[r].size());
      this->SendOffsets[r] = static_cast<int>(send.size());
      send.insert(send.end(), rows[r].begin(), rows[r].end());
    }
    MPI_Alltoall(
      this->SendCounts.data(), 1, MPI_INT, this->ReceiveCounts.data(), 1, MPI_INT, this->Comm);
    int total = 0;
    for (int r = 0; r < piece.Size; ++r)
    {
      this->ReceiveOffsets[r] = total;
      total += this->ReceiveCounts[r];
    }
    this->Received.resize(total);
    MPI_Alltoallv(send.data(), this->SendCounts.data(), this->SendOffsets.data(), MPI_LONG_LONG,
      this->Received.data(), this->ReceiveCounts.data(), this->ReceiveOffsets.data(),
      MPI_LONG_LONG, this->Comm);
  }

  std::vector<long long> Received;

  std::vector<double> Forward(const std::vector<double>& out, Eigen::Index columns) const
  {
    return this->Move(out, columns, this->SendCounts, this->SendOffsets, this->ReceiveCounts,
      this->ReceiveOffsets);
  }
  std::vector<double> Back(const std::vector<double>& out, Eigen::Index columns) const
  {
    return this->Move(out, columns, this->ReceiveCounts, this->ReceiveOffsets, this->SendCounts,
      this->SendOffsets);
  }

private:
  std::vector<double> Move(const std::vector<double>& out, Eigen::Index columns,
    const std::vector<int>& outCounts, const std::vector<int>& outOffsets,
    const std::vector<int>& inCounts, const std::vector<int>& inOffsets) const
  {
    const int size = static_cast<int>(outCounts.size());
    const int c = static_cast<int>(columns);
    std::vector<int> sendCounts(size), sendOffsets(size), receiveCounts(size),
      receiveOffsets(size);
    std::size_t total = 0;
    for (int r = 0; r < size; ++r)
    {
      sendCounts[r] = outCounts[r] * c;
      sendOffsets[r] = outOffsets[r] * c;
      receiveCounts[r] = inCounts[r] * c;
      receiveOffsets[r] = inOffsets[r] * c;
      total += static_cast<std::size_t>(receiveCounts[r]);
    }
    std::vector<double> in(total);
    MPI_Alltoallv(out.data(), sendCounts.data(), sendOffsets.data(), MPI_DOUBLE, in.data(),
      receiveCounts.data(), receiveOffsets.data(), MPI_DOUBLE, this->Comm);
    return in;
  }

  MPI_Comm Comm;
  std::vector<int> SendCounts, SendOffsets, ReceiveCounts, ReceiveOffsets;
};
}

Eigen::MatrixXd FetchRows(const Piece& piece, const std::vector<vtkIdType>& first,
  const std::vector<vtkIdType>& rows, const Eigen::MatrixXd& mine)
{
  const Eigen::Index columns = mine.cols();
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), columns);
  // Requests: the rows held by other ranks, grouped by holder; this rank's own are copied.
  std::vector<std::vector<long long>> wanted(piece.Size);
  std::vector<std::vector<Eigen::Index>> at(piece.Size);
  for (std::size_t j = 0; j < rows.size(); ++j)
  {
    const int holder = Holder(first, rows[j]);
    if (holder == piece.Rank)
    {
      values.row(static_cast<Eigen::Index>(j)) = mine.row(rows[j] - first[piece.Rank]);
    }
    else if (holder >= 0 && holder < piece.Size)
    {
      wanted[holder].push_back(static_cast<long long>(rows[j]));
      at[holder].push_back(static_cast<Eigen::Index>(j));
    }
  }
  const RowExchange exchange(piece, wanted);
  // Replies: the asked rows' values, `columns` per row.
  const vtkIdType held = mine.rows();
  std::vector<double> reply(exchange.Received.size() * columns);
  for (std::size_t k = 0; k < exchange.Received.size(); ++k)
  {
    const vtkIdType i = static_cast<vtkIdType>(exchange.Received[k]) - first[piece.Rank];
    for (Eigen::Index c = 0; c < columns; ++c)
    {
      reply[k * columns + c] = i >= 0 && i < held ? mine(i, c) : 0.0;
    }
  }
  const std::vector<double> answer = exchange.Back(reply, columns);
  std::size_t k = 0; // the answers come in the order of the requests
  for (int r = 0; r < piece.Size; ++r)
  {
    for (const Eigen::Index j : at[r])
    {
      for (Eigen::Index c = 0; c < columns; ++c)
      {
        values(j, c) = answer[k * columns + c];
      }
      ++k;
    }
  }
  return values;
}

Eigen::MatrixXd AddToRows(const Piece& piece, const std::vector<vtkIdType>& first,
  const std::vector<vtkIdType>& rows, const Eigen::MatrixXd& values)
{
  const Eigen::Index columns = values.cols();
  std::vector<std::vector<long long>> to(piece.Size);
  std::vector<std::vector<double>> parts(piece.Size);
  for (std::size_t j = 0; j < rows.size(); ++j)
  {
    const int holder = Holder(first, rows[j]);
    if (holder >= 0 && holder < piece.Size)
    {
      to[holder].push_back(static_cast<long long>(rows[j]));
      for (Eigen::Index c = 0; c < columns; ++c)
      {
        parts[holder].push_back(values(static_cast<Eigen::Index>(j), c));
      }
    }
  }
  const RowExchange exchange(piece, to);
  std::vector<double> out;
  for (const std::vector<double>& part : parts)
  {
    out.insert(out.end(), part.begin(), part.end());
  }
  const std::vector<double> in = exchange.Forward(out, columns);
  const vtkIdType held = first[piece.Rank + 1] - first[piece.Rank];
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(held, columns);
  for (std::size_t k = 0; k < exchange.Received.size(); ++k) // in rank order
  {
    const vtkIdType i = static_cast<vtkIdType>(exchange.Received[k]) - first[piece.Rank];
    for (Eigen::Index c = 0; c < columns && i >= 0 && i < held; ++c)
    {
      sum(i, c) += in[k * columns + c];
    }
  }
  return sum;
}

Eigen::MatrixXd GhostValues(const Piece& piece, const Eigen::MatrixXd& owned)
{
  return FetchRows(piece, piece.RowFirst, piece.ExtendedRow, owned);
}
}
}
