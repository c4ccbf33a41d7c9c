"""Checks the output of scripts/paraview/plastic_zone.py against the solver.

    pvpython compare_plastic_zone.py SOLVER_CSV PARAVIEW_CSV WIDTH HEIGHT IMAGE...

Oracle: the solver's own measure of the plastic zone from its quadrature data
(solver/plastic_zone.h, plastic_zone_solver.csv), an implementation
independent of ParaView's filter chain over the written files. Both select the
same cells (cell means at least the threshold), so they differ only by the
float32 precision of the written coordinates and fields (relative 6e-8 per
value): a relative tolerance of 1e-5 leaves a wide margin for that, while one
cell more or less changes the volume by its share of the zone (over 1 % in a
zone of under a hundred cells) and the bounds by a cell size when it lies on
the edge. The images must have the requested size and show more than a
handful of colours (not blank, not a single colour).
"""

import csv
import os
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
import numpy

# The shared helper beside this file, imported without leaving bytecode in the source tree.
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_report import finish  # noqa: E402

COLUMNS = ["plastic_zone_depth_below_tip_m", "plastic_zone_radius_m", "plastic_zone_volume_m3"]
HEADER = ["blow"] + COLUMNS
RELATIVE_TOLERANCE = 1e-5


def read_table(path):
    with open(path, newline="") as table:
        reader = csv.reader(table)
        header = next(reader)
        if header != HEADER:
            raise SystemExit(f"{path}: header {header}, expected {HEADER}")
        return {float(row[0]): [float(value) for value in row[1:]] for row in reader}


def check_image(path, width, height):
    reader = vtkPNGReader()
    if not reader.CanReadFile(path):
        return f"{path}: missing or not a PNG"
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    size = image.GetDimensions()[:2]
    if list(size) != [width, height]:
        return f"{path}: {size[0]} x {size[1]} pixels, expected {width} x {height}"
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    colours = len(numpy.unique(pixels.reshape(len(pixels), -1), axis=0))
    if colours <= 16:
        return f"{path}: only {colours} colours: blank"
    print(f"{path}: {width} x {height}, {colours} colours")
    return None


def main():
    solver_csv, paraview_csv, width, height = sys.argv[1:5]
    images = sys.argv[5:]
    solver = read_table(solver_csv)
    paraview = read_table(paraview_csv)
    failures = []
    if not paraview:
        failures.append(f"{paraview_csv} has no rows")
    if not any(volume > 0.0 for _, _, volume in solver.values()):
        failures.append(f"{solver_csv} has no plastic zone at all: the run does not test anything")
    for blow, measured in sorted(paraview.items()):
        if blow not in solver:
            failures.append(f"blow {blow:g} is not in {solver_csv}")
            continue
        for name, expected, value in zip(COLUMNS, solver[blow], measured):
            error = abs(value - expected)
            tolerance = RELATIVE_TOLERANCE * abs(expected)
            status = "ok" if error <= tolerance else "FAILED"
            print(f"blow {blow:g} {name}: ParaView {value:.9g}, solver {expected:.9g}, "
                  f"difference {error:.2e} (tolerance {tolerance:.2e}) {status}")
            if error > tolerance:
                failures.append(f"blow {blow:g}: {name} = {value:.9g} from ParaView, {expected:.9g} from the solver")
    for image in images:
        problem = check_image(image, int(width), int(height))
        if problem:
            failures.append(problem)
    finish(failures, checks=3 * len(paraview) + len(images))


if __name__ == "__main__":
    main()
