"""The cost of laplacebeltrami.laplacian over the filter it runs: the time of laplacian(points) on
N random unit-sphere points against vtkLaplaceBeltramiOperator alone (ExportOperator on,
ComputeMeanCurvature off) on a vtkPolyData already holding those points; medians of R runs,
interleaved so that a change of the machine's load hits both alike. Not a test.

usage: PYTHONPATH=build/lib/python3/dist-packages nice -n 10 /usr/bin/python3 \\
           Testing/Benchmark/bench_numpy_laplacian.py [--points 1000000] [--repeats 3] [--rows]
"""
import argparse
import os
import statistics
import time

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

import laplacebeltrami as lb

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--points", type=int, default=1000000)
parser.add_argument("--repeats", type=int, default=3)
parser.add_argument("--rows", action="store_true", help="also time laplacian(points, return_rows=True)")
args = parser.parse_args()

rng = np.random.default_rng(7)
points = rng.normal(size=(args.points, 3))
points /= np.linalg.norm(points, axis=1)[:, None]
vtk_points = vtkPoints()
vtk_points.SetData(numpy_support.numpy_to_vtk(points, deep=True))
cloud = vtkPolyData()
cloud.SetPoints(vtk_points)


def time_filter():
    operator = lb.vtkLaplaceBeltramiOperator()
    operator.ExportOperatorOn()
    operator.ComputeMeanCurvatureOff()
    operator.SetInputData(cloud)
    start = time.perf_counter()
    operator.Update()
    return time.perf_counter() - start


def time_function(**options):
    start = time.perf_counter()
    S, A = lb.laplacian(points, **options)[:2]
    elapsed = time.perf_counter() - start
    assert S.shape == (args.points, args.points)
    return elapsed


print("%d random unit-sphere points, %d runs each; load average before: %s"
      % (args.points, args.repeats, " ".join("%.2f" % x for x in os.getloadavg())))
times = {"filter": [], "laplacian": [], "rows": []}
for _ in range(args.repeats):
    times["filter"].append(time_filter())
    times["laplacian"].append(time_function())
    if args.rows:
        times["rows"].append(time_function(return_rows=True))
base = statistics.median(times["filter"])
print("%-44s %8s %8s   runs" % ("", "median s", "ratio"))
for key, label in (("filter", "vtkLaplaceBeltramiOperator (ExportOperator)"), ("laplacian", "laplacian(points)"),
                   ("rows", "laplacian(points, return_rows=True)")):
    if times[key]:
        median = statistics.median(times[key])
        print("%-44s %8.2f %8.3f   %s" % (label, median, median / base, " ".join("%.2f" % t for t in times[key])))
print("load average after: %s" % " ".join("%.2f" % x for x in os.getloadavg()))
