// SPDX-License-Identifier: BSD-3-Clause
// The comparisons of TestLaplaceBeltramiMPI: the differences between the serial and the
// distributed outputs on the owned points, reduced over the ranks (ArrayDifference,
// AbsoluteDifference, ColumnDifference, FieldDifference, the eigenvectors' Overlap and
// SubspaceSine), and the round-off bounds they are held to, derived from the measured agreement
// of the two eigenbases (ReconstructionBound, SpectralBound, DiagonalBound) or from the serial
// operator (ImplicitBound). Each bound's comment gives its derivation.
#include "TestLaplaceBeltramiMPI.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace lboMPITest
{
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
}
