"""Contact modes of a cube resting on a plane at its four bottom corners (modus's box on a
plane): the 10 faces of a cone over a square (all four corners stay, an edge's two, one
corner, none), each with an exact witness twist.

    PYTHONPATH=build/python python3 examples/python/04_contact_modes.py
"""
from pathlib import Path

import polycone

scene = Path(__file__).resolve().parents[1] / "modes" / "cube_on_plane.json"
report = polycone.modes(scene)  # the dict of `polycone modes cube_on_plane.json --json`
print("contacting/separating modes:", report["counts"]["contacting"])
for mode in report["modes"]:
    print(f"  contacting {mode['contacting']}, twist {mode['twist']}")
sliding = polycone.modes(scene, friction=True)
print("sticking/sliding modes:", sliding["counts"]["sliding"])
assert report["counts"]["contacting"] == 10
