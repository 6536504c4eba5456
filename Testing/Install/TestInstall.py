"""A real install, used from its prefix as a user would: `cmake --install BUILD --prefix P` into a
fresh temporary prefix, then

1. Python: /usr/bin/python3 with PYTHONPATH=P/lib/python3/dist-packages imports laplacebeltrami
   from P (its __init__.py), whose docstring names every class it exports, and computes the area
   elements of a sphere cloud (sum 4 pi within 1 %, the bound of the pvpython test), also with
   its numpy function area_elements (numpy_api.py from P, the same values bit for bit);
2. ParaView: pvpython with PV_PLUGIN_CONFIG_FILE=P/lib/paraview-plugins/LaplaceBeltrami.plugins.xml
   (Auto Load, no LoadPlugin), and again with PV_PLUGIN_PATH=P/lib/paraview-plugins/LaplaceBeltrami,
   offers the filters from the plugin in P and runs Eigenvectors on a sphere (l(l+1) within 5 %),
   printing no unexpected ParaView message;
3. C++: a separate project (Consumer/) configured with CMAKE_PREFIX_PATH=P only finds
   LaplaceBeltrami in P (find_package), builds, and its program computes the sphere's spectrum
   (l(l+1) within 5 %) with the library from P.

usage: /usr/bin/python3 TestInstall.py BUILD_DIR WORK_DIR PVPYTHON
"""
import os
import shutil
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "Python"))
import ParaViewMessages  # noqa: E402

build, work, pvpython = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
prefix = os.path.join(work, "prefix")
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def run(command, env=None, cwd=None):
    """Runs command, returns (exit code, output), echoing the output."""
    print("$ " + " ".join(command))
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=env, cwd=cwd or work)
    print(done.stdout)
    return done.returncode, done.stdout


def clean_env(**extra):
    """The environment without the build tree's paths, plus extra."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PV_PLUGIN_PATH", "PV_PLUGIN_CONFIG_FILE", "LD_LIBRARY_PATH")}
    env.update(extra)
    return env


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
code, _ = run(["cmake", "--install", build, "--prefix", prefix])
check(code == 0, "cmake --install into " + prefix)
site = os.path.join(prefix, "lib", "python3", "dist-packages")
plugins_xml = os.path.join(prefix, "lib", "paraview-plugins", "LaplaceBeltrami.plugins.xml")
plugin_dir = os.path.join(prefix, "lib", "paraview-plugins", "LaplaceBeltrami")
check(os.path.exists(os.path.join(site, "laplacebeltrami", "__init__.py")), "installed __init__.py")
check(os.path.exists(os.path.join(site, "laplacebeltrami", "numpy_api.py")), "installed numpy_api.py")
check(os.path.exists(plugins_xml), "installed LaplaceBeltrami.plugins.xml")

# 1. Python.
script = """
import math, laplacebeltrami as lb
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
import numpy as np
assert lb.__file__.startswith(%r), lb.__file__
n = 3000
i = np.arange(n) + 0.5
z = 1 - 2 * i / n
r = np.sqrt(1 - z * z)
phi = math.pi * (3 - math.sqrt(5)) * np.arange(n)
points = vtkPoints()
points.SetData(numpy_support.numpy_to_vtk(np.column_stack((r * np.cos(phi), r * np.sin(phi), z)), deep=True))
cloud = vtkPolyData()
cloud.SetPoints(points)
areas = lb.vtkLaplaceBeltramiAreaElements()
areas.SetInputData(cloud)
areas.Update()
total = numpy_support.vtk_to_numpy(areas.GetOutput().GetPointData().GetArray("AreaElement")).sum()
print("total area / 4 pi - 1 = %%.5f" %% (total / (4 * math.pi) - 1))
assert abs(total / (4 * math.pi) - 1) < 0.01
# The numpy functions from the prefix: the same areas as the filter, bit for bit.
assert lb.numpy_api.__file__.startswith(%r), lb.numpy_api.__file__
assert np.array_equal(lb.area_elements(numpy_support.vtk_to_numpy(points.GetData())),
                      numpy_support.vtk_to_numpy(areas.GetOutput().GetPointData().GetArray("AreaElement")))
