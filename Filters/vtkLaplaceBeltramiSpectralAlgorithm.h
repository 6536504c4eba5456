// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiSpectralAlgorithm
 * @brief Superclass of the LaplaceBeltrami filters that work on the eigenpairs of the operator:
 * the eigensolver's settings and the eigenbasis they share.
 *
 * Eigenvectors computes the eigenpairs; Reconstruction, SpectralFilter and Signatures take the
 * first ones from their input when it holds them (`Eigenvector_000` ..., `AreaElement` and the
 * field data `Eigenvalues`, made with the same AreaMethod, OperatorType and BoundaryCondition as
 * recorded in the input's field data; a basis without a recorded BoundaryCondition is Neumann)
 * and compute them otherwise, on a serial or a distributed cloud alike.
 *
 * @sa vtkLaplaceBeltramiEigenvectors vtkLaplaceBeltramiOperatorAlgorithm
 */
#ifndef vtkLaplaceBeltramiSpectralAlgorithm_h
#define vtkLaplaceBeltramiSpectralAlgorithm_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiSpectralAlgorithm
  : public vtkLaplaceBeltramiOperatorAlgorithm
{
public:
  vtkTypeMacro(vtkLaplaceBeltramiSpectralAlgorithm, vtkLaplaceBeltramiOperatorAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Spectrum slicing of the filters that compute eigenpairs (Eigenvectors, Reconstruction,
   * SpectralFilter with Method Spectral, Signatures; the others ignore it): the pairs computed
   * around each shift of the block eigensolver (Filters/Core/lboEigensolver.h). 0 (the default)
   * chooses automatically: one shift up to 500 pairs beyond the constant modes, slices of 250
   * above. A positive value slices whenever more pairs than it are wanted. Range 0-10000. Each
   * slice factorizes the shifted operator once and holds a basis of max(2 PairsPerSlice,
   * PairsPerSlice + 64) + 16 vectors and about 3 PairsPerSlice more for its locked pairs and Ritz
   * vectors (Filters/Core/lboMemory.h), so smaller slices need less memory and more
   * factorizations; the eigenvalues do not depend on it beyond the convergence tolerance. The
   * automatic 250 needs the fewest solves and factorizations of the sizes tried (README, Speed:
   * the table of the slice basis). Progress is reported per slice.
   */
  vtkSetClampMacro(PairsPerSlice, int, 0, 10000);
  vtkGetMacro(PairsPerSlice, int);
  ///@}

  enum BoundaryConditions
  {
    Neumann = 0,
    Dirichlet = 1
  };

  ///@{
  /**
   * The boundary condition of the eigenproblem on an open surface (Filters/Core/lboBoundary.h),
   * for both operators: Neumann (0, the default: no flux across the boundary, the operators as
   * assembled; the constant mode is the zero eigenvalue of every connected component) or
   * Dirichlet (1: h = 0 on the `BoundaryPoints`, whose rows and columns are removed before the
   * eigensolve; they carry 0 in every eigenvector, and a component with boundary points has no
   * zero eigenvalue; a closed component keeps its zero, with a warning). Neumann is the default
   * because it is what the operators are and what a shape descriptor wants (every point free);
   * Dirichlet gives the vibration modes of a clamped membrane. Recorded in the output's field
   * data (BoundaryCondition). Reconstruction, which rebuilds the positions, refuses Dirichlet;
   * so does the distributed eigensolve (an error). The heat geodesics keep their own boundary
   * condition (vtkLaplaceBeltramiGeodesicDistance).
   */
  vtkSetClampMacro(BoundaryCondition, int, Neumann, Dirichlet);
  vtkGetMacro(BoundaryCondition, int);
  void SetBoundaryConditionToNeumann() { this->SetBoundaryCondition(Neumann); }
  void SetBoundaryConditionToDirichlet() { this->SetBoundaryCondition(Dirichlet); }
  const char* GetBoundaryConditionAsString() const;
  ///@}

  enum EigenvectorPrecisions
  {
    Double = 0,
    Float = 1
  };

  ///@{
  /**
   * The type of the `Eigenvector_NNN` point arrays a filter writes (Eigenvectors; the others
   * write none and ignore it): Double (0, the default: vtkDoubleArray, the solver's values) or
   * Float (1: vtkFloatArray, each value rounded once to float, |float(x) - x| <= 2^-24 |x|, half
   * the memory). The eigensolve runs in double either way, so the eigenvalues are the same.
   * Double is the default because the arrays are then exactly the solver's A-orthonormal
   * vectors; Float suits thousands of eigenpairs (1500 pairs of 437k points are 5.2 GB as
   * double). Recorded in the output's field data (EigenvectorPrecision); Reconstruction,
   * SpectralFilter and Signatures read an input basis of either type.
   */
  vtkSetClampMacro(EigenvectorPrecision, int, Double, Float);
  vtkGetMacro(EigenvectorPrecision, int);
  void SetEigenvectorPrecisionToDouble() { this->SetEigenvectorPrecision(Double); }
  void SetEigenvectorPrecisionToFloat() { this->SetEigenvectorPrecision(Float); }
  const char* GetEigenvectorPrecisionAsString() const;
  ///@}


protected:
  vtkLaplaceBeltramiSpectralAlgorithm() = default;
  ~vtkLaplaceBeltramiSpectralAlgorithm() override = default;

  std::string CheckSettings() override;
  void RecordSettings(vtkFieldData* fd, bool cells, double kernelWidth) override;

  /// The filters on the eigenbasis run their one Execute on every rank, also one whose piece is
  /// empty (it takes part in the sums); the back-end's Eigenbasis answer (GetBasis) prepares the
  /// geometry when the cloud is not distributed.
  int GetPieceReach() const override { return InExecute; }
  bool PreparesGeometry() const override { return false; }
  bool ExecutesOnEmptyInput() const override { return true; }

  /// The first `count` eigenpairs of the operator into the request (Basis, one row per input
  /// point, or per owned point of a distributed cloud; BasisArea; with `values` the Eigenvalues,
  /// the same on every rank; with `spacing` the MedianSpacing of the whole cloud): from the
  /// input when it holds them, else computed ("ask for fewer <countName>" when that fails).
  /// On a cloud that is not distributed this prepares the geometry first. False when the filter
  /// must stop with the request's Status: 1 for an empty input or a cancelled run, 0 after one
  /// error (printed on every rank when distributed).
  bool GetBasis(vtkLaplaceBeltramiRequest& request, int count, const char* countName,
    bool values, bool spacing);

  int PairsPerSlice = 0;
  int BoundaryCondition = Neumann;
  int EigenvectorPrecision = Double;

private:
  vtkLaplaceBeltramiSpectralAlgorithm(const vtkLaplaceBeltramiSpectralAlgorithm&) = delete;
  void operator=(const vtkLaplaceBeltramiSpectralAlgorithm&) = delete;
};

#endif
