"""Checks the framing of scripts/paraview/plastic_zone.py's section pictures and
that they follow the zone.

    pvpython check_zone_pictures.py SOLVER_CSV MARGIN OUTPUT_DIRECTORY BLOW...

OUTPUT_DIRECTORY holds, for each blow, plastic_zone_section_blow_<blow>.png and
plastic_zone_mask_blow_<blow>.png (the zone alone in black through the same
camera: --zone-masks).

- Framing. Oracle: the script's stated rule, that the union of the zone's
  bounding boxes over the blows fills 1 / (1 + 2 MARGIN) of the image's height
  or of the width left of the legend strip (LEGEND_STRIP of the width),
  whichever limits, measured here on the masks' black pixels. Tolerance: 3
  pixels either way (a cell edge is rasterised to the nearest pixel, on both
  sides), and the zone must stay out of the legend strip.
- The picture follows the zone. For every pair of blows whose zone differs in
  the solver's table (plastic_zone_solver.csv, volume by more than 1 %), at
  least 5 % of the pixels inside the two zones (the union of their masks)
  must differ between the two section pictures: a changed blow label alone
  does not pass, nor does a picture drawn at one blow for all of them (seen
  to fail with the view time left unset). Pairs with the same zone are
  reported but not required to match.
- The closed form's failure mechanism is drawn: the section pictures hold
  pixels of region II's colour (green) when the run directory had the series.
"""

import csv
import itertools
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

# The shared helper beside this file, imported without leaving bytecode in the source tree.
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_report import finish  # noqa: E402

LEGEND_STRIP = 0.25  # scripts/paraview/plastic_zone.py, Frame.LEGEND_STRIP
PIXEL_TOLERANCE = 3
CHANGED_FRACTION = 0.05
TRANSITION_REGION_GREEN = numpy.array([0, 166, 64])  # MECHANISM_COLOURS[1] in 8 bits


def read_image(path):
    reader = vtkPNGReader()
    if not reader.CanReadFile(path):
        raise SystemExit(f"FAILED: {path} is missing or not a PNG")
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height = image.GetDimensions()[:2]
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[:, :, :3].astype(int)


def zone_volumes(path):
    with open(path, newline="") as table:
        return {float(row["blow"]): float(row["plastic_zone_volume_m3"]) for row in csv.DictReader(table)}


def main():
    solver_csv, margin, directory = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    blows = [float(blow) for blow in sys.argv[4:]]
    volumes = zone_volumes(solver_csv)
    failures = []
    masks, sections = {}, {}
    for blow in blows:
        masks[blow] = (read_image(f"{directory}/plastic_zone_mask_blow_{blow:g}.png").sum(axis=2) < 3 * 64)
        sections[blow] = read_image(f"{directory}/plastic_zone_section_blow_{blow:g}.png")

    # Framing, on the union of the zones.
    union = numpy.logical_or.reduce(list(masks.values()))
    height, width = union.shape
    rows, columns = numpy.nonzero(union)
    if rows.size == 0:
        failures.append("no blow has a zone in its mask: nothing to frame")
    else:
        zone_height = rows.max() - rows.min() + 1
        zone_width = columns.max() - columns.min() + 1
        frame_width = (1.0 - LEGEND_STRIP) * width
        expected = 1.0 / (1.0 + 2.0 * margin)
        by_height, by_width = zone_height / height, zone_width / frame_width
        limiting, extent = (by_height, height) if by_height >= by_width else (by_width, frame_width)
        tolerance = PIXEL_TOLERANCE / extent
        ok = abs(limiting - expected) <= tolerance
        print(f"framing: the zone spans {zone_width} x {zone_height} pixels of {width} x {height}: "
              f"{100 * by_width:.1f} % of the frame's width, {100 * by_height:.1f} % of its height; "
              f"stated {100 * expected:.1f} % of the limiting one (tolerance {100 * tolerance:.1f} %) "
              f"{'ok' if ok else 'FAILED'}")
        if not ok:
            failures.append(f"the zone fills {100 * limiting:.1f} % of the frame, not {100 * expected:.1f} %")
        if columns.max() >= frame_width:
            failures.append(f"the zone reaches pixel column {columns.max()}, into the legend strip "
                            f"(from column {frame_width:.0f})")

    # The picture follows the zone.
    for first, second in itertools.combinations(blows, 2):
        larger = max(volumes[first], volumes[second])
        zone_changed = abs(volumes[first] - volumes[second]) > 0.01 * larger
        inside = masks[first] | masks[second]
        differing = numpy.any(sections[first] != sections[second], axis=2) & inside
        fraction = differing.sum() / max(inside.sum(), 1)
        verdict = "ok" if fraction >= CHANGED_FRACTION else "FAILED"
        if not zone_changed:
            verdict = "(same zone: not checked)"
        print(f"blows {first:g} and {second:g}: zone volumes {volumes[first]:.4g} and "
              f"{volumes[second]:.4g} m^3, {100 * fraction:.1f} % of the zones' pixels differ "
              f"(at least {100 * CHANGED_FRACTION:.0f} % wanted) {verdict}")
        if zone_changed and fraction < CHANGED_FRACTION:
            failures.append(f"the zone changed between blows {first:g} and {second:g} but the picture "
                            f"changed in only {100 * fraction:.1f} % of its pixels")

    # The mechanism is drawn.
    for blow, picture in sections.items():
        green = numpy.all(numpy.abs(picture - TRANSITION_REGION_GREEN) <= 12, axis=2).sum()
        print(f"blow {blow:g}: {green} pixels of the mechanism's region II colour")
        if green < 20:
            failures.append(f"blow {blow:g}: the closed-form failure mechanism is not drawn ({green} pixels)")

    finish(failures, checks=2 + len(list(itertools.combinations(blows, 2))) + len(blows))


if __name__ == "__main__":
    main()
