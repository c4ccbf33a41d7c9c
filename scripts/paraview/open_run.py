"""Opens a penetrator run in ParaView with the sensible view: the soil cut
open and coloured by the equivalent plastic strain, the penetrator in grey, an
axisymmetric run swept around its axis into 3D, the time steps being the blows.

Two ways to use it:
    pvpython scripts/paraview/open_run.py RUN_DIRECTORY
        writes RUN_DIRECTORY/penetrator_run.pvsm; then
        paraview --state=RUN_DIRECTORY/penetrator_run.pvsm
    PENETRATOR_RUN_DIRECTORY=RUN_DIRECTORY paraview --script=scripts/paraview/open_run.py
        builds the view inside the GUI.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from paraview import simple  # noqa: E402

import penetrator_view  # noqa: E402

STATE_FILE = "penetrator_run.pvsm"


def build_view(run_directory):
    soil_reader = penetrator_view.open_series(run_directory, penetrator_view.SOIL_SERIES)
    penetrator_reader = penetrator_view.open_series(run_directory, penetrator_view.PENETRATOR_SERIES,
                                                    required=False)
    axisymmetric = penetrator_view.is_axisymmetric(soil_reader)
    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    last_blow = soil_reader.TimestepValues[-1] if soil_reader.TimestepValues else 0.0
    scene.AnimationTime = last_blow
    soil_reader.UpdatePipeline(last_blow)
    largest_strain = soil_reader.PointData[penetrator_view.PLASTIC_STRAIN].GetRange()[1]
    view = simple.GetActiveViewOrCreate("RenderView")
    penetrator_view.show_run(view, soil_reader, penetrator_reader, axisymmetric,
                             (0.0, largest_strain) if largest_strain > 0.0 else None)
    penetrator_view.look_into_the_cut(view, soil_reader, axisymmetric)
    return view


def main():
    # Inside the GUI (paraview --script) there are no arguments.
    if len(sys.argv) > 1 and sys.argv[1] not in ("-h", "--help"):
        run_directory = sys.argv[1]
        build_view(run_directory)
        state = os.path.join(run_directory, STATE_FILE)
        simple.SaveState(state)
        print(f"open_run: wrote {state}; open it with: paraview --state={state}")
    elif "PENETRATOR_RUN_DIRECTORY" in os.environ:
        build_view(os.environ["PENETRATOR_RUN_DIRECTORY"])
        simple.Render()
    else:
        raise SystemExit(__doc__)


main()
