// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiCorrespondence
 * @brief Which point of a target point set corresponds to each point of a source point set,
 * through their Laplace-Beltrami eigenbases: a functional map from wave kernel descriptors,
 * refined by ZoomOut, then the nearest neighbour in the spectral embedding.
 *
 * Inputs: port 0 the source, port 1 the target (any point sets the other filters take). Each
 * input's first NumberOfBasesEnd eigenpairs are taken from it when it holds them
 * (`Eigenvector_000`..., `AreaElement`, field data `Eigenvalues`, as
 * vtkLaplaceBeltramiEigenvectors writes them with the same operator settings), else computed
 * with this filter's operator settings. Both shapes are normalised to unit area, so the map does
 * not depend on units or scale (two scans in different units or resolutions); rigid motions and
 * isometric bending do not change it either.
 *
 * The method (Filters/Core/lboCorrespondence.h has the formulas): a NumberOfBasesStart square
 * functional map from 100 wave kernel signatures (WKS, the default descriptors, Aubry et al.
 * 2011: they separate the scales of the spectrum evenly; HKS optionally, Descriptors), regularised
 * by commutativity with both Laplacians and orthogonality (Ovsjanikov et al. 2012); ZoomOut
 * (Melzi et al. 2019) grows it by ZoomOutStep up to NumberOfBasesEnd on a farthest-point
 * subsample of SubsampleSize points of each cloud; the final map of every source point is the
 * target point nearest in the embedding of NumberOfBasesEnd eigenfunctions (exact search).
 *
 * Output: the source (points, cells, point and field data) with:
 * - `CorrespondingPointId` (vtkIdType): the target point of each source point;
 * - `CorrespondencePosition` (3 components): that target point's coordinates;
 * - `<name>_Transferred` for every target point array named by AddTransferArray, the value of
 *   the corresponding target point;
 * - field data `FunctionalMap`, the final C (NumberOfBasesEnd rows of as many components; row i
 *   is the source's eigenfunction i in the target's eigenfunctions).
 *
 * Symmetric shapes: where the descriptors cannot tell the map from its mirror image (an
 * eigenfunction that is odd under an intrinsic symmetry, or near-repeated eigenvalues), the
 * filter warns that landmarks are needed (AddLandmarkPair, a source point id and a target point
 * id). The warning is also kept in the field data string array `CorrespondenceWarning`.
 *
 * Defaults: 20 to 100 bases in steps of 5 on 3000-point subsamples: with them two 30k samplings
 * of the dragon scan, one moved, scaled and noisy, meet the accuracy and time targets of issue 28,
 * and more bases no longer lower the error (README, Correspondence, has the figures).
 * Not on clouds distributed over MPI ranks (an error says so).
 * @sa vtkLaplaceBeltramiEigenvectors vtkLaplaceBeltramiSignatures
 */
#ifndef vtkLaplaceBeltramiCorrespondence_h
#define vtkLaplaceBeltramiCorrespondence_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

#include <string>
#include <utility>
#include <vector>

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiCorrespondence
  : public vtkLaplaceBeltramiSpectralAlgorithm
{
public:
  static vtkLaplaceBeltramiCorrespondence* New();
  vtkTypeMacro(vtkLaplaceBeltramiCorrespondence, vtkLaplaceBeltramiSpectralAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The target point set (port 1); the source is the input of port 0 (SetInputConnection).
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTargetData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /**
   * The size of the first functional map, from the descriptors. Default 20 (the low modes of a
   * scan are stable and well separated), range 2-1000.
   */
  vtkSetClampMacro(NumberOfBasesStart, int, 2, 1000);
  vtkGetMacro(NumberOfBasesStart, int);
  ///@}

  ///@{
  /**
   * The size of the final map, and the eigenpairs each input needs. Default 100, range 2-1000;
   * must not be below NumberOfBasesStart.
   */
  vtkSetClampMacro(NumberOfBasesEnd, int, 2, 1000);
  vtkGetMacro(NumberOfBasesEnd, int);
  ///@}

  ///@{
  /**
   * The bases added per ZoomOut step. Default 5, range 1-1000.
   */
  vtkSetClampMacro(ZoomOutStep, int, 1, 1000);
  vtkGetMacro(ZoomOutStep, int);
  ///@}

  ///@{
  /**
   * The points of each cloud's farthest-point subsample for ZoomOut; 0 uses all points. Default
   * 3000, range 0-10000000.
   */
  vtkSetClampMacro(SubsampleSize, int, 0, 10000000);
  vtkGetMacro(SubsampleSize, int);
  ///@}

  enum DescriptorTypes
  {
    WAVE = 0,
    HEAT = 1,
    WAVE_AND_HEAT = 2
  };
  ///@{
  /**
   * The descriptors of the first map: WAVE (WKS, default), HEAT (HKS) or WAVE_AND_HEAT.
   */
  vtkSetClampMacro(Descriptors, int, WAVE, WAVE_AND_HEAT);
  vtkGetMacro(Descriptors, int);
  void SetDescriptorsToWave() { this->SetDescriptors(WAVE); }
  void SetDescriptorsToHeat() { this->SetDescriptors(HEAT); }
  void SetDescriptorsToWaveAndHeat() { this->SetDescriptors(WAVE_AND_HEAT); }
  ///@}

  ///@{
  /**
   * The number of energies (WKS) and of times (HKS). Default 100 (Aubry et al.), range 1-1000.
   */
  vtkSetClampMacro(NumberOfDescriptors, int, 1, 1000);
  vtkGetMacro(NumberOfDescriptors, int);
  ///@}

  ///@{
  /**
   * Target point arrays carried to the source as `<name>_Transferred`. None by default.
   */
  void AddTransferArray(const char* name);
  void RemoveAllTransferArrays();
  int GetNumberOfTransferArrays() const { return static_cast<int>(this->TransferArrays.size()); }
  ///@}

  ///@{
  /**
   * Landmark pairs: a source point id and the target point id known to correspond. None by
   * default; give three or more, off the symmetry, when the filter warns of a symmetry.
   */
  void AddLandmarkPair(vtkIdType source, vtkIdType target);
  void RemoveAllLandmarkPairs();
  int GetNumberOfLandmarkPairs() const { return static_cast<int>(this->Landmarks.size()); }
  ///@}

protected:
  vtkLaplaceBeltramiCorrespondence();
  ~vtkLaplaceBeltramiCorrespondence() override = default;

  const char* GetFailurePrefix() const override { return "Cannot compute a correspondence"; }
  std::string CheckSettings() override;
  std::string CheckInput(vtkLaplaceBeltramiRequest& request) override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int GetPieceReach() const override { return NotDistributed; }
  bool ExecutesOnEmptyInput() const override { return false; }

  int NumberOfBasesStart = 20;
  int NumberOfBasesEnd = 100;
  int ZoomOutStep = 5;
  int SubsampleSize = 3000;
  int Descriptors = WAVE;
  int NumberOfDescriptors = 100;
  std::vector<std::string> TransferArrays;
  std::vector<std::pair<vtkIdType, vtkIdType>> Landmarks;

private:
  vtkLaplaceBeltramiCorrespondence(const vtkLaplaceBeltramiCorrespondence&) = delete;
  void operator=(const vtkLaplaceBeltramiCorrespondence&) = delete;
};

#endif
