#!/usr/bin/env python3
"""The time limit and the stop signals on big meshes (issue 26): `polycone assembly` of a
box of 101,568 triangles on a base, and `polycone contacts` of the same box on a table,
stop with exit 3 soon after `--time-limit 1`, and with 128 + signal soon after SIGTERM or
SIGINT (Ctrl-C), saying so in one line and writing nothing. Before, the convex pieces
and the contact derivation checked neither (a box of 10,800 triangles with
`--time-limit 2` stopped after 8-14 s; this one ran past 10 minutes, and caught SIGTERM
without acting on it). The bounds are generous guards against a loop that never checks,
not timings.

usage: check_mesh_limits.py POLYCONE WORK_DIR
"""
import json
import os
import re
import signal
import subprocess
import sys
import time


def fine_box_off(n, path):
    """The box [0, 1]^3, each face an n x n grid of squares cut into two triangles."""
    index, verts, faces = {}, [], []

    def vertex(g):
        if g not in index:
            index[g] = len(verts)
            verts.append(g)
        return index[g]

    for a in range(3):
        for side in (0, 1):
            for i in range(n):
                for j in range(n):
                    def at(du, dv):
                        g = [0, 0, 0]
                        g[a], g[(a + 1) % 3], g[(a + 2) % 3] = side * n, i + du, j + dv
                        return vertex(tuple(g))
                    t1, t2 = [at(0, 0), at(1, 0), at(1, 1)], [at(0, 0), at(1, 1), at(0, 1)]
                    if side == 0:  # outward: e_u x e_v = e_a on the high side
                        t1[1], t1[2] = t1[2], t1[1]
                        t2[1], t2[2] = t2[2], t2[1]
                    faces += [t1, t2]
    with open(path, "w") as f:
        f.write(f"OFF\n{len(verts)} {len(faces)} 0\n")
        for v in verts:
            f.write(" ".join(f"{x}/{n}" for x in v) + "\n")
        for t in faces:
            f.write("3 " + " ".join(map(str, t)) + "\n")
    return len(faces)


failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)


def main():
    cli, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    triangles = fine_box_off(92, os.path.join(work, "box.off"))
    assert triangles == 101568
    assembly = os.path.join(work, "assembly.json")
    json.dump({"polycone": 1, "space": "spatial", "parts": [
        {"name": "base", "fixed": True, "box": [[-2, -2, -1], [2, 2, 0]]},
        {"name": "box", "mesh": "box.off"}]}, open(assembly, "w"))
    scene = os.path.join(work, "scene.json")
    json.dump({"polycone": 1, "space": "spatial", "object": {"mesh": "box.off"},
               "environment": [{"name": "table", "box": [[-2, -2, -1], [2, 2, 0]]}]},
              open(scene, "w"))
    for args in (["assembly", assembly], ["contacts", scene]):
        what = " ".join(args[:1])
        start = time.monotonic()
        r = subprocess.run([cli] + args + ["--time-limit", "1"], capture_output=True,
                           text=True, timeout=600)
        took = time.monotonic() - start
        print(f"{what} --time-limit 1: exit {r.returncode} after {took:.2f} s")
        expect(r.returncode == 3, f"{what}: exit {r.returncode}, not 3: {r.stderr}")
        expect(re.fullmatch(r"polycone: [^\n]* ran past the time limit of 1 s; raise it "
                            r"\(--time-limit SECONDS\) to go on\n", r.stderr),
               f"{what}: {r.stderr!r}")
        expect(r.stdout == "", f"{what} wrote {r.stdout[:80]!r}")
        expect(took < 10, f"{what}: stopped {took:.1f} s after a limit of 1 s")
        # while the mesh is read and checked, and later, in the convex pieces or contacts
        # (the later ones at 2.2 s: the whole run takes 2.5-4 s on one core since the integer
        # mesh check; one that has already finished by then is reported, not failed: the
        # signal then tests nothing)
        for sig, name, delay in ((signal.SIGTERM, "SIGTERM", 1.5),
                                 (signal.SIGTERM, "SIGTERM", 2.2),
                                 (signal.SIGINT, r"Ctrl-C \(SIGINT\)", 2.2)):
            p = subprocess.Popen([cli] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True)
            time.sleep(delay)
            if p.poll() is not None:
                p.communicate()
                print(f"{what} finished (exit {p.returncode}) before {sig.name} at {delay} s")
                expect(p.returncode == 0, f"{what}: exit {p.returncode} before the signal")
                continue
            p.send_signal(sig)
            sent = time.monotonic()
            try:
                out, err = p.communicate(timeout=60)
            except subprocess.TimeoutExpired:
                p.kill()
                out, err = p.communicate()
            after = time.monotonic() - sent
            print(f"{what} {sig.name} at {delay} s: exit {p.returncode} {after:.2f} s after it: "
                  f"{err.strip()}")
            if p.returncode == 0 and after < 0.5 and not err:
                # the run was writing its last lines as the signal came (CI saw this once at
                # 4 s): its answer is whole, and it ended at once; a loop that never checks
                # would run on for seconds after it
                print(f"{what} finished as {sig.name} came")
                continue
            expect(p.returncode == 128 + sig, f"{what} {sig.name}: exit {p.returncode}: {err}")
            expect(re.fullmatch(f"polycone: interrupted by {name}: [^\n]*\n", err),
                   f"{what} {sig.name}: {err!r}")
            expect(out == "", f"{what} {sig.name} wrote {out[:80]!r}")
            expect(after < 10, f"{what} {sig.name}: exit {after:.1f} s after the signal")
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
