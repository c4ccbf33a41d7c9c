"""Plastic zone of a penetrator run, measured by ParaView's own filters and rendered.

    xvfb-run -a pvbatch scripts/paraview/plastic_zone.py RUN_DIRECTORY \
        --threshold 0.01 --blows 10 50 100 --output-directory OUT

For each chosen blow (a time value of RUN_DIRECTORY/solution.pvd):
  - the zone: the part of the soil where equivalent_plastic_strain is at
    least the threshold, cut out by a Clip on that scalar. write_output gives
    each cell its own copies of its vertices, all carrying the cell's mean, so
    the field is constant in each cell and the clip keeps whole cells: exactly
    those whose mean reaches the threshold (solver/plastic_zone.h). (ParaView
    5.11's Threshold filter selects the same cells but crashes in a few
    percent of runs inside vtkExtractCells, seen here with Debian's build;
    the Clip does not.)
  - depth below tip: the tip height (field data tip_height_m of
    penetrator.pvd at that blow) minus the lowest axial coordinate of the
    zone's points (the bounds of the clipped zone);
  - radius: the largest distance of the zone's points from the axis
    (a Calculator, then its range);
  - volume: IntegrateVariables. An axisymmetric run is the r-z half-plane,
    whose area integral is not a volume: a Calculator gives the points
    2 pi r, and its integral over the zone's area is the volume of revolution
    (Pappus). This is exact for the straight-sided cells, where the
    rotational extrusion would only give the swept surface, not its volume.
An empty zone has depth, radius and volume zero.

Writes OUT/plastic_zone.csv
(blow,plastic_zone_depth_below_tip_m,plastic_zone_radius_m,plastic_zone_volume_m3)
and OUT/plastic_zone_blow_<blow>.png: the soil cut open, coloured by the
equivalent plastic strain (one colour scale for all the chosen blows), the
penetrator in grey, an axisymmetric run swept around its axis into 3D.
Rendering needs an X display: run it under xvfb-run as above; with
--no-images it also runs in plain pvpython.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from paraview import simple  # noqa: E402

import penetrator_view  # noqa: E402

CSV_HEADER = "blow,plastic_zone_depth_below_tip_m,plastic_zone_radius_m,plastic_zone_volume_m3"


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_directory", help="directory with solution.pvd and penetrator.pvd")
    parser.add_argument("--threshold", type=float, required=True,
                        help="equivalent plastic strain at which a cell counts as plastic (> 0)")
    parser.add_argument("--blows", type=float, nargs="+",
                        help="time values (blow numbers) to measure; default: every frame")
    parser.add_argument("--output-directory", default=None,
                        help="where plastic_zone.csv and the images go (default: the run directory)")
    parser.add_argument("--image-size", type=int, nargs=2, default=[1200, 900], metavar=("WIDTH", "HEIGHT"))
    parser.add_argument("--no-images", action="store_true", help="only the table, no rendering")
    arguments = parser.parse_args()
    if not arguments.threshold > 0.0:
        parser.error(f"--threshold = {arguments.threshold:g} is outside the allowed range (0, inf)")
    return arguments


class PlasticZoneFilters:
    """The zone, its points' distance from the axis and its revolution-weighted integral."""

    def __init__(self, soil_reader, axisymmetric, threshold):
        self.axisymmetric = axisymmetric
        self.zone = simple.Clip(Input=soil_reader)
        self.zone.ClipType = "Scalar"
        self.zone.Scalars = ["POINTS", penetrator_view.PLASTIC_STRAIN]
        self.zone.Value = threshold
        self.zone.Invert = 0  # keep the values above the threshold
        self.axis_distance = simple.Calculator(Input=self.zone)
        self.axis_distance.ResultArrayName = "axis_distance_m"
        self.axis_distance.Function = "abs(coordsX)" if axisymmetric else "sqrt(coordsX^2+coordsY^2)"
        if axisymmetric:
            weight = simple.Calculator(Input=self.zone)
            weight.ResultArrayName = "revolution_weight_m"
            weight.Function = f"2*{math.pi!r}*coordsX"
            self.integral = simple.IntegrateVariables(Input=weight)
        else:
            self.integral = simple.IntegrateVariables(Input=self.zone)
        self.integral.DivideCellDataByVolume = 0

    def measure(self, time, tip_height):
        """(depth below tip, radius, volume) at the time value."""
        self.zone.UpdatePipeline(time)
        information = self.zone.GetDataInformation()
        if information.GetNumberOfCells() == 0:
            return 0.0, 0.0, 0.0
        lowest = information.GetBounds()[2 if self.axisymmetric else 4]
        self.axis_distance.UpdatePipeline(time)
        radius = self.axis_distance.PointData["axis_distance_m"].GetRange()[1]
        self.integral.UpdatePipeline(time)
        if self.axisymmetric:
            volume = self.integral.PointData["revolution_weight_m"].GetRange()[0]
        else:
            volume = self.integral.CellData["Volume"].GetRange()[0]
        return tip_height - lowest, radius, volume


