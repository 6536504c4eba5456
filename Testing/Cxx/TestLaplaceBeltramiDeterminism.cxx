// SPDX-License-Identifier: BSD-3-Clause
// The same input gives the same output, bit for bit, for any thread count. Run by ctest with the
// environment's SMP backend (unset: the filters' own STDThread scope; STDThread) and with
// vtkSMPTools::Initialize(1) and (2).
#include "TestLaplaceBeltramiInputs.h"

#include "vtkLaplaceBeltramiSchedule.h"

#include "vtkSMPTools.h"

#include <cstring>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace
{
// Every numeric point and field array of every filter's output, as raw bytes.
using Snapshot = std::map<std::string, std::string>;

void Record(const std::string& prefix, vtkFieldData* data, Snapshot& snapshot)
{
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    if (array)
    {
      const auto* bytes = static_cast<const char*>(array->GetVoidPointer(0));
      snapshot[prefix + array->GetName()] =
        std::string(bytes, array->GetNumberOfValues() * array->GetDataTypeSize());
    }
  }
}

Snapshot RunAll(int threads)
{
  vtkSMPTools::Initialize(threads);
  auto cloud = MakeRandomSphereCloud(6000, 31);
  Snapshot snapshot;
  int index = 0;
  for (const auto& filter : AllFilters())
  {
    if (auto* op = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(filter))
    {
      // Both operators: the finite volume in the eigenvectors, the heat kernel elsewhere.
      op->SetOperatorType(
        op->IsA("vtkLaplaceBeltramiEigenvectors") ? op->FiniteVolume : op->HeatKernel);
    }
    // The spectral filter and the signatures on 40 eigenpairs instead of their default 100 (which
    // take about three times as long and check nothing more about determinism).
    if (auto* spectral = vtkLaplaceBeltramiSpectralFilter::SafeDownCast(filter))
    {
      spectral->SetNumberOfBases(40);
    }
    if (auto* signatures = vtkLaplaceBeltramiSignatures::SafeDownCast(filter))
    {
      signatures->SetNumberOfEigenpairs(40);
    }
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
    filter->SetInputData(cloud);
    filter->Update();
    const std::string prefix = std::to_string(index++) + filter->GetClassName() + ":";
    Record(prefix, filter->GetOutput()->GetPointData(), snapshot);
    Record(prefix + "field:", filter->GetOutput()->GetFieldData(), snapshot);
  }
  return snapshot;
}

// The distinct threads the filters' schedule runs a kernel on.
std::size_t ThreadsUsed(int threads)
{
  vtkSMPTools::Initialize(threads);
  std::set<std::thread::id> ids;
  std::mutex mutex;
  vtkLaplaceBeltramiInternals::MakeSchedule(nullptr)(64 * 1024,
    [&](lbo::Index, lbo::Index)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::lock_guard<std::mutex> lock(mutex);
      ids.insert(std::this_thread::get_id());
    });
  return ids.size();
}

bool Same(const Snapshot& a, const Snapshot& b)
{
  if (a.size() != b.size())
  {
    std::cerr << "different arrays: " << a.size() << " and " << b.size() << "\n";
    return false;
  }
  for (const auto& entry : a)
  {
    const auto other = b.find(entry.first);
    if (other == b.end() || other->second != entry.second)
    {
      std::cerr << "array " << entry.first << " differs\n";
      return false;
    }
  }
  return true;
}

// The comparison is not vacuous: with a threaded backend the schedule uses the thread count
// asked for (1 and 2).
bool TestThreadCountsAreHonoured()
{
  const char* backend = std::getenv("VTK_SMP_BACKEND_IN_USE");
  if (backend && std::string(backend) == "Sequential")
  {
    return true; // one thread by request
  }
  LB_CHECK(ThreadsUsed(1) == 1);
  LB_CHECK(ThreadsUsed(2) == 2);
  return true;
}

// One and two threads, and two threads again: the same bytes in every array.
bool TestBitForBit()
{
  const Snapshot one = RunAll(1);
  const Snapshot two = RunAll(2);
  const Snapshot again = RunAll(2);
  LB_CHECK(one.size() > 20); // normals, areas, eigenvectors, Laplacians, reconstructions
  LB_CHECK(Same(one, two));
  LB_CHECK(Same(two, again));
  return true;
}
}

int TestLaplaceBeltramiDeterminism(int, char*[])
{
  const bool ok = TestThreadCountsAreHonoured() && TestBitForBit();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
