"""The cost of laplacebeltrami.laplacian over the filter it runs: the time of laplacian(points) on
N random unit-sphere points against vtkLaplaceBeltramiOperator alone (ExportOperator on,
ComputeMeanCurvature off) on a vtkPolyData already holding those points, and against the filter
with Smoothing off as well (as laplacian runs it: smoothing changes only pointwise arrays);
medians of R runs, interleaved so that a change of the machine's load hits all alike. Not a test.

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
from laplacebeltrami import numpy_api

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


outputs = []


def time_filter(smoothing=True):
    operator = lb.vtkLaplaceBeltramiOperator()
    operator.ExportOperatorOn()
    operator.ComputeMeanCurvatureOff()
    operator.SetSmoothing(smoothing)
    operator.SetInputData(cloud)
    start = time.perf_counter()
    operator.Update()
    elapsed = time.perf_counter() - start
    outputs[:] = [operator.GetOutput()]
    return elapsed


def time_function(**options):
    start = time.perf_counter()
    S, A = lb.laplacian(points, **options)[:2]
    elapsed = time.perf_counter() - start
    assert S.shape == (args.points, args.points)
    return elapsed


print("%d random unit-sphere points, %d runs each; load average before: %s"
      % (args.points, args.repeats, " ".join("%.2f" % x for x in os.getloadavg())))
times = {"filter": [], "unsmoothed": [], "laplacian": [], "rows": []}
for _ in range(args.repeats):
    times["filter"].append(time_filter())
    times["unsmoothed"].append(time_filter(smoothing=False))
    times["laplacian"].append(time_function())
    if args.rows:
        times["rows"].append(time_function(return_rows=True))
base = statistics.median(times["filter"])
print("%-44s %8s %8s   runs" % ("", "median s", "ratio"))
for key, label in (("filter", "Operator filter (ExportOperator)"),
                   ("unsmoothed", "Operator filter, Smoothing off too"),
                   ("laplacian", "laplacian(points)"), ("rows", "laplacian(points, return_rows=True)")):
    if times[key]:
        median = statistics.median(times[key])
        print("%-44s %8.2f %8.3f   %s" % (label, median, median / base, " ".join("%.2f" % t for t in times[key])))
# What laplacian adds to the filter, timed on its own (a figure the load barely moves): the
# vtkPolyData on the numpy points and S, A from the exported arrays (medians of 5).
steps = []
for _ in range(5):
    start = time.perf_counter()
    numpy_api._input(points)
    middle = time.perf_counter()
    numpy_api._matrices(outputs[0])
    steps.append((middle - start, time.perf_counter() - middle))
wrap, matrices = (statistics.median(column) for column in zip(*steps))
print("added by laplacian: points to VTK %.4f s, S and A to SciPy %.4f s: %.5f of the filter's median"
      % (wrap, matrices, (wrap + matrices) / base))
print("load average after: %s" % " ".join("%.2f" % x for x in os.getloadavg()))
