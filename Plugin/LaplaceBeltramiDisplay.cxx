// SPDX-License-Identifier: BSD-3-Clause
#include "LaplaceBeltramiDisplay.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellTypes.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSMDomain.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSMProxyIterator.h"
#include "vtkSMProxyManager.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMStringListDomain.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace
{
constexpr const char* Done = "LaplaceBeltrami.Display";

bool StartsWith(const char* text, const char* prefix)
{
  return text && std::strncmp(text, prefix, std::strlen(prefix)) == 0;
}

/// The LaplaceBeltrami filter and its output port that a representation shows, or nullptr.
vtkSMSourceProxy* ProducerOf(vtkSMProxy* repr, unsigned int& port)
{
  vtkSMProperty* input = repr->GetProperty("Input");
  if (!input)
  {
    return nullptr;
  }
  vtkSMPropertyHelper helper(input);
  auto* source = vtkSMSourceProxy::SafeDownCast(helper.GetAsProxy(0));
  if (!source || !source->GetXMLGroup() || std::strcmp(source->GetXMLGroup(), "filters") != 0 ||
    !StartsWith(source->GetXMLName(), "LaplaceBeltrami"))
  {
    return nullptr;
  }
  port = helper.GetOutputPort(0);
  return source;
}

/// True when the dataset has points and no cell of dimension 2 or more.
bool IsCloud(vtkDataSet* ds)
{
  if (!ds || ds->GetNumberOfPoints() == 0)
  {
    return false;
  }
  if (auto* poly = vtkPolyData::SafeDownCast(ds))
  {
    return poly->GetNumberOfPolys() == 0 && poly->GetNumberOfStrips() == 0;
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(ds))
  {
    vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
    for (vtkIdType i = 0; types && i < types->GetNumberOfTuples(); ++i)
    {
      if (vtkCellTypes::GetDimension(types->GetValue(i)) >= 2)
      {
        return false;
      }
    }
    return true;
  }
  return ds->GetNumberOfCells() == 0;
}

/// The output's leaf datasets, or nothing when the data is not on this process.
std::vector<vtkDataSet*> Leaves(vtkSMSourceProxy* source, unsigned int port)
{
  std::vector<vtkDataSet*> leaves;
  auto* algorithm = vtkAlgorithm::SafeDownCast(source->GetClientSideObject());
  vtkDataObject* data = algorithm ? algorithm->GetOutputDataObject(port) : nullptr;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        leaves.push_back(ds);
      }
    }
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    leaves.push_back(ds);
  }
  return leaves;
}

/// Median distance from up to 1000 evenly spread points to their nearest other point.
double NearestNeighbourDistance(vtkPointSet* points)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(points);
  locator->BuildLocator();
  const vtkIdType n = points->GetNumberOfPoints();
  const vtkIdType step = std::max<vtkIdType>(1, n / 1000);
  std::vector<double> distances;
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < n; i += step)
  {
    double x[3], y[3];
    points->GetPoint(i, x);
    locator->FindClosestNPoints(2, x, ids);
    for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j)
    {
      if (ids->GetId(j) != i)
      {
        points->GetPoint(ids->GetId(j), y);
        const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
        if (d > 0.0)
        {
          distances.push_back(d);
        }
        break;
      }
    }
  }
  if (distances.empty())
  {
    return 0.0;
  }
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  return distances[distances.size() / 2];
}

/// The size in pixels of one coordinate unit at the output's centre, in the view's camera.
double PixelsPerUnit(vtkSMRenderViewProxy* view, const double bounds[6])
{
  vtkCamera* camera = view->GetActiveCamera();
  int size[2] = { 0, 0 };
  vtkSMPropertyHelper(view, "ViewSize").Get(size, 2);
  if (!camera || size[1] <= 0)
  {
    return 0.0;
  }
  double height = 2.0 * camera->GetParallelScale();
  if (!camera->GetParallelProjection())
  {
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    const double distance =
      std::sqrt(vtkMath::Distance2BetweenPoints(camera->GetPosition(), centre));
    height = 2.0 * distance * std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle()));
  }
  return height > 0.0 ? size[1] / height : 0.0;
}

