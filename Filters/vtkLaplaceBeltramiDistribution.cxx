// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiDistribution.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiGeometry.h"

#include "vtkAlgorithm.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"

// New() asks the object factory first: the parallel module's back-end, when it is loaded.
vtkObjectFactoryNewMacro(vtkLaplaceBeltramiDistribution);

// The serial back-end: every input is serial.
bool vtkLaplaceBeltramiDistribution::Run(vtkAlgorithm*, const char*, Reach,
  vtkInformationVector**, vtkInformationVector*, const SerialRequest&, int&)
{
  return false;
}

bool vtkLaplaceBeltramiDistribution::RunEigenvectors(vtkLaplaceBeltramiSpectralAlgorithm*, int,
  vtkInformationVector**, vtkInformationVector*, int&)
{
  return false;
}

int vtkLaplaceBeltramiDistribution::Eigenbasis(vtkLaplaceBeltramiOperatorAlgorithm*,
  const char*, vtkInformationVector**, vtkPointSet*, int, const char*, Geometry&,
  Eigen::MatrixXd&, std::vector<double>&, Eigen::VectorXd*, double*)
{
  return -1;
}

int vtkLaplaceBeltramiDistribution::ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm*,
  const char*, vtkInformationVector**, vtkPointSet*, int, double, double&, Geometry&,
  const PointFunctions&, Eigen::MatrixXd&, Eigen::MatrixXd&)
{
  return -1;
}

int vtkLaplaceBeltramiDistribution::HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm*,
  const char*, vtkInformationVector**, vtkPointSet*, double, const SourcePoints&,
  Eigen::VectorXd&, double&)
{
  return -1;
}

bool vtkLaplaceBeltramiDistribution::Agree(vtkAlgorithm*, const char*, bool ok)
{
  return ok;
}

Eigen::MatrixXd vtkLaplaceBeltramiDistribution::SumOverRanks(const Eigen::MatrixXd& local)
{
  return local;
}

bool vtkLaplaceBeltramiDistribution::Refuse(
  vtkAlgorithm*, const char*, vtkInformationVector**, int&, const char*)
{
  return false;
}

bool vtkLaplaceBeltramiDistribution::SelectedFunctions(vtkAlgorithm* self, const char* what,
  vtkPointSet* input, bool distributed, const Geometry& g, vtkDataArray*& selected,
  Eigen::MatrixXd& f)
{
  std::string bad;
  if (input && input->GetNumberOfPoints() > 0)
  {
    bad = vtkLaplaceBeltramiInternals::SelectedArray(self, input, selected);
    if (bad.empty())
    {
      bad = vtkLaplaceBeltramiInternals::PointFunctions(g, selected, f);
    }
    if (!bad.empty())
    {
      vtkErrorWithObjectMacro(self, << what << ": " << bad << ".");
    }
  }
  return distributed ? this->Agree(self, what, bad.empty()) : bad.empty();
}

double vtkLaplaceBeltramiDistribution::MedianSpacing(const Geometry& g)
{
  const double whole = vtkLaplaceBeltramiInternals::InPiece.MedianSpacing;
  return whole > 0.0 ? whole : lbo::Median(g.Cloud->GetSpacing());
}
