// SPDX-License-Identifier: BSD-3-Clause
#include "LaplaceBeltramiColorMaps.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkSMProxyIterator.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSettings.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"

#include <vtksys/RegularExpression.hxx>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace
{
/// The largest |value| of point array `name` on port 0 of the session's eigenvector filters, or 0.
double LargestMagnitude(vtkSMSessionProxyManager* pxm, const char* name)
{
  double largest = 0.0;
  vtkNew<vtkSMProxyIterator> iter;
  iter->SetSessionProxyManager(pxm);
  iter->SetModeToOneGroup();
  for (iter->Begin("sources"); !iter->IsAtEnd(); iter->Next())
  {
    auto* source = vtkSMSourceProxy::SafeDownCast(iter->GetProxy());
    if (!source || std::strcmp(source->GetXMLName(), "LaplaceBeltramiEigenvectors") != 0)
    {
      continue;
    }
    vtkPVArrayInformation* info = source->GetDataInformation(0)->GetArrayInformation(
      name, vtkDataObject::FIELD_ASSOCIATION_POINTS);
    if (info && info->GetNumberOfComponents() == 1)
    {
      const double* range = info->GetComponentFiniteRange(0);
      if (range[0] <= range[1])
      {
        largest = std::max({ largest, std::fabs(range[0]), std::fabs(range[1]) });
      }
    }
  }
  return largest;
}

class EigenvectorColorMaps : public vtkCommand
{
public:
  static EigenvectorColorMaps* New() { return new EigenvectorColorMaps; }

  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(callData);
    if (!info || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY ||
      !info->Proxy || !info->GroupName || !info->ProxyName ||
      std::strcmp(info->GroupName, "lookup_tables") != 0 || !this->Name.find(info->ProxyName))
    {
      return;
    }
    vtkSMSessionProxyManager* pxm = info->Proxy->GetSessionProxyManager();
    const std::string array = this->Name.match(1);
    vtkSMSettings* settings = vtkSMSettings::GetInstance();
    if (!pxm || pxm->GetInLoadXMLState() ||
      settings->HasSetting((".array_lookup_tables." + array).c_str()) ||
      settings->HasSetting((".standard_presets." + array).c_str()))
    {
      return;
    }
    vtkSMTransferFunctionProxy::ApplyPreset(info->Proxy, "Cool to Warm", /*rescale=*/true);
    const double m = LargestMagnitude(pxm, array.c_str());
    if (m > 0.0)
    {
      vtkSMTransferFunctionProxy::RescaleTransferFunction(info->Proxy, -m, m, /*extend=*/false);
    }
    info->Proxy->UpdateVTKObjects();
  }

private:
  EigenvectorColorMaps() = default;

  vtksys::RegularExpression Name{ "^(Eigenvector_[0-9]+)\\.PVLookupTable$" };
};
}

//------------------------------------------------------------------------------
void LaplaceBeltramiColorMapsInitialize()
{
  if (!vtkSMProxyManager::IsInitialized())
  {
    return;
  }
  vtkNew<EigenvectorColorMaps> observer;
  vtkSMProxyManager::GetProxyManager()->AddObserver(vtkCommand::RegisterEvent, observer);
}