/// Points drawn as lit spheres two spacings wide, for outputs without 2-D cells (builtin only).
void ShowCloud(
  vtkSMRenderViewProxy* view, vtkSMProxy* repr, vtkSMSourceProxy* source, unsigned int port)
{
  const std::vector<vtkDataSet*> leaves = Leaves(source, port);
  if (leaves.empty() || !std::all_of(leaves.begin(), leaves.end(), IsCloud))
  {
    return;
  }
  double spacing = 0.0;
  for (vtkDataSet* ds : leaves)
  {
    if (auto* points = vtkPointSet::SafeDownCast(ds))
    {
      spacing = std::max(spacing, NearestNeighbourDistance(points));
    }
  }
  double bounds[6];
  source->GetDataInformation(port)->GetBounds(bounds);
  const double pixels = spacing * PixelsPerUnit(view, bounds);
  auto* pv = vtkSMPVRepresentationProxy::SafeDownCast(repr);
  if (pixels <= 0.0 || !pv || !pv->SetRepresentationType("Points"))
  {
    return;
  }
  // Spheres of two spacings overlap their neighbours: a closed, shaded surface of dots. The
  // sphere impostors are lit by their own normals, not by the Normals array, so no side is black.
  const double size = std::min(10.0, std::max(2.0, std::round(2.0 * pixels)));
  vtkSMPropertyHelper(repr, "PointSize").Set(size);
  vtkSMPropertyHelper(repr, "RenderPointsAsSpheres").Set(1);
}

/// Reset the camera to the output unless the view already shows something with cells.
void ResetCameraIfNothingShown(
  vtkSMViewProxy* view, vtkSMProxy* repr, vtkSMSourceProxy* source, unsigned int port)
{
  auto* render = vtkSMRenderViewProxy::SafeDownCast(view);
  if (!render)
  {
    return;
  }
  vtkSMPropertyHelper representations(view, "Representations");
  for (unsigned int i = 0; i < representations.GetNumberOfElements(); ++i)
  {
    vtkSMProxy* other = representations.GetAsProxy(i);
    if (!other || other == repr || !other->GetProperty("Input") ||
      !other->GetProperty("Visibility") || vtkSMPropertyHelper(other, "Visibility").GetAsInt() == 0)
    {
      continue;
    }
    vtkSMPropertyHelper input(other, "Input");
    auto* shown = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy(0));
    if (shown && shown->GetDataInformation(input.GetOutputPort(0))->GetNumberOfCells() > 0)
    {
      return; // the user already looks at something: keep the camera, as ParaView does
    }
  }
  vtkPVDataInformation* info = source->GetDataInformation(port);
  double bounds[6];
  info->GetBounds(bounds);
  if (info->GetNumberOfPoints() > 0 && bounds[0] <= bounds[1])
  {
    render->ResetCamera(bounds);
  }
}

/// Colour the Operator and Reconstruction outputs by what they computed.
void ColourByResult(vtkSMProxy* repr, vtkSMSourceProxy* source, unsigned int port)
{
  std::vector<std::string> candidates;
  if (std::strcmp(source->GetXMLName(), "LaplaceBeltramiOperator") == 0)
  {
    candidates.emplace_back("MeanCurvature");
    const char* array = vtkSMPropertyHelper(source, "SelectInputArray").GetAsString(4);
    if (array && *array)
    {
      candidates.push_back(std::string(array) + "_Laplacian");
    }
  }
  else if (std::strcmp(source->GetXMLName(), "LaplaceBeltramiReconstruction") == 0)
  {
    candidates.emplace_back("ReconstructionError");
  }
  vtkPVDataInformation* info = source->GetDataInformation(port);
  for (const std::string& name : candidates)
  {
    if (info->GetArrayInformation(name.c_str(), vtkDataObject::FIELD_ASSOCIATION_POINTS) &&
      vtkSMPVRepresentationProxy::SetScalarColoring(
        repr, name.c_str(), vtkDataObject::FIELD_ASSOCIATION_POINTS))
    {
      vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(repr, false, true);
      // The mean curvature starts on the robust symmetric range the filter records (a few
      // extreme points of a scan would set the full range and leave the rest white); it stays
      // there until the user rescales.
      vtkPVArrayInformation* robust = name == "MeanCurvature"
        ? info->GetArrayInformation("MeanCurvatureColorRange", vtkDataObject::FIELD_ASSOCIATION_NONE)
        : nullptr;
      vtkSMProxy* lut = vtkSMPropertyHelper(repr, "LookupTable", true).GetAsProxy();
      if (robust && lut && robust->GetComponentRange(0)[1] > robust->GetComponentRange(0)[0])
      {
        const double* range = robust->GetComponentRange(0);
        vtkSMTransferFunctionProxy::RescaleTransferFunction(lut, range[0], range[1], false);
        vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode").Set(vtkSMTransferFunctionManager::NEVER);
        lut->UpdateVTKObjects();
      }
      return;
    }
  }
}

