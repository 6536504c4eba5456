// SPDX-License-Identifier: BSD-3-Clause
// Accuracy of the heat method (Filters/Core/lboGeodesic.h) at the filter's defaults: issue 25's
// measure (mean |phi - d| / d over the points more than 0.3 from the source) on Fibonacci and
// i.i.d. random unit spheres from their highest point, and on i.i.d. random flat square and
// cylinder, at 2k, 8k and 32k points, with the order of convergence in h between successive
// sizes. Not a test: it prints figures.
//
// usage: lboGeodesicAccuracy [time factor, default 1]
#include "lboTestGeodesicCases.h"

#include <cstdio>
#include <cstdlib>

using namespace lbo;

int main(int argc, char* argv[])
{
  const double factor = argc > 1 ? std::atof(argv[1]) : 1.0;
  std::printf("heat method, t = %g h^2: mean relative error over d > 0.3 (order in h)\n", factor);
  for (int kind = 0; kind < 4; ++kind)
  {
    double previous = 0.0, previousH = 0.0;
    std::string row;
    for (const Index n : { 2000, 8000, 32000 })
    {
      const shapes::GeodesicCase c =
        kind < 2 ? shapes::SphereCase(n, kind == 1) : shapes::FlatCase(n, kind == 3);
      double h = 0.0;
      const double e = shapes::FarRelativeError(shapes::HeatDistance(c, factor, &h), c.Exact);
      char cell[96];
      if (previousH > 0.0)
      {
        std::snprintf(cell, sizeof(cell), " | %6td: %.3f %% (order %.2f)", n, 100.0 * e,
          std::log(previous / e) / std::log(previousH / h));
      }
      else
      {
        std::snprintf(cell, sizeof(cell), " | %6td: %.3f %%", n, 100.0 * e);
      }
      row = (row.empty() ? c.Name : row) + cell;
      previous = e;
      previousH = h;
    }
    std::printf("%s\n", row.c_str());
  }
  return 0;
}