def tip_height_at(penetrator_reader, time):
    penetrator_reader.UpdatePipeline(time)
    return penetrator_reader.FieldData["tip_height_m"].GetRange()[0]


def render(soil_reader, penetrator_reader, axisymmetric, blows, strain_range, image_size, output_directory):
    view = simple.CreateView("RenderView")
    view.ViewSize = image_size
    penetrator_view.show_run(view, soil_reader, penetrator_reader, axisymmetric, strain_range)
    written = []
    for blow in blows:
        view.ViewTime = blow
        soil_reader.UpdatePipeline(blow)
        penetrator_view.look_into_the_cut(view, soil_reader, axisymmetric)
        path = os.path.join(output_directory, f"plastic_zone_blow_{blow:g}.png")
        simple.SaveScreenshot(path, view, ImageResolution=image_size)
        written.append(path)
    return written


def main():
    arguments = parse_arguments()
    output_directory = arguments.output_directory or arguments.run_directory
    os.makedirs(output_directory, exist_ok=True)
    soil_reader = penetrator_view.open_series(arguments.run_directory, penetrator_view.SOIL_SERIES)
    penetrator_reader = penetrator_view.open_series(arguments.run_directory, penetrator_view.PENETRATOR_SERIES)
    axisymmetric = penetrator_view.is_axisymmetric(soil_reader)
    requested = arguments.blows if arguments.blows else list(soil_reader.TimestepValues)
    blows = [penetrator_view.time_value_of(soil_reader, blow) for blow in requested]
    for blow in blows:
        penetrator_view.time_value_of(penetrator_reader, blow)

    filters = PlasticZoneFilters(soil_reader, axisymmetric, arguments.threshold)
    rows = []
    largest_strain = 0.0
    for blow in blows:
        rows.append((blow,) + filters.measure(blow, tip_height_at(penetrator_reader, blow)))
        soil_reader.UpdatePipeline(blow)
        largest_strain = max(largest_strain,
                             soil_reader.PointData[penetrator_view.PLASTIC_STRAIN].GetRange()[1])
    table = os.path.join(output_directory, "plastic_zone.csv")
    with open(table + ".tmp", "w") as out:
        out.write(CSV_HEADER + "\n")
        for blow, depth, radius, volume in rows:
            out.write(f"{blow:g},{depth:.12g},{radius:.12g},{volume:.12g}\n")
    os.replace(table + ".tmp", table)
    print(f"plastic_zone: wrote {table}")

    if not arguments.no_images:
        strain_range = (0.0, largest_strain if largest_strain > 0.0 else arguments.threshold)
        for path in render(soil_reader, penetrator_reader, axisymmetric, blows, strain_range,
                           arguments.image_size, output_directory):
            print(f"plastic_zone: wrote {path}")


if __name__ == "__main__":
    main()