/// One visible series per block: the Eigenvalue columns; the Index columns hidden.
void UpdateSeries(vtkSMProxy* repr)
{
  vtkSMProperty* markers = repr->GetProperty("SeriesMarkerStyle");
  auto* domain = markers ? markers->FindDomain<vtkSMStringListDomain>() : nullptr;
  if (!domain)
  {
    return;
  }
  vtkSMPropertyHelper visibility(repr, "SeriesVisibility");
  std::vector<std::string> values;
  for (unsigned int i = 0; i + 1 < visibility.GetNumberOfElements(); i += 2)
  {
    values.emplace_back(visibility.GetAsString(i));
    values.emplace_back(visibility.GetAsString(i + 1));
  }
  bool changed = false;
  for (unsigned int i = 0; i < domain->GetNumberOfStrings(); ++i)
  {
    const std::string name = domain->GetString(i);
    bool known = false;
    for (std::size_t j = 0; j < values.size(); j += 2)
    {
      known = known || values[j] == name;
    }
    if (!known)
    {
      const bool eigenvalue = name == "Eigenvalue" || StartsWith(name.c_str(), "Eigenvalue (");
      values.push_back(name);
      values.emplace_back(eigenvalue ? "1" : "0");
      changed = true;
    }
  }
  if (changed)
  {
    visibility.SetNumberOfElements(static_cast<unsigned int>(values.size()));
    for (unsigned int j = 0; j < values.size(); ++j)
    {
      visibility.Set(j, values[j].c_str());
    }
    repr->UpdateVTKObjects();
  }
}

void SeriesDomainModified(vtkObject*, unsigned long, void* clientData, void*)
{
  UpdateSeries(static_cast<vtkSMProxy*>(clientData));
}

void SetTitleIfEmpty(vtkSMProxy* view, const char* name, const char* title)
{
  if (view->GetProperty(name))
  {
    vtkSMPropertyHelper helper(view, name);
    const char* current = helper.GetAsString();
    if (!current || !*current)
    {
      helper.Set(title);
    }
  }
}

/// Plot every block of a composite spectrum, not only the first (ParaView's default).
void SelectAllBlocks(vtkSMProxy* repr, vtkSMSourceProxy* source, unsigned int port)
{
  auto* algorithm = vtkAlgorithm::SafeDownCast(source->GetClientSideObject());
  auto* composite =
    vtkCompositeDataSet::SafeDownCast(algorithm ? algorithm->GetOutputDataObject(port) : nullptr);
  vtkSMProperty* blocks = repr->GetProperty("CompositeDataSetIndex");
  if (!composite || !blocks)
  {
    return;
  }
  std::vector<int> indices;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    indices.push_back(static_cast<int>(it->GetCurrentFlatIndex()));
  }
  vtkSMPropertyHelper(blocks).Set(indices.data(), static_cast<unsigned int>(indices.size()));
  repr->UpdateVTKObjects();
}

void ShowSpectrum(
  vtkSMViewProxy* view, vtkSMProxy* repr, vtkSMSourceProxy* source, unsigned int port)
{
  SetTitleIfEmpty(view, "BottomAxisTitle", "Index");
  SetTitleIfEmpty(view, "LeftAxisTitle", "Eigenvalue");
  view->UpdateVTKObjects();
  SelectAllBlocks(repr, source, port);
  UpdateSeries(repr);
  // The series domain changes when the data does (new blocks): keep them plotted.
  vtkSMProperty* markers = repr->GetProperty("SeriesMarkerStyle");
  if (auto* domain = markers ? markers->FindDomain<vtkSMStringListDomain>() : nullptr)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(SeriesDomainModified);
    command->SetClientData(repr); // the domain belongs to repr, so it never outlives it
    domain->AddObserver(vtkCommand::DomainModifiedEvent, command);
  }
}

