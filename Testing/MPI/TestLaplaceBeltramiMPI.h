// SPDX-License-Identifier: BSD-3-Clause
// What the checks of TestLaplaceBeltramiMPI.cxx use, in namespace lboMPITest: the MPI
// controller and its reductions, the clouds and their pieces, the filters run serially and
// distributed (TestLaplaceBeltramiMPIClouds.cxx), and the differences to serial with the bounds
// they must stay within (TestLaplaceBeltramiMPICompare.cxx).
#ifndef TestLaplaceBeltramiMPI_h
#define TestLaplaceBeltramiMPI_h

#include "vtkMPIController.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <vector>

class vtkDataObject;

namespace lboMPITest
{
// The world's controller, set by main.
extern vtkMPIController* Controller;

double AllMax(double v);

double AllSum(double v);

// The clouds and their pieces (TestLaplaceBeltramiMPIClouds.cxx).

// z = 0.3 sin(2x) cos(2y) over [-1, 1]^2, n jittered grid points: a surface with a boundary.
vtkSmartPointer<vtkPolyData> MakeOpenSurface(int side);

// n random points on the unit sphere, four times denser around the north pole than the south:
// the density 1 + 1.5 (1 + z) by rejection.
vtkSmartPointer<vtkPolyData> MakeNonUniform(vtkIdType n);

// The 2000-point sphere as a scan gives it: exact copies of 60 of its points (10 of them twice),
// copies of 20 others 1e-9 away (within the 1e-6 spacings that make points coincide), all
// appended after the sphere, so that a copy's global id is far from its original's; and 2
// isolated points at three times the radius, detached as outliers.
vtkSmartPointer<vtkPolyData> MakeScanLike();

// Pieces that interleave over the whole cloud (point i on rank i % ranks), so that every group
// of coincident points of MakeScanLike is split over the ranks.
vtkSmartPointer<vtkPolyData> Interleaved(vtkPolyData* cloud);

// With more than one rank, the last rank holds only the copies of MakeScanLike (its points from
// 2000 on, the outliers included) and the others the sphere, interleaved: the last rank holds
// no row of the distributed solves (its copies' groups are represented elsewhere, its outliers
// detached).
vtkSmartPointer<vtkPolyData> CopiesApart(vtkPolyData* cloud);

// Adds "Source" = 1 at points 0 and n / 2, else 0, for the geodesic distance.
void AddSources(vtkPolyData* cloud);

// Adds the scalar "F" = x y + z^2 for the operator.
void AddFunction(vtkPolyData* cloud);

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

// Every filter of Results on `cloud`, with `pairs` eigenpairs.
Results RunAll(vtkDataObject* cloud, int pairs);

// The differences to serial and their bounds (TestLaplaceBeltramiMPICompare.cxx).

// max over owned points |distributed - serial| / max |serial| of the array (all components).
double ArrayDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name, bool& missing);

// G = V_s^T A V_d for the eigenvectors first ... first + m - 1 (m x m, row-major, [a * m + b]
// = sum_i A_i h^s_{first+a}(i) h^d_{first+b}(i)), over the owned points, summed over the ranks.
std::vector<double> Overlap(vtkPointSet* serial, vtkPointSet* distributed, int first, int m);

// The sine of the largest principal angle between the spans of the serial and distributed
// eigenvectors 0 ... m-1 (both A-orthonormal): ||(I - P_s) V_d||_A <= ||A^1/2 (V_d - V_s G)||_F,
// computed from differences, without the cancellation of 1 - cos^2. Any basis of a complete
// eigenvalue cluster spans the same space, so this is small only when m ends at a cluster edge.
double SubspaceSine(vtkPointSet* serial, vtkPointSet* distributed, int m);

// max over owned points and components of |distributed - serial| of the points (name null) or
// of a point array, absolute; 1e300 when missing.
double AbsoluteDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name);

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
  double range);

// A field-data array of `object` as a vector (empty when missing).
std::vector<double> FieldValues(vtkPointSet* object, const char* name);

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

// The BasisScales of the first m eigenvectors of the serial Eigenvectors output.
BasisScales Scales(vtkPointSet* serialEigen, int m);

// The bound on |f'_d(i) - f'_s(i)| of SpectralFilter (each owned point and component), with
// D = diag(T_k - T_inf) the serial transfer less the gain beyond the basis (f' = T_inf f +
// V D V^T A f) and |f_i - c| <= range, X = range sqrt(sum A), as for ReconstructionBound:
// - the bases: ||V_d D V_d^T A f - V_s D V_s^T A f||_A <= (||G D G^T - D|| + (2 sine + sine^2)
//   max |D|) X, plus max |dD| X for the distributed transfer's own difference dD (from its
//   eigenvalues, measured), and one point's value is at most that over sqrt(min A);
// - round-off and the areas' difference dA as in ReconstructionBound, times max |D|, and the
//   T_inf f term's rounding 2 u range.
double SpectralBound(const Agreement& agreement, const BasisScales& b,
  const std::vector<double>& d, double dD, double areaDifference, double range);

// The bound on |s_d(i) - s_s(i)| of a signature s(i) = sum_k w_k h_k(i)^2 (HKS, WKS, and the
// squared norm of the GPS, w_k = 1 / lambda_k), each owned point: the weights' rotation term
// rho^2 ||G W G^T - W|| (rows of V_s are at most rho long), the part outside the serial span
// max |w| (2 rho sine / sqrt(min A) + sine^2 / min A) (a row of E is at most ||E||_A /
// sqrt(min A)), the distributed weights' own difference rho^2 dW (measured), and the rounding of
// the m-term sums, 2 m u rho^2 max |w| per run.
double DiagonalBound(
  const Agreement& agreement, const BasisScales& b, const std::vector<double>& w, double dW);

// max over owned points of |d - s| of component c of a point array (column `c`), or of the
// squared norm of all its components (c < 0); 1e300 when missing.
double ColumnDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name, int c);

// The largest relative difference of two field-data arrays (over max |serial|), the largest
// over the ranks holding the distributed one; 1 when the sizes differ.
double FieldDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name);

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
  double timeDifference, double range, double magnitude);
}

#endif