classes = sorted(c for c in dir(lb) if c.startswith("vtkLaplaceBeltrami"))
print("classes:", classes)
missing = [c for c in classes if c not in lb.__doc__]
assert not missing, "the package docstring does not mention %%s" %% missing
""" % (prefix, prefix)
code, out = run(["/usr/bin/python3", "-c", script], env=clean_env(PYTHONPATH=site))
check(code == 0, "python3 imports laplacebeltrami from the prefix, its docstring names every class, "
      "and it computes the sphere's area")

# 2. ParaView, both ways of finding the plugin.
script = """
import sys
from paraview.simple import *
from paraview import servermanager
from paraview.modules.vtkRemotingCore import vtkPVPluginTracker
from vtkmodules.util import numpy_support
import numpy as np, math
tracker = vtkPVPluginTracker.GetInstance()
files = [tracker.GetPluginFileName(i) for i in range(tracker.GetNumberOfPlugins())
         if tracker.GetPluginName(i) == "LaplaceBeltrami"]
loaded = [tracker.GetPluginLoaded(i) for i in range(tracker.GetNumberOfPlugins())
          if tracker.GetPluginName(i) == "LaplaceBeltrami"]
print("plugin files", files, "loaded", loaded)
assert files and all(f.startswith(%r) for f in files) and any(loaded), files
sphere = Sphere(Radius=1.0, ThetaResolution=80, PhiResolution=80)  # a unit-sphere mesh
eigen = LaplaceBeltramiEigenvectors(Input=sphere, NumberOfEigenpairs=9)
eigen.UpdatePipeline()
values = numpy_support.vtk_to_numpy(servermanager.Fetch(eigen, idx=1).GetColumnByName("Eigenvalue"))
exact = np.array([2.0] * 3 + [6.0] * 5)
print("eigenvalues", values)
assert np.all(np.abs(values[1:] / exact - 1) < 0.05)
""" % prefix
for variable, value in (("PV_PLUGIN_CONFIG_FILE", plugins_xml), ("PV_PLUGIN_PATH", plugin_dir)):
    code, out = run([pvpython, "--force-offscreen-rendering", "-c", script], env=clean_env(**{variable: value}))
    bad = ParaViewMessages.unexpected(out)
    check(code == 0 and not bad, "pvpython with %s finds the installed plugin and runs it (unexpected: %s)"
          % (variable, bad))

# 3. C++.
consumer = os.path.join(work, "consumer")
code, out = run(["cmake", "-S", os.path.join(here, "Consumer"), "-B", consumer,
                 "-DCMAKE_PREFIX_PATH=" + prefix, "-DCMAKE_BUILD_TYPE=Release"], env=clean_env())
check(code == 0, "find_package(LaplaceBeltrami) in a C++ project with CMAKE_PREFIX_PATH=prefix")
check("LaplaceBeltrami_DIR=" + os.path.join(prefix, "lib", "cmake", "LaplaceBeltrami") in out,
      "found the package in the prefix, not in the build tree")
check("LaplaceBeltrami_PYTHONPATH=" + site in out and "LaplaceBeltrami_PLUGIN=" + plugin_dir in out,
      "the package names the installed Python folder and plugin")
code, out = run(["cmake", "--build", consumer], env=clean_env())
check(code == 0, "the C++ consumer builds")
program = os.path.join(consumer, "consumer")
code, libs = run(["ldd", program], env=clean_env())
line = next((l for l in libs.splitlines() if "libLaplaceBeltramiFilters" in l), "")
check(os.path.join(prefix, "lib") in line, "the program links the installed library: " + line.strip())
code, out = run([program], env=clean_env())
check(code == 0 and "PASS" in out, "the C++ program computes the sphere's spectrum")

print("TestInstall: %d checks failed" % len(failures))
sys.exit(1 if failures else 0)
