"""ParaView pipeline pieces shared by the penetrator run scripts.

A run directory holds solution.pvd (the soil, written by
ExplicitDynamics::write_output) and penetrator.pvd (the penetrator surface,
written by PenetratorSurfaceOutput), both with the blow numbers as time values.
An axisymmetric run is an r-z half-plane in the x-y plane of the files (x = r,
y = z, the axis along y); a 3D run has the axis along z. For a picture the
half-plane is turned so that its axis is ParaView's z axis and then swept
around it by the rotational extrusion.
"""

import os

from paraview import simple

SOIL_SERIES = "solution.pvd"
PENETRATOR_SERIES = "penetrator.pvd"
PLASTIC_STRAIN = "equivalent_plastic_strain"


def open_series(run_directory, name, required=True):
    """A PVD reader of run_directory/name, or None if it is absent and not required."""
    path = os.path.abspath(os.path.join(run_directory, name))
    if not os.path.isfile(path):
        if required:
            raise SystemExit(f"{path} does not exist: is {run_directory} a run directory?")
        return None
    reader = simple.PVDReader(registrationName=name, FileName=path)
    reader.UpdatePipelineInformation()
    return reader


def is_axisymmetric(soil_reader):
    """True for the r-z half-plane: every point has a zero third coordinate."""
    soil_reader.UpdatePipeline(soil_reader.TimestepValues[0] if soil_reader.TimestepValues else 0.0)
    bounds = soil_reader.GetDataInformation().GetBounds()
    return bounds[4] == 0.0 and bounds[5] == 0.0


def share_of_the_body(soil_reader):
    """The part of the body of revolution a 3D soil domain holds: 1/4 for the quarter cylinder x, y >= 0
    (Soil domain/Geometry = 3D), 1/2 for a half cylinder, 1 for a whole one. The axisymmetric r-z
    half-plane stands for the whole body (1)."""
    if is_axisymmetric(soil_reader):
        return 1.0
    bounds = soil_reader.GetDataInformation().GetBounds()
    # Symmetry-plane coordinates are written as exact zeros, but allow for float32 round-off.
    tolerance = 1e-9 * max(abs(value) for value in bounds)
    halved = [bounds[0] >= -tolerance, bounds[2] >= -tolerance]
    return 0.5 ** sum(halved)


def time_value_of(reader, blow):
    """The reader's time value for the blow, matched to 1e-9, or SystemExit naming the ones there are."""
    for time in reader.TimestepValues:
        if abs(time - blow) <= 1e-9 * max(1.0, abs(blow)):
            return time
    raise SystemExit(
        f"blow {blow:g} is not a time value of {reader.FileName}: it has {list(reader.TimestepValues)}")


def in_three_dimensions(source, axisymmetric, angle):
    """The boundary surface of the source with the axis along z; a half-plane swept by `angle` degrees."""
    surface = simple.ExtractSurface(Input=source)
    if not axisymmetric:
        return surface
    # Rotating by 90 degrees about x takes (r, z, 0) to (r, 0, z).
    upright = simple.Transform(Input=surface)
    upright.Transform = "Transform"
    upright.Transform.Rotate = [90.0, 0.0, 0.0]
    swept = simple.RotationalExtrusion(Input=upright)
    swept.Resolution = max(8, int(round(angle / 5.0)))
    swept.Angle = angle
    swept.Capping = 1
    return swept


def show_run(view, soil_reader, penetrator_reader, axisymmetric, strain_range=None):
    """The sensible view of a run: the soil cut open (a quarter removed) and coloured by the
    equivalent plastic strain, the penetrator whole in grey. Returns the soil's display."""
    soil = in_three_dimensions(soil_reader, axisymmetric, 270.0)
    soil_display = simple.Show(soil, view)
    simple.ColorBy(soil_display, ("POINTS", PLASTIC_STRAIN))
    lookup_table = simple.GetColorTransferFunction(PLASTIC_STRAIN)
    lookup_table.ApplyPreset("Cool to Warm", True)
    if strain_range is not None:
        lookup_table.RescaleTransferFunction(strain_range[0], strain_range[1])
        lookup_table.AutomaticRescaleRangeMode = "Never"
    soil_display.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(lookup_table, view)
    bar.Title = "equivalent plastic strain"
    bar.ComponentTitle = ""
    if penetrator_reader is not None:
        penetrator = in_three_dimensions(penetrator_reader, axisymmetric, 360.0)
        penetrator_display = simple.Show(penetrator, view)
        penetrator_display.ColorArrayName = [None, ""]
        penetrator_display.AmbientColor = penetrator_display.DiffuseColor = [0.75, 0.75, 0.78]
        penetrator_display.Specular = 0.4
    view.OrientationAxesVisibility = 1
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    return soil_display


def look_into_the_cut(view, soil_reader, axisymmetric):
    """Camera in the removed quarter (x > 0, y < 0), above the surface, looking at the axis."""
    bounds = soil_reader.GetDataInformation().GetBounds()
    if axisymmetric:
        radius, bottom, top = bounds[1], bounds[2], bounds[3]
    else:
        radius = max(abs(b) for b in bounds[0:4])
        bottom, top = bounds[4], bounds[5]
    size = max(radius, top - bottom)
    centre = [0.0, 0.0, 0.5 * (top + bottom)]
    view.CameraFocalPoint = centre
    view.CameraPosition = [2.2 * size, -2.2 * size, centre[2] + 1.6 * size]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 0
    view.ResetCamera(False)
