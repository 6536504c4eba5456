"""Picture helpers shared by the examples that write the gallery (pvbatch)."""
import argparse
import os

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402


HERE = os.path.dirname(os.path.abspath(__file__))
SCANS = os.path.join(HERE, "..", "Testing", "Data", "scans")


def example_arguments(doc):
    """The arguments every gallery example takes: the output folder and the plugin (by default
    the one of build/ beside the examples)."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("output")
    parser.add_argument("--plugin", default=os.path.join(
        HERE, "..", "build", "lib", "paraview-plugins", "LaplaceBeltrami", "LaplaceBeltrami.so"))
    return parser


def frame_and_save(view, source, direction, up, title, path, size):
    """Looks at `source` from `direction` (its bounds' centre in the middle), puts `title` on
    top, saves the view as `path` and deletes it. Returns path."""
    from paraview.simple import Delete, SaveScreenshot, Show, Text
    bounds = source.GetDataInformation().GetBounds()
    centre = np.array([bounds[0] + bounds[1], bounds[2] + bounds[3], bounds[4] + bounds[5]]) / 2
    view.CameraFocalPoint = centre
    view.CameraPosition = centre + np.array(direction)
    view.CameraViewUp = list(up)
    view.ResetCamera()
    view.GetActiveCamera().Dolly(1.3)
    Show(Text(Text=title), view, FontSize=18, Color=[0.1, 0.1, 0.1], WindowLocation="Upper Center")
    SaveScreenshot(path, view, ImageResolution=size)
    Delete(view)
    return path


def tile(paths, columns, output):
    """Puts equally sized PNGs side by side, `columns` per row, into one PNG."""
    images = []
    for path in paths:
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        w, h, _ = image.GetDimensions()
        pixels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[::-1, :, :3]
        images.append(pixels)
        os.remove(path)
    while len(images) % columns:
        images.append(np.full_like(images[0], 255))
    rows = [np.hstack(images[i:i + columns]) for i in range(0, len(images), columns)]
    plt.imsave(output, np.vstack(rows))
    print("wrote", output)