/// A view's Representations changed: set up the LaplaceBeltrami outputs that are new in it.
void RepresentationsModified(vtkObject* caller, unsigned long, void*, void*)
{
  auto* view = vtkSMViewProxy::SafeDownCast(static_cast<vtkSMProperty*>(caller)->GetParent());
  vtkSMSessionProxyManager* pxm = view ? view->GetSessionProxyManager() : nullptr;
  if (!pxm || pxm->GetInLoadXMLState())
  {
    return;
  }
  vtkSMPropertyHelper representations(view, "Representations");
  for (unsigned int i = 0; i < representations.GetNumberOfElements(); ++i)
  {
    vtkSMProxy* repr = representations.GetAsProxy(i);
    unsigned int port = 0;
    vtkSMSourceProxy* source = repr ? ProducerOf(repr, port) : nullptr;
    if (!source || repr->HasAnnotation(Done))
    {
      continue;
    }
    repr->SetAnnotation(Done, "1");
    if (std::strcmp(repr->GetXMLName(), "LaplaceBeltramiSpectrumRepresentation") == 0)
    {
      ShowSpectrum(view, repr, source, port);
      continue;
    }
    if (!repr->GetProperty("Representation") || !vtkSMRenderViewProxy::SafeDownCast(view))
    {
      continue;
    }
    ResetCameraIfNothingShown(view, repr, source, port);
    ShowCloud(vtkSMRenderViewProxy::SafeDownCast(view), repr, source, port);
    ColourByResult(repr, source, port);
    repr->UpdateVTKObjects();
  }
}

/// After each update of an eigenvector filter: open the spectrum chart on Apply only when the
/// spectrum has rows (after an error it is empty). ParaView reads the <View port="1"> hint right
/// after this update, and the view type "None" makes it create no view.
void EigenvectorsUpdated(vtkObject* caller, unsigned long, void*, void*)
{
  auto* source = vtkSMSourceProxy::SafeDownCast(caller);
  vtkPVXMLElement* hints = source ? source->GetHints() : nullptr;
  for (unsigned int i = 0; hints && i < hints->GetNumberOfNestedElements(); ++i)
  {
    vtkPVXMLElement* hint = hints->GetNestedElement(i);
    int port = -1;
    if (std::strcmp(hint->GetName(), "View") != 0 || !hint->GetScalarAttribute("port", &port) ||
      port < 0 || static_cast<unsigned int>(port) >= source->GetNumberOfOutputPorts())
    {
      continue;
    }
    if (!hint->GetAttribute("laplacebeltrami_view"))
    {
      hint->SetAttribute("laplacebeltrami_view", hint->GetAttribute("type"));
    }
    const bool empty = source->GetDataInformation(port)->GetNumberOfRows() == 0;
    hint->SetAttribute("type", empty ? "None" : hint->GetAttribute("laplacebeltrami_view"));
  }
}

/// Observe the Representations of every view of the session (once per view).
void WatchViews(vtkSMSessionProxyManager* pxm, vtkCommand* command)
{
  vtkNew<vtkSMProxyIterator> iter;
  iter->SetSessionProxyManager(pxm);
  iter->SetModeToOneGroup();
  for (iter->Begin("views"); !iter->IsAtEnd(); iter->Next())
  {
    vtkSMProperty* representations = iter->GetProxy()->GetProperty("Representations");
    if (representations && !representations->HasObserver(vtkCommand::ModifiedEvent, command))
    {
      representations->AddObserver(vtkCommand::ModifiedEvent, command);
    }
  }
}

class DisplayObserver : public vtkCommand
{
public:
  static DisplayObserver* New() { return new DisplayObserver; }

  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(callData);
    if (!info || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY ||
      !info->Proxy || !info->GroupName)
    {
      return;
    }
    if (std::strcmp(info->GroupName, "sources") == 0 &&
      std::strcmp(info->Proxy->GetXMLName(), "LaplaceBeltramiEigenvectors") == 0)
    {
      info->Proxy->AddObserver(vtkCommand::UpdateDataEvent, this->Updated);
      return;
    }
    if (std::strcmp(info->GroupName, "views") != 0 &&
      std::strcmp(info->GroupName, "representations") != 0)
    {
      return;
    }
    // Views registered before the plugin loaded are found through a later registration.
    if (vtkSMSessionProxyManager* pxm = info->Proxy->GetSessionProxyManager())
    {
      WatchViews(pxm, this->Representations);
    }
  }

private:
  DisplayObserver()
  {
    this->Representations->SetCallback(RepresentationsModified);
    this->Updated->SetCallback(EigenvectorsUpdated);
  }

  vtkNew<vtkCallbackCommand> Representations;
  vtkNew<vtkCallbackCommand> Updated;
};
}

//------------------------------------------------------------------------------
void LaplaceBeltramiDisplayInitialize()
{
  if (!vtkSMProxyManager::IsInitialized())
  {
    return;
  }
  vtkNew<DisplayObserver> observer;
  vtkSMProxyManager::GetProxyManager()->AddObserver(vtkCommand::RegisterEvent, observer);
}
