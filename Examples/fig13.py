"""The paper's Fig. 13: a real scan rebuilt from its first 100, 500, 1000 and 1500 eigenvectors.

usage: xvfb-run -a pvbatch Examples/fig13.py OUTPUT_DIR [--plugin PLUGIN.so]
           [--scan Testing/Data/scans/dragon_437k.ply] [--bases 100,500,1000,1500]
           [--pairs-per-slice P] [--gallery Examples/images]

The vertices of the scan (a PLY mesh; the Stanford dragon of .ci/fetch-scans by default, the
original 437 645-point scan) are the cloud: one LaplaceBeltramiEigenvectors run computes the
largest number of bases (spectrum slicing above 500 pairs), then one LaplaceBeltramiReconstruction
per count projects the points on the first bases of those arrays (Eq. 18). The mesh's triangles
only draw the rebuilt points as a surface; the operator never sees them. Prints the time of the
eigensolve and of everything, and the largest and mean ReconstructionError per count (in units
of the scan's bounding-box diagonal), and checks that the error falls as bases are added.

Writes OUTPUT_DIR/fig13_reconstruction.png (the counts side by side), and with --gallery a copy
into that folder (Examples/images for the README).
"""
import os
import shutil
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from lbo_images import SCANS, example_arguments, frame_and_save, tile  # noqa: E402
from paraview.simple import (  # noqa: E402
    CreateView, Delete, LoadPlugin, PVTrivialProducer, Show)
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYReader  # noqa: E402

scans = SCANS
parser = example_arguments(__doc__)
parser.add_argument("--scan", default=os.path.join(scans, "dragon_437k.ply"))
parser.add_argument("--bases", default="100,500,1000,1500")
parser.add_argument("--pairs-per-slice", type=int, default=0,
                    help="PairsPerSlice of the eigensolve (0: automatic, slices of 250 above 500)")
parser.add_argument("--gallery", help="also copy the picture into this folder")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, remote=False, ns=globals())
PANEL = [480, 400]
bases = sorted(int(b) for b in args.bases.split(","))

if not os.path.exists(args.scan):
    sys.exit("missing scan %s: run .ci/fetch-scans" % args.scan)
reader = vtkPLYReader()
reader.SetFileName(args.scan)
reader.Update()
mesh = reader.GetOutput()
xyz = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
diagonal = float(np.linalg.norm(np.ptp(xyz, axis=0)))
scan = PVTrivialProducer()
scan.GetClientSideObject().SetOutput(mesh)


def panel(source, path, title):
    """The rebuilt surface from the front, grey and lit, as the paper draws it."""
    view = CreateView("RenderView", ViewSize=PANEL, OrientationAxesVisibility=0,
                      UseColorPaletteForBackground=0, Background=[1, 1, 1])
    display = Show(source, view, Representation="Surface")
    display.ColorArrayName = ["POINTS", ""]
    display.DiffuseColor = [0.78, 0.78, 0.8]
    display.AmbientColor = [0.78, 0.78, 0.8]
    display.Specular = 0.2
    return frame_and_save(view, source, (0, 0, 1), (0, 1, 0), title, path, PANEL)


start = time.time()
eigen = LaplaceBeltramiEigenvectors(  # noqa: F821
    Input=scan, NumberOfEigenpairs=bases[-1], PairsPerSlice=args.pairs_per_slice)
eigen.UpdatePipeline()
solved = time.time() - start
print("fig13: %d eigenpairs of %d points: %.1f s" % (bases[-1], len(xyz), solved), flush=True)
paths = []
previous = None
for b in bases:
    rebuilt = LaplaceBeltramiReconstruction(Input=eigen, NumberOfBases=b)  # noqa: F821
    rebuilt.UpdatePipeline()
    # The filter's own output (builtin session): Fetch would copy the 1500 arrays passed through.
    output = rebuilt.GetClientSideObject().GetOutputDataObject(0)
    error = numpy_support.vtk_to_numpy(output.GetPointData().GetArray("ReconstructionError"))
    mean = float(np.mean(error))
    print("fig13: %4d bases: ReconstructionError max %.2e, mean %.2e of the diagonal"
          % (b, error.max() / diagonal, mean / diagonal), flush=True)
    if previous is not None and not mean < previous:
        sys.exit("the reconstruction error did not fall from %g to %g with %d bases"
                 % (previous, mean, b))
    previous = mean
    paths.append(panel(rebuilt, os.path.join(args.output, "_r%d.png" % b), "%d bases" % b))
    Delete(rebuilt)
print("fig13: eigensolve %.1f s, everything %.1f s" % (solved, time.time() - start))
picture = os.path.join(args.output, "fig13_reconstruction.png")
tile(paths, len(paths), picture)
if args.gallery:
    os.makedirs(args.gallery, exist_ok=True)
    shutil.copy(picture, os.path.join(args.gallery, "fig13_reconstruction.png"))
    print("copied into", args.gallery)
