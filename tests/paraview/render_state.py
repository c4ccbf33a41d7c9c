"""Loads a ParaView state file as the GUI does and renders its view.

    pvbatch render_state.py STATE IMAGE

Fails unless the state shows the run's soil coloured by the equivalent
plastic strain and the penetrator, and the picture has more than a handful of
colours (a state whose readers point nowhere renders an empty, single-colour
view).
"""

import sys

from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
import numpy

state, image = sys.argv[1:3]
simple.LoadState(state)
view = simple.GetActiveView() or simple.GetRenderView()
sources = simple.GetSources()
names = [name for name, _ in sources.keys()]
failures = []
for series in ("solution.pvd", "penetrator.pvd"):
    if series not in names:
        failures.append(f"the state has no reader of {series}: {names}")
# The view's own representations: asking for a source's display properties
# would create (and show) one for every source.
coloured = [representation.ColorArrayName[1] for representation in view.Representations
            if representation.Visibility and hasattr(representation, "ColorArrayName")]
if "equivalent_plastic_strain" not in coloured:
    failures.append(f"nothing shown is coloured by equivalent_plastic_strain: {coloured}")
simple.SaveScreenshot(image, view, ImageResolution=[640, 480])
reader = vtkPNGReader()
reader.SetFileName(image)
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
colours = len(numpy.unique(pixels.reshape(len(pixels), -1), axis=0))
print(f"{image}: {colours} colours")
if colours <= 16:
    failures.append(f"{image} has only {colours} colours: blank")
print(f"{3 - len(failures)} passed, {len(failures)} failed")
for failure in failures:
    print("FAILED: " + failure)
# Released before the interpreter's teardown, which otherwise destroys the
# loaded state's render window after its GLX context (an X error, exit 1).
simple.Delete(view)
sys.exit(1 if failures else 0)
