// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiChecks.h"

#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiArrays.h"

#include "lboMemory.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkLaplaceBeltramiRequest.h"
#include "vtkAlgorithm.h"
#include "vtkInformationVector.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <sstream>

namespace vtkLaplaceBeltramiInternals
{
std::string Number(double value)
{
  std::ostringstream text;
  text.precision(3);
  text << value;
  return text.str();
}

// The memory a filter may plan for: LAPLACEBELTRAMI_MEMORY_LIMIT, else the physical memory.
double MemoryLimit(std::string& what)
{
  if (const char* limit = std::getenv(MemoryLimitVariable))
  {
    const double bytes = std::strtod(limit, nullptr);
    if (bytes > 0.0)
    {
      what = "the limit of " + lbo::FormatBytes(bytes) + " set by " + MemoryLimitVariable;
      return bytes;
    }
  }
  const double bytes = lbo::PhysicalMemory();
  what = "the " + lbo::FormatBytes(bytes) + " of memory this machine has";
  return bytes;
}

namespace
{
// Empty when `value` is a finite number in [lo, hi], else the error naming the setting.
std::string CheckRange(const char* name, double value, double lo, double hi)
{
  if (std::isfinite(value) && value >= lo && value <= hi)
  {
    return {};
  }
  std::ostringstream msg;
  msg << "the setting " << name << " is " << value << (std::isfinite(value) ? ", outside" : ", not a finite number in")
      << " its range " << lo << " to " << hi << "; set it to a number in that range";
  return msg.str();
}
}

std::string CheckSettings(vtkAlgorithm* self)
{
  auto* filter = vtkLaplaceBeltramiFilter::SafeDownCast(self);
  return filter ? vtkLaplaceBeltramiAccess::CheckSettings(filter) : std::string();
}

namespace
{
// While DescribeSettings runs: the text FirstOutOfRange adds every setting it sees to.
thread_local std::string* Described = nullptr;
}

std::string DescribeSettings(vtkAlgorithm* self)
{
  std::string text;
  Described = &text;
  CheckSettings(self);
  Described = nullptr;
  return text;
}

std::string FirstOutOfRange(const std::string& previous, std::initializer_list<Setting> settings)
{
  for (const Setting& s : settings)
  {
    if (Described)
    {
      char value[32];
      std::snprintf(value, sizeof(value), "%.17g", s.Value);
      *Described += std::string(Described->empty() ? "" : ", ") + s.Name + " " + value;
    }
  }
  if (!previous.empty())
  {
    return previous;
  }
  for (const Setting& s : settings)
  {
    std::string why = CheckRange(s.Name, s.Value, s.Min, s.Max);
    if (!why.empty())
    {
      return why;
    }
  }
  return {};
}

std::string CheckScaledSettings(vtkAlgorithm* self, const Geometry& g)
{
  const double h = lbo::Median(g.Cloud->GetSpacing());
  const lbo::Points& points = g.Merged->GetPoints();
  const double size = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
  std::ostringstream msg;
  auto* a = vtkLaplaceBeltramiAlgorithm::SafeDownCast(self);
  const double radius = a ? a->GetRadiusInUse() : 0.0;
  if (radius > 0.0 && (radius < 1e-3 * h || radius > size))
  {
    msg << "the setting Radius is " << radius << ", "
        << (radius < 1e-3 * h ? "below a thousandth of the median point spacing "
                              : "larger than the whole cloud (the diagonal of its bounding box, ")
        << (radius < 1e-3 * h ? h : size)
        << (radius < 1e-3 * h ? ", so every cell would be a speck" : ")")
        << "; set Radius to a few spacings, or to 0 for RadiusFactor times the local spacing";
    return msg.str();
  }
  auto* o = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self);
  const bool heat =
    o && o->GetOperatorTypeInUse() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel;
  const double t = heat ? o->GetKernelWidth() : 0.0;
  if (t > 0.0 && (t < 0.01 * h * h || t > 100.0 * size * size))
  {
    msg << "the setting KernelWidth is " << t << ", "
        << (t < 0.01 * h * h ? "below a hundredth of the squared median point spacing "
                             : "more than 100 times the squared size of the cloud (its "
                               "bounding-box diagonal squared, ")
        << (t < 0.01 * h * h ? h * h : size * size)
        << (t < 0.01 * h * h ? ", so the kernel gives no neighbour a weight above exp(-25)"
                             : "), so the kernel weighs every pair of points nearly alike")
        << "; set KernelWidth to about the squared spacing, or to 0 for KernelWidthFactor times "
           "it";
    return msg.str();
  }
  return {};
}

int Guard(vtkAlgorithm* self, const char* what, vtkInformationVector* outputVector,
  const std::function<int()>& body)
{
  std::string why;
  try
  {
    return body();
  }
  catch (const std::bad_alloc&)
  {
    why = "the machine ran out of memory; subsample the cloud or ask for less";
  }
  catch (const std::exception& e)
  {
    why = std::string("a numerical step failed (") + e.what() +
      "); check the settings and the cloud (a surface sampled at a scale near 1)";
  }
  catch (...)
  {
    why = "a numerical step failed with an unknown exception";
  }
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* output =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      output->Initialize();
    }
  }
  vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
  return 0;
}
}
