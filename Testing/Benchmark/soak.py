#!/usr/bin/env python3
"""Soak benchmark: does a long session grow? In one process it runs RUNS times a
Normals -> Area Elements -> Eigenvectors -> Operator chain on a POINTS-point cloud, the filters
made anew for each run and dropped after it, and CANCELLED runs of the same chain spread evenly
among them, each aborted from a progress observer (of the stage i % 4, at its first progress
event), and prints the resident memory (VmRSS) after every 50 runs of either kind.

  /usr/bin/python3 soak.py --build BUILD [--runs 500] [--cancelled 200] [--points 20000]
      plain VTK: vtkmodules and the laplacebeltrami package of BUILD
  pvpython soak.py --build BUILD --proxies [...]
      ParaView: the plugin of BUILD, the chain made of proxies on a PVTrivialProducer and the
      proxies deleted (Delete) after every run; the cancelled runs abort the server-side filter

Target (issue 29): no growth beyond 5 % of the resident memory after the first 50 runs, the
cancelled runs included. The last line says whether it is met; the exit code is 0 either way
unless a run gives a wrong output (a benchmark, not a test)."""
import argparse
import math
import os
import sys
import time


def rss_mb():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def sphere_cloud(n):
    """n points of the Fibonacci spiral on the unit sphere, with a point array "Tag"."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    points = vtkPoints()
    points.SetDataTypeToDouble()
    points.SetNumberOfPoints(n)
    tag = vtkDoubleArray()
    tag.SetName("Tag")
    tag.SetNumberOfTuples(n)
    golden = math.pi * (3.0 - math.sqrt(5.0))
    for i in range(n):
        z = 1.0 - (2.0 * i + 1.0) / n
        r = math.sqrt(1.0 - z * z)
        points.SetPoint(i, r * math.cos(golden * i), r * math.sin(golden * i), z)
        tag.SetValue(i, i)
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    cloud.GetPointData().AddArray(tag)
    return cloud


class PlainChain:
    """The chain as VTK filters (vtkmodules and the laplacebeltrami package)."""

    def __init__(self, build):
        sys.path.insert(0, os.path.join(build, "lib", "python3", "dist-packages"))
        import laplacebeltrami
        self.lb = laplacebeltrami

    def run(self, cloud, cancel_stage=None):
        lb = self.lb
        stages = [lb.vtkLaplaceBeltramiNormals(), lb.vtkLaplaceBeltramiAreaElements(),
                  lb.vtkLaplaceBeltramiEigenvectors(), lb.vtkLaplaceBeltramiOperator()]
        stages[0].SetInputData(cloud)
        for previous, stage in zip(stages, stages[1:]):
            stage.SetInputConnection(previous.GetOutputPort())
        if cancel_stage is not None:
            target = stages[cancel_stage]
            target.AddObserver("ProgressEvent", lambda caller, event: caller.SetAbortExecute(1))
        stages[-1].Update()
        out = stages[-1].GetOutput()
        return out.GetNumberOfPoints(), out.GetPointData().GetArray("Eigenvector_001_Laplacian")


class ProxyChain:
    """The chain as ParaView proxies, deleted after every run."""

    def __init__(self, build):
        import paraview.simple as simple
        self.simple = simple
        plugin = os.path.join(build, "lib", "paraview-plugins", "LaplaceBeltrami",
                              "LaplaceBeltrami.so")
        # The proxies' constructors go into the namespace given (an empty one reads as none).
        self.ns = {"__name__": "soak"}
        simple.LoadPlugin(plugin, remote=False, ns=self.ns)
        self.producer = None

    def run(self, cloud, cancel_stage=None):
        simple = self.simple
        if self.producer is None:
            self.producer = simple.PVTrivialProducer()
            self.producer.GetClientSideObject().SetOutput(cloud)
        stages = []
        source = self.producer
        for name in ("LaplaceBeltramiNormals", "LaplaceBeltramiAreaElements",
                     "LaplaceBeltramiEigenvectors", "LaplaceBeltramiOperator"):
            source = self.ns[name](Input=source)
            stages.append(source)
        stages[-1].SelectInputArray = ["POINTS", "Eigenvector_001"]
        if cancel_stage is not None:
            target = stages[cancel_stage].GetClientSideObject()
            target.AddObserver("ProgressEvent", lambda caller, event: caller.SetAbortExecute(1))
        stages[-1].UpdatePipeline()
        out = stages[-1].GetClientSideObject().GetOutputDataObject(0)
        result = (out.GetNumberOfPoints(), out.GetPointData().GetArray("Eigenvector_001_Laplacian"))
        for stage in reversed(stages):
            simple.Delete(stage)
        return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True, help="the build directory")
    parser.add_argument("--proxies", action="store_true", help="ParaView proxies (pvpython)")
    parser.add_argument("--runs", type=int, default=500)
    parser.add_argument("--cancelled", type=int, default=200)
    parser.add_argument("--points", type=int, default=20000)
    args = parser.parse_args()

    chain = ProxyChain(args.build) if args.proxies else PlainChain(args.build)
    cloud = sphere_cloud(args.points)
    kind = "pvpython proxies" if args.proxies else "python3 vtkmodules"
    print("soak: %s, %d runs + %d cancelled, %d points, RSS at start %.1f MB"
          % (kind, args.runs, args.cancelled, args.points, rss_mb()), flush=True)
    reference = None
    peak_after = 0.0
    start = time.time()
    total = args.runs + args.cancelled
    for run in range(1, total + 1):
        # The cancelled runs spread evenly among the others, so that a shortened soak has both.
        cancelled = run * args.cancelled // total > (run - 1) * args.cancelled // total
        points, laplacian = chain.run(cloud, (run % 4) if cancelled else None)
        if cancelled and points != 0:
            sys.exit("soak: cancelled run %d gave %d points instead of an empty output" % (run, points))
        if not cancelled and (points != args.points or laplacian is None):
            sys.exit("soak: run %d gave %d points, Eigenvector_001_Laplacian %s"
                     % (run, points, "missing" if laplacian is None else "present"))
        if run % 50 == 0 or run == total:
            rss = rss_mb()
            if reference is None:
                reference = rss
            else:
                peak_after = max(peak_after, rss)
            done_cancelled = run * args.cancelled // total
            print("soak: after %4d runs (%d of them cancelled) RSS %.1f MB, %.2f s per run so far"
                  % (run, done_cancelled, rss, (time.time() - start) / run), flush=True)
    if reference is None or peak_after == 0.0:
        print("soak: too few runs to measure growth after the first 50")
        return
    growth = 100.0 * (peak_after - reference) / reference
    print("soak: RSS after run 50 %.1f MB, highest later %.1f MB: growth %+.2f %% (target <= 5 %%: %s)"
          % (reference, peak_after, growth, "met" if growth <= 5.0 else "MISSED"))


if __name__ == "__main__":
    main()
