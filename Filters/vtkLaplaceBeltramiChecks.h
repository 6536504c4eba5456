// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiChecks.h
 * @brief The checks every LaplaceBeltrami request runs (private, not wrapped): settings in their
 * ranges and against the cloud's scale, the memory limit, and the guard that turns a library's
 * exception into one error.
 */
#ifndef vtkLaplaceBeltramiChecks_h
#define vtkLaplaceBeltramiChecks_h

#include "lboCommon.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <functional>
#include <string>

class vtkAlgorithm;
class vtkInformationVector;

namespace vtkLaplaceBeltramiInternals
{
struct Geometry;

/// The environment variable that caps the memory a filter plans for (bytes; default: the
/// machine's physical memory).
constexpr const char* MemoryLimitVariable = "LAPLACEBELTRAMI_MEMORY_LIMIT";

/// The filter's own settings check (vtkLaplaceBeltramiFilter::CheckSettings, each class
/// checking its settings); empty for another algorithm.
std::string CheckSettings(vtkAlgorithm* self);

/// Every setting the filter's CheckSettings visits (each class's ranged settings), as
/// "Name value" pairs in the order of the chain, at full precision: what the ranks of a
/// distributed run compare, so that settings that differ between ranks are found.
std::string DescribeSettings(vtkAlgorithm* self);

/// A setting and its range, for FirstOutOfRange.
struct Setting
{
  const char* Name;
  double Value;
  double Min;
  double Max;
};

/// `previous` (the superclass's check) when it is an error; else empty when every setting is a
/// finite number in its range (the clamp macros let NaN through), else the error naming the
/// first that is not.
std::string FirstOutOfRange(
  const std::string& previous, std::initializer_list<Setting> settings);

/// The setting `name` of `this` with the range of its vtkSetClampMacro, for FirstOutOfRange.
#define vtkLaplaceBeltramiSetting(name)                                                          \
  vtkLaplaceBeltramiInternals::Setting                                                           \
  {                                                                                              \
    #name, static_cast<double>(this->name), static_cast<double>(this->Get##name##MinValue()),    \
      static_cast<double>(this->Get##name##MaxValue())                                           \
  }

/// The settings in coordinate units against the cloud (after PrepareCloud): Radius, when set,
/// between a thousandth of the median spacing h and the bounding-box diagonal D; KernelWidth of a
/// heat kernel, when set, between h^2 / 100 and 100 D^2. Returns the error naming the setting.
std::string CheckScaledSettings(vtkAlgorithm* self, const Geometry& g);

/// Runs a RequestData body; an exception thrown by a library (Spectra, Eigen, CHOLMOD, the
/// standard library) becomes one error "<what>: <why>." and empty outputs, return 0.
int Guard(vtkAlgorithm* self, const char* what, vtkInformationVector* outputVector,
  const std::function<int()>& body);

/// Sets a setting under the FromInput convention: `fromInput` and NaN kept as given (NaN for
/// CheckSettings to refuse with its message, as VTK's clamp macros let it pass), any other value
/// clamped to [low, high]. Whether the setting changed (the caller then calls Modified()).
template <typename T>
bool SetOrFromInput(T& setting, T value, T low, T high, T fromInput)
{
  if (!(value == fromInput || std::isnan(static_cast<double>(value))))
  {
    value = std::min(std::max(value, low), high);
  }
  if (value == setting ||
    (std::isnan(static_cast<double>(value)) && std::isnan(static_cast<double>(setting))))
  {
    return false;
  }
  setting = value;
  return true;
}

/// `value` with 3 significant digits, for messages.
std::string Number(double value);

/// The memory a filter may plan for: LAPLACEBELTRAMI_MEMORY_LIMIT when set, else the machine's
/// physical memory; `what` says which, for messages.
double MemoryLimit(std::string& what);
}

#endif
