"""urdf/cricket.urdf is the output of scripts/gen_urdf.py: every number of the model is written
once, in the generator, and the committed URDF cannot drift from it."""
import subprocess
import sys

from conftest import REPO


def test_urdf_is_the_generators_output():
    out = subprocess.run([sys.executable, str(REPO / "scripts" / "gen_urdf.py")],
                         check=True, capture_output=True, text=True).stdout
    committed = (REPO / "urdf" / "cricket.urdf").read_text()
    assert out == committed, "urdf/cricket.urdf differs from scripts/gen_urdf.py's output: regenerate it"
