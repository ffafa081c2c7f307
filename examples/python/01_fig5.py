"""The paper's Fig. 5 (Hirai & Asada): a part held by four fixed points, P2 at a convex vertex.

The part can only slide along +x: A = A1 u A2 with both pieces span{[1, 0, 0]} (eq. 33), and
the forces the contacts are sure to balance are F = face{[1, 0, 0]} = {fx <= 0} (eq. 34).

    PYTHONPATH=build/python python3 examples/python/01_fig5.py
"""
from pathlib import Path

import polycone

scene = Path(__file__).resolve().parents[1] / "scenes" / "fig5.json"
report = polycone.analyze(scene)  # the dict of `polycone analyze fig5.json --json`

print("form closure:", report["form_closure"])
print("escape motion:", report["form_closure_certificate"]["escape"])
for k, piece in enumerate(report["displacement_set"], 1):
    print(f"piece A{k}: rays {piece['rays']}, lines {piece['lines']}")
F = polycone.Cone.from_dict(report["force_set"])
print("force set F: faces", F.faces, "(fx <= 0), rays", F.rays, "lines", F.lines)

# The same from the cones themselves: each piece is a face form of contact vectors d = [n; x cross n].
d11 = polycone.contact_vector("planar", [1, 1], [0, 1])
d21 = polycone.contact_vector("planar", [-2, 0], [-1, 1])
d22 = polycone.contact_vector("planar", [-2, 0], [-1, -1])
d34 = polycone.contact_vector("planar", [0, -1], [0, -1])
d44 = polycone.contact_vector("planar", [2, -1], [0, -1])
A1 = polycone.Cone.from_face([d11, d21, d34, d44])
A2 = polycone.Cone.from_face([d11, d22, d34, d44])
print("A1 =", A1.rays, " A2 =", A2.rays)
print("(A1 + A2)* == F:", (A1 + A2).polar() == F)

assert report["form_closure"] is False and report["accessible"] is True
assert all(p["rays"] == [[1, 0, 0]] for p in report["displacement_set"])
assert F.faces == [[1, 0, 0]] and A1.rays == A2.rays == [[1, 0, 0]] and (A1 + A2).polar() == F
