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
// issue's 1e-12 relative target (CheckGeodesic). The clouds and the filters' runs are in
// TestLaplaceBeltramiMPIClouds.cxx, the differences and their bounds in
// TestLaplaceBeltramiMPICompare.cxx.
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiDistribute.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#include "vtkLaplaceBeltramiReconstruction.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "../Cxx/TestLaplaceBeltramiCloud.h"
#include "TestLaplaceBeltramiMPI.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDummyController.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace lboMPITest;

namespace
{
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
  // The far points lie within the reach of the sphere's cells (on 2000 points the grid's cells
  // are of side 1, three to six median r_k, and grown by the cells' width 3 r_k + 2 delta their
  // boxes pass the far points' distance 2 to the sphere), so the cells about them take their r_k (at least 2: the ghost reach per region counts every r_k in reach)
  // and those pieces hold the others' points as ghosts, more than the owned ones from 3 ranks
  // on; that r_k's spacing r_k sqrt(pi / 20.5) >= 0.78 is 9.9 times the median (0.079 on 2000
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
  // Every shape, or only the one named by the first argument (e.g. "copies apart").
  const std::string only = argc > 1 ? argv[1] : "";
  const auto run = [&](const char* shape, vtkSmartPointer<vtkPolyData> cloud, int pairs,
                     vtkSmartPointer<vtkPolyData> (*pieces)(vtkPolyData*) = nullptr,
                     bool merged = false)
  {
    if (only.empty() || only == shape)
    {
      ok = CheckShape(shape, cloud, pairs, pieces, merged) && ok;
    }
  };
  run("sphere", MakeSphereCloud(2000), 16);
  run("open surface", MakeOpenSurface(40), 12);
  run("non-uniform", MakeNonUniform(2000), 12);
  run("scan-like", MakeScanLike(), 12, nullptr, true);
  run("interleaved", MakeScanLike(), 12, Interleaved, true);
  run("copies apart", MakeScanLike(), 12, CopiesApart, true);
  int failed = ok ? 0 : 1, any = 0;
  controller->AllReduce(&failed, &any, 1, vtkCommunicator::MAX_OP);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return any;
}
