// SPDX-License-Identifier: BSD-3-Clause
// The boundary conditions' accuracy (not a test): the first ten Dirichlet and the first ten
// non-zero Neumann eigenvalues of the unit disk and the unit hemisphere (RandomCapWithRim: n
// i.i.d. points plus a rim at their spacing) against the analytic ones, for both operators at
// their defaults, with the largest relative error of each (README, The filters: Boundary
// conditions), and how many points besides the rim the cells flag as boundary.
// Usage: lboBoundaryReport [n ...] (default 2000 8000 32000).
#include "lboTestSpectra.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace lbo;

int main(int argc, char* argv[])
{
  std::vector<Index> sizes;
  for (int a = 1; a < argc; ++a)
  {
    sizes.push_back(std::atol(argv[a]));
  }
  if (sizes.empty())
  {
    sizes = { 2000, 8000, 32000 };
  }
  for (const Index n : sizes)
  {
    for (const bool heatKernel : { false, true })
    {
      for (const bool hemisphere : { false, true })
      {
        for (const bool dirichlet : { true, false })
        {
          const shapes::CapSpectrum c =
            shapes::CapEigenpairs(n, hemisphere, dirichlet, dirichlet ? 10 : 11, heatKernel);
          char name[128];
          std::snprintf(name, sizeof(name), "n %td (+%td rim, %td others flagged) %s %s %s", n,
            c.Rim, c.Flagged, heatKernel ? "HeatKernel" : "FiniteVolume",
            hemisphere ? "hemisphere" : "disk", dirichlet ? "Dirichlet" : "Neumann");
          if (!c.Pairs.Outcome.Ok)
          {
            std::printf("%s: %s\n", name, c.Pairs.Outcome.Message.c_str());
            continue;
          }
          const double(&exact)[10] = hemisphere
            ? (dirichlet ? shapes::HemisphereDirichlet : shapes::HemisphereNeumann)
            : (dirichlet ? shapes::DiskDirichlet : shapes::DiskNeumann);
          shapes::LargestCapError(name, c.Pairs.Values, dirichlet ? 0 : 1, exact);
        }
      }
    }
  }
  return 0;
}
