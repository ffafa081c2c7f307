#!/usr/bin/env python3
"""The 3-D viewer (`--html OUT`) in a real browser: Debian's chromium, headless, with WebGL
on SwiftShader, no network (a fresh network namespace when we may make one, else every host
mapped to nowhere), driven through the DevTools protocol over a pipe (no extra package).

Each case runs the CLI to write a page, loads it and checks what a person would see:
- no console error, no uncaught exception, no request other than file:, data: and blob:;
- the viewer started (window.polyconeViewer.ready) within the time limit;
- non-background pixels inside the part's projected box (the box from the input files
  themselves: an OBJ's vertices, a polygon's corners, the cube's +-1), and few outside it
  where the case says so;
- each contact marker's colour at its projected position (red: one normal, orange: a
  concave corner with all its normals, purple: a convex corner with any of them);
- a different image after a scripted orbit.

    check_viewer.py --polycone BIN --source DIR --out DIR CASE
"""
import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import zlib

WIDTH, HEIGHT = 900, 480  # the page; the canvas is what is left of the panel's 340 pixels
COLOURS = {"single": (0xD6, 0x27, 0x28), "all": (0xFF, 0x7F, 0x0E), "any": (0x94, 0x67, 0xBD)}


# ---- PNG, decoded by hand (8-bit RGB or RGBA, as chromium writes them) ----
def decode_png(blob):
    assert blob[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, chunks, width = 8, [], 0
    while pos < len(blob):
        n = int.from_bytes(blob[pos:pos + 4], "big")
        kind = blob[pos + 4:pos + 8]
        body = blob[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            depth, colour = body[8], body[9]
            assert depth == 8 and colour in (2, 6), f"PNG depth {depth} colour {colour}"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            chunks.append(body)
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


class Image:
    def __init__(self, blob):
        self.width, self.height, self.channels, self.rows = decode_png(blob)

    def pixel(self, x, y):
        r = self.rows[y]
        k = x * self.channels
        return r[k], r[k + 1], r[k + 2]


# ---- the DevTools protocol over --remote-debugging-pipe (fd 3 in, fd 4 out) ----
class Browser:
    def __init__(self, chromium, profile):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        # the child's ends moved above 3 and 4, so that placing them there clobbers neither
        high_r, high_w = os.dup2(to_child_r, 20), os.dup2(from_child_w, 21)
        os.close(to_child_r)
        os.close(from_child_w)
        to_child_r, from_child_w = high_r, high_w
        args = [chromium, "--headless", "--no-sandbox", "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader", "--remote-debugging-pipe", "--no-first-run",
                "--no-default-browser-check", "--disable-extensions", "--disable-sync",
                "--disable-background-networking", "--disable-component-update",
                "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
                f"--user-data-dir={profile}", f"--window-size={WIDTH},{HEIGHT}", "about:blank"]
        if os.geteuid() == 0 and shutil.which("unshare") and \
                subprocess.run(["unshare", "-n", "true"]).returncode == 0:
            args = ["unshare", "-n"] + args  # no network at all

        def child_fds():
            os.dup2(to_child_r, 3)
            os.dup2(from_child_w, 4)

        env = dict(os.environ, DBUS_SESSION_BUS_ADDRESS="disabled:")
        self.process = subprocess.Popen(args, pass_fds=(3, 4, to_child_r, from_child_w),
                                        preexec_fn=child_fds, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL, env=env)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def close(self):
        try:
            self.send("Browser.close")
        except Exception:
            pass
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise TimeoutError("no answer from chromium")
            import select
            ready, _, _ = select.select([self.from_child], [], [], 0.5)
            if ready:
                chunk = os.read(self.from_child, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed its pipe (exit %s)" % self.process.poll())
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=None, timeout=30):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            answer = self._read_message(deadline)
            if answer.get("id") == self.next_id:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def pump(self, seconds):
        deadline = time.time() + seconds
        try:
            while True:
                self.events.append(self._read_message(deadline))
        except TimeoutError:
            pass


class Page:
    def __init__(self, browser):
        self.b = browser
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = browser.send("Target.attachToTarget",
                                    {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Network", "Page"):
            self.call(domain + ".enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False})

    def call(self, method, params=None, timeout=30):
        return self.b.send(method, params, self.session, timeout)

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                           "awaitPromise": True})
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def screenshot(self):
        """The 3-D view as drawn: the WebGL canvas's pixels (kept: preserveDrawingBuffer),
        read without a compositor frame, which SwiftShader makes slow."""
        url = self.evaluate("polyconeViewer.render(), "
                            "document.querySelector('#view canvas').toDataURL('image/png')")
        return Image(base64.b64decode(url.split(",", 1)[1]))

    def problems(self):
        out = []
        for e in self.b.events:
            if e.get("sessionId") != self.session:
                continue
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append("exception: " + json.dumps(p["exceptionDetails"])[:400])
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.error: " + json.dumps(p.get("args"))[:400])
            elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
                out.append("log error: " + p["entry"].get("text", "")[:400])
            elif m == "Network.requestWillBeSent":
                url = p["request"]["url"]
                if not url.startswith(("file:", "data:", "blob:", "about:")):
                    out.append("network request: " + url)
        return out


# ---- the cases: what to run, and what must be seen ----
def obj_vertices(path):
    with open(path) as f:
        return [[float(x) for x in line.split()[1:4]] for line in f if line.startswith("v ")]


def cases(source):
    ex = os.path.join(source, "examples")
    return {
        # a spatial scene from meshes: the peg's box from peg.obj, placed as the scene says
        # (no pose: its own coordinates), and the contacts the CLI derived, drawn by kind
        "peg": {"args": ["analyze", f"{ex}/geometry/peg_in_hole_obj.json"],
                "box": obj_vertices(f"{ex}/geometry/peg.obj"), "contacts": True,
                "escape": [0, 0, 1]},  # a peg in a blind hole comes out upwards only
        # a planar scene with its outline and hand-written contacts (the paper's Fig. 5)
        "fig5": {"args": ["analyze", f"{ex}/scenes/fig5.json"],
                 "box": json.load(open(f"{ex}/scenes/fig5.json")).get("outline"),
                 "contacts": True, "escape": [1, 0, 0]},  # the piece slides out along +x
        # a polytope from a cdd file: the cube [-1, 1]^3; its facets' labels f1.. shown
        # exactly where the facet faces the eye
        "cube": {"args": ["plot", f"{ex}/data/cube3.ine"],
                 "box": [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)],
                 "facet_labels": True},
        # a cone of R^3 and its polar (clipped to the cube [-1, 1]^3)
        "cone": {"args": ["plot", f"{ex}/data/fig5_A1.ine"], "box": None},
        # a polytope from its vertices: the octahedron conv{+-e_i}
        "octahedron": {"args": ["plot", f"{ex}/data/octahedron.ext"],
                       "box": [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                       "fill": 0.4, "facet_labels": True},
        # an assembly, each step animated and drawn on its own: the crossed bars and cap in
        # a bin (examples/assembly/tower.json), worked by hand from its boxes. Along +z, i
        # blocks j when j moving up meets i: the floor under everything makes each part a
        # blocker of the bin, bar y lies on bar x, the cap covers both; nothing blocks a part
        # from above once the parts over it are gone. The removed part's top is red, seen
        # from above.
        "assembly": {"args": ["assembly", f"{ex}/assembly/tower.json"], "box": None,
                     "items": 3, "steps": [
                         {"arcs": {("bar x", "bin"), ("bar y", "bin"), ("cap", "bin"),
                                   ("bar y", "bar x"), ("cap", "bar x"), ("cap", "bar y")},
                          "touches": {"bin", "bar y"}, "top": [0, 0, 3]},
                         {"arcs": {("bar x", "bin"), ("bar y", "bin"), ("bar y", "bar x")},
                          "touches": {"bin", "bar x"}, "top": [0, 0, 2]},
                         {"arcs": {("bar x", "bin")}, "touches": {"bin"}, "top": [2, 0, 1]}]},
        # the contact wrench cone drawn beside the scene: a block in a concave corner and on
        # the floor; by hand d = [n; x ny - y nx]: (-1, 0, 0) and (0, -1, 0) at the corner
        # (0, 0), (0, -1, -2) at (2, 0); independent, so the cone has these three rays
        "cwc": {"args": ["cwc", f"{ex}/scenes/block_in_corner.json"], "box": None,
                "contacts": True, "cwc_rays": [[-1, 0, 0], [0, -1, 0], [0, -1, -2]]},
        "modes": {"args": ["modes", f"{ex}/modes/box_on_table.json"], "box": None,
                  "contacts": True, "items": 4},
        # --regions: the best grasp's contact regions, translucent triangles on the faces
        "grasps": {"args": ["synth", "grasp", f"{ex}/synthesis/l_part.json", "-k", "7",
                            "--best", "3", "--regions"], "regions": f"{ex}/synthesis/l_part.obj",
                   # an L: its box is a little more than half full seen from any side
                   "box": obj_vertices(f"{ex}/synthesis/l_part.obj"), "fill": 0.4, "items": 3},
    }


def check_case(name, case, args, browser):
    failures = []
    page_file = os.path.join(args.out, name + ".html")
    run = subprocess.run([args.polycone] + case["args"] + ["--html", page_file],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        return [f"polycone {' '.join(case['args'])} --html: exit {run.returncode}: {run.stderr}"]
    t0 = time.time()
    page = Page(browser)
    page.call("Page.navigate", {"url": "file://" + os.path.abspath(page_file)})
    deadline = time.time() + 30
    while not page.evaluate("!!(window.polyconeViewer && (polyconeViewer.ready || "
                            "polyconeViewer.errors.length))"):
        if time.time() > deadline:
            return ["the viewer did not start within 30 s"] + page.problems()
        time.sleep(0.1)
    errors = page.evaluate("polyconeViewer.errors")
    if args.verbose:
        print(f"  {name}: ready after {time.time() - t0:.1f} s")
    if errors:
        failures += ["viewer error: " + e for e in errors]
    page.evaluate("polyconeViewer.still(), 0")
    browser.pump(0.1)
    image = page.screenshot()
    if args.verbose:
        print(f"  {name}: screenshot after {time.time() - t0:.1f} s")
    # where the drawing is: the canvas, left of the panel; project() answers in page pixels
    canvas = page.evaluate("(() => { const r = document.querySelector('#view canvas')"
                           ".getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()")
    left, top, cw, ch = [int(round(v)) for v in canvas]
    cx0 = cy0 = 0
    if (image.width, image.height) != (cw, ch) or cw < WIDTH - 400:
        failures.append(f"canvas image {image.width}x{image.height}, expected {cw}x{ch}")

    def project(p):
        x, y = page.evaluate("polyconeViewer.project(%r, %r, %r)" % tuple(p))
        return x - left, y - top
    background = (255, 255, 255)

    def non_background(x0, y0, x1, y1, step=3):
        n = total = 0
        for y in range(max(y0, cy0), min(y1, cy0 + ch), step):
            for x in range(max(x0, cx0), min(x1, cx0 + cw), step):
                total += 1
                n += max(abs(a - b) for a, b in zip(image.pixel(x, y), background)) > 24
        return n, total

    n_all, t_all = non_background(cx0, cy0, cx0 + cw, cy0 + ch)
    if n_all < 0.01 * t_all:
        failures.append(f"the drawing is blank: {n_all} of {t_all} sampled pixels drawn")
    if case.get("box"):
        ps = [project((float(p[0]), float(p[1]), float(p[2]) if len(p) > 2 else 0.0))
              for p in case["box"]]
        x0, x1 = int(min(p[0] for p in ps)), int(max(p[0] for p in ps))
        y0, y1 = int(min(p[1] for p in ps)), int(max(p[1] for p in ps))
        n, t = non_background(x0, y0, x1, y1)
        if t == 0 or x1 - x0 < 20 or y1 - y0 < 20:
            failures.append(f"the part's box projects to {x0}..{x1} x {y0}..{y1}: too small or off "
                            "the canvas")
        elif n < case.get("fill", 0.6) * t:
            failures.append(f"the part's box {x0}..{x1} x {y0}..{y1}: only {n} of {t} sampled "
                            "pixels drawn (expected the part to fill most of it)")
    if case.get("contacts"):
        contacts = page.evaluate("polyconeViewer.data.scene.contacts")
        for i, c in enumerate(contacts):
            kind = "single" if "normal" in c else ("any" if c.get("combine") == "any" else "all")
            want = COLOURS[kind]
            p = [float(eval_rational(x)) for x in c["point"]] + [0.0]
            px, py = project(p[:3])
            got = [image.pixel(int(px) + dx, int(py) + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                   if cx0 <= int(px) + dx < cx0 + cw and cy0 <= int(py) + dy < cy0 + ch]
            if not any(max(abs(a - b) for a, b in zip(g, want)) <= 40 for g in got):
                failures.append(f"contact {i} ({c.get('name')}, {kind}) at pixel ({px:.0f}, "
                                f"{py:.0f}): colours {got[:3]}, expected about {want}")
    if case.get("escape"):
        # the escape twist animated: at t = 1 s the part has moved along the expected
        # direction (a pure translation: rotation part the identity), and the image changed
        want = case["escape"]
        page.evaluate("polyconeViewer.seek(1.0), 0")
        m = page.evaluate("polyconeViewer.motionMatrix()")
        if m is None:
            failures.append("no escape motion animated")
        else:
            rot = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]
            move = m[12:15]
            if any(abs(a - b) > 1e-9 for a, b in zip(rot, [1, 0, 0, 0, 1, 0, 0, 0, 1])):
                failures.append(f"escape: the part turned ({rot}), expected a translation")
            n = sum(x * x for x in move) ** 0.5
            if n < 1e-6 or any(abs(a / n - b) > 1e-9 for a, b in zip(move, want)):
                failures.append(f"escape: the part moved by {move}, expected along {want}")
            moved = page.screenshot()
            changed = sum(1 for y in range(0, ch, 4) for x in range(0, cw, 4)
                          if image.pixel(x, y) != moved.pixel(x, y))
            if changed < 50:
                failures.append(f"escape: the animation changed only {changed} sampled pixels")
        page.evaluate("polyconeViewer.still(), 0")
    if case.get("facet_labels"):
        failures += facet_labels(page, "still")
    if case.get("cwc_rays"):
        failures += wrench_cone(page, case["cwc_rays"], image, left, top)
    if case.get("steps"):
        failures += assembly_steps(page, case["steps"], left, top)
    if case.get("regions"):
        failures += contact_regions(page, case["regions"], image, project, (cw, ch))
    if case.get("items"):
        n = page.evaluate("document.querySelectorAll('#panel li.item').length")
        if n != case["items"]:
            failures.append(f"{n} items listed in the panel, expected {case['items']}")
        page.evaluate("document.querySelectorAll('#panel li.item')[%d].click(), 0" % (n - 1))
    page.evaluate("polyconeViewer.orbit(0.9, 0.3), 0")
    turned = page.screenshot()
    changed = sum(1 for y in range(cy0, cy0 + ch, 4) for x in range(cx0, cx0 + cw, 4)
                  if image.pixel(x, y) != turned.pixel(x, y))
    if changed < 200:
        failures.append(f"the orbit changed only {changed} sampled pixels")
    if case.get("facet_labels"):
        failures += facet_labels(page, "orbited")
    if args.keep:
        with open(os.path.join(args.out, name + ".png"), "wb") as f:
            f.write(base64.b64decode(page.call("Page.captureScreenshot", {"format": "png"})["data"]))
    browser.pump(0.1)
    failures += page.problems()
    page.call("Page.close")
    return failures


def obj_triangles(path):
    vs, tris = [], []
    with open(path) as fh:
        for line in fh:
            w = line.split()
            if w and w[0] == "v":
                vs.append([float(x) for x in w[1:4]])
            elif w and w[0] == "f":
                idx = [int(x.split("/")[0]) - 1 for x in w[1:]]
                tris += [(vs[idx[0]], vs[idx[k]], vs[idx[k + 1]]) for k in range(1, len(idx) - 1)]
    return tris


def contact_regions(page, obj, image, project, size):
    """--regions: each region of the chosen grasp (the best) that the eye sees (its face, from
    the OBJ's outward winding, toward the eye, and no triangle of the part between its centre
    and the eye) shows at its projected centre its finger's colour laid over the part: the
    pixel is opacity * colour + (1 - opacity) * the pixel with the regions hidden. The panel
    says "maximal" when the report's regions_exact is true, else "guaranteed"."""
    failures = []
    sub = lambda a, b: [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    dot = lambda a, b: a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                          a[0] * b[1] - a[1] * b[0]]
    tris = obj_triangles(obj)
    eye = page.evaluate("polyconeViewer.eye()")
    grasp = page.evaluate("polyconeViewer.data.report.grasps[0]")
    regions = page.evaluate("polyconeViewer.regions") or []
    want = sum(1 for r in grasp["regions"] if len(r["vertices"]) >= 2)
    if len(regions) != want:
        failures.append(f"regions: {len(regions)} drawn, the report has {want}")
    word = "maximal" if grasp["regions_exact"] else "guaranteed"
    panel = page.evaluate("document.getElementById('panel').textContent")
    if "independent contact regions" not in panel or word not in panel:
        failures.append(f"regions: the panel does not say the regions are {word}")

    def face_of(c):
        for a, b, e in tris:
            n = cross(sub(b, a), sub(e, a))
            nn = dot(n, n) ** 0.5
            if nn == 0 or abs(dot(n, sub(c, a))) > 1e-9 * nn:
                continue
            if all(dot(cross(sub(q, p), sub(c, p)), n) >= -1e-12 for p, q in ((a, b), (b, e), (e, a))):
                return n
        return None

    def blocked(c):
        d = sub(eye, c)  # Moller-Trumbore, t in (eps, 1)
        for a, b, e in tris:
            e1, e2 = sub(b, a), sub(e, a)
            h = cross(d, e2)
            det = dot(e1, h)
            if abs(det) < 1e-12:
                continue
            s = sub(c, a)
            u = dot(s, h) / det
            q = cross(s, e1)
            v = dot(d, q) / det
            t = dot(e2, q) / det
            if u >= 0 and v >= 0 and u + v <= 1 and 1e-6 < t < 1:
                return True
        return False

    seen = []
    for r in regions:
        c = r["centre"]
        vs = r["vertices"]
        if len(vs) != 3 or dot(cross(sub(vs[1], vs[0]), sub(vs[2], vs[0])),
                               cross(sub(vs[1], vs[0]), sub(vs[2], vs[0]))) < 1e-6:
            continue  # a segment (two corners alike): its outline only
        n = face_of(c)
        if n is None:
            failures.append(f"regions: candidate {r['candidate']}'s centre {c} is on no face")
            continue
        if dot(n, sub(eye, c)) <= 0 or blocked(c):
            continue
        px, py = project(c)
        finger = [float(eval_rational(x)) for x in grasp["points"][r["finger"]]]
        fx, fy = project(finger)
        # away from the finger's dot (drawn on top) and inside the canvas
        if ((px - fx) ** 2 + (py - fy) ** 2) ** 0.5 > 14 and 2 <= px < size[0] - 2 and 2 <= py < size[1] - 2:
            seen.append((r, int(px), int(py)))
    if not seen:
        failures.append("regions: none seen away from its finger (check the view)")
        return failures
    page.evaluate("polyconeViewer.showRegions(false), 0")
    under = page.screenshot()
    page.evaluate("polyconeViewer.showRegions(true), 0")
    for r, px, py in seen:
        rgb = [(r["colour"] >> 16) & 255, (r["colour"] >> 8) & 255, r["colour"] & 255]
        got, below = image.pixel(px, py), under.pixel(px, py)
        expect = [r["opacity"] * a + (1 - r["opacity"]) * b for a, b in zip(rgb, below)]
        if max(abs(a - b) for a, b in zip(got, expect)) > 12:
            failures.append(f"regions: candidate {r['candidate']} at pixel ({px}, {py}): {got}, "
                            f"expected {[round(x) for x in expect]} ({rgb} over {below})")
    return failures


def facet_labels(page, when):
    """A convex polytope's facet label (fK at the middle of facet K) is on a face the eye sees
    exactly when the eye is outside the facet's half-space b + a . x >= 0: shown then, and
    hidden, not showing through, otherwise (facets seen nearly edge-on are not judged)."""
    facets = [[eval_rational(x) for x in row] for row in page.evaluate("polyconeViewer.data.facets")]
    eye = page.evaluate("polyconeViewer.eye()")
    shown = dict(page.evaluate("Array.from(document.querySelectorAll('#labels div')).map(d => "
                               "[d.textContent, d.style.display !== 'none'])"))
    out, judged = [], 0
    for k, row in enumerate(facets):
        b, a = row[0], row[1:]
        norm = sum(x * x for x in a) ** 0.5
        value = b + sum(x * e for x, e in zip(a, eye))
        if abs(value) < 0.05 * norm * sum(e * e for e in eye) ** 0.5:
            continue
        name = f"f{k + 1}"
        if name not in shown:
            out.append(f"{when}: no label {name}")
            continue
        judged += 1
        if shown[name] != (value < 0):
            out.append(f"{when}: label {name} {'shown' if shown[name] else 'hidden'}, but the eye "
                       f"{'sees' if value < 0 else 'does not see'} its facet")
    if judged < 4:
        out.append(f"{when}: only {judged} facet labels judged")
    return out


def wrench_cone(page, want, image, left, top):
    """cwc --html draws the cone: its rays the hand-worked wrenches (each a positive multiple
    of one), labelled w1.. with its facets c1..; inside it (along the rays' mean direction)
    the cone's orange."""
    out = []
    views = page.evaluate("polyconeViewer.data.cwc_views")
    if not views:
        return ["no cwc_views in the page"]
    rays = [[eval_rational(x) for x in r] for r in views[0]["cone"]["rays"]]

    def unit(v):
        n = sum(x * x for x in v) ** 0.5
        return [x / n for x in v]
    matched = sorted(k for r in rays for k, w in enumerate(want)
                     if sum(a * b for a, b in zip(unit(r), unit(w))) > 1 - 1e-12)
    if matched != list(range(len(want))) or views[0]["cone"].get("lines"):
        out.append(f"the cone's rays {rays}, expected multiples of {want}")
    texts = set(page.evaluate("Array.from(document.querySelectorAll('#labels div')).map(d => "
                              "d.textContent)"))
    names = {f"w{k + 1}" for k in range(len(want))} | {f"c{k + 1}" for k in
                                                          range(len(views[0]["cone"]["faces"]))}
    if not names <= texts or len(views[0]["cone"]["faces"]) != 3:
        out.append(f"labels {sorted(texts)}, expected {sorted(names)} (3 facets)")
    mean = unit([sum(unit(w)[k] for w in want) for k in range(3)])
    p = page.evaluate("polyconeViewer.insetPoint(%r)" % [0.55 * x for x in mean])
    x, y = page.evaluate("polyconeViewer.project(%r, %r, %r)" % tuple(p))
    got = [image.pixel(int(x - left) + dx, int(y - top) + dy) for dx in (-2, 0, 2) for dy in (-2, 0, 2)]
    if not any(r > 150 and r > b + 60 and r > g + 30 for r, g, b in got):
        out.append(f"inside the cone at ({x:.0f}, {y:.0f}): colours {got[:3]}, not its orange")
    return out


def assembly_steps(page, steps, left, top):
    """Each step's own picture: the blocking graph of the parts left, along its direction
    (the panel's <line class="arc" data-from data-to>), the parts it touches, and the removed
    part drawn red (its top's middle, seen from above)."""
    out = []
    n = page.evaluate("document.querySelectorAll('#panel li.item').length")
    if n != len(steps):
        return [f"{n} steps listed, expected {len(steps)}"]
    page.evaluate("polyconeViewer.orbit(0, 1.2), 0")  # from above
    pixel_js = ("(() => { const c = document.querySelector('#view canvas'); const t = "
                "document.createElement('canvas'); t.width = c.width; t.height = c.height; "
                "const g = t.getContext('2d'); g.drawImage(c, 0, 0); "
                "return Array.from(g.getImageData(%d, %d, 1, 1).data); })()")
    for i, want in enumerate(steps):
        page.evaluate("document.querySelectorAll('#panel li.item')[%d].click(), "
                      "polyconeViewer.still(), 0" % i)
        arcs = {tuple(a) for a in page.evaluate(
            "Array.from(document.querySelectorAll('#step-graph line.arc')).map(l => "
            "[l.getAttribute('data-from'), l.getAttribute('data-to')])")}
        if arcs != want["arcs"]:
            out.append(f"step {i + 1}: arcs {sorted(arcs)}, expected {sorted(want['arcs'])}")
        touches = page.evaluate("document.querySelector('#step-graph [data-test=touches]')"
                                ".textContent")
        named = {t.split(" (")[0] for t in touches.split(": ", 1)[1].split(", ")}
        if named != want["touches"]:
            out.append(f"step {i + 1}: {touches!r}, expected {sorted(want['touches'])}")
        x, y = page.evaluate("polyconeViewer.render(), polyconeViewer.project(%r, %r, %r)"
                             % tuple(want["top"]))
        r, g, b, _ = page.evaluate(pixel_js % (int(x - left), int(y - top)))
        if not (r > 100 and g < 0.45 * r and b < 0.45 * r):
            out.append(f"step {i + 1}: the removed part's top at ({x:.0f}, {y:.0f}) is "
                       f"({r}, {g}, {b}), not red")
    page.evaluate("polyconeViewer.orbit(0, -1.2), 0")
    return out


def eval_rational(x):
    if isinstance(x, (int, float)):
        return x
    if "/" in x:
        p, q = x.split("/")
        return int(p) / int(q)
    return float(x)


def shoot(args):
    global WIDTH, HEIGHT
    WIDTH, HEIGHT = args.size
    profile = tempfile.mkdtemp(prefix="polycone-chromium-")
    browser = Browser(args.chromium, profile)
    try:
        page = Page(browser)
        page.call("Page.navigate", {"url": "file://" + os.path.abspath(args.shot[0])})
        deadline = time.time() + 30
        if args.frame:  # the viewer inside an iframe (a notebook's _repr_html_)
            expr = ("(() => { const f = document.querySelector('iframe'); const w = f && "
                    "f.contentWindow; return !!(w && w.polyconeViewer && (w.polyconeViewer.ready"
                    " || w.polyconeViewer.errors.length)); })()")
        else:
            expr = "!!(window.polyconeViewer && polyconeViewer.ready)"
        while not page.evaluate(expr):
            if time.time() > deadline:
                print("not ready:", page.problems())
                return 1
            time.sleep(0.1)
        if args.click >= 0:
            page.evaluate("document.querySelectorAll('#panel li.item')[%d].click(), 0" % args.click)
        if args.orbit:
            page.evaluate("polyconeViewer.orbit(%r, %r), 0" % tuple(args.orbit))
        browser.pump(1.0)
        with open(args.shot[1], "wb") as f:
            f.write(base64.b64decode(page.call("Page.captureScreenshot", {"format": "png"})["data"]))
        for p in page.problems() + (page.evaluate("polyconeViewer.errors") if not args.frame else []):
            print(p)
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--polycone", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    ap.add_argument("--keep", action="store_true", help="also write NAME.png, the orbited view")
    ap.add_argument("--verbose", action="store_true", help="say how long each phase took")
    ap.add_argument("--shot", nargs=2, metavar=("PAGE", "PNG"),
                    help="only load PAGE and write its screenshot to PNG (for docs/)")
    ap.add_argument("--size", type=int, nargs=2, default=[WIDTH, HEIGHT], help="with --shot: W H")
    ap.add_argument("--frame", action="store_true", help="with --shot: the viewer is in an iframe")
    ap.add_argument("--click", type=int, default=-1, help="with --shot: click item N first")
    ap.add_argument("--orbit", type=float, nargs=2, default=None, help="with --shot: orbit by A E")
    ap.add_argument("case", nargs="*")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if not shutil.which(args.chromium):
        print(f"chromium not found ({args.chromium}): scripts/bootstrap.sh installs it")
        return 1
    if args.shot:
        return shoot(args)
    all_cases = cases(args.source)
    failed = passed = 0
    profile = tempfile.mkdtemp(prefix="polycone-chromium-")
    browser = Browser(args.chromium, profile)
    try:
        browser.send("Browser.getVersion", timeout=60)
        for name in args.case:
            start = time.time()
            failures = check_case(name, all_cases[name], args, browser)
            took = time.time() - start
            if failures:
                failed += 1
                print(f"FAIL {name} ({took:.1f} s)")
                for f in failures:
                    print("  " + f)
            else:
                passed += 1
                print(f"ok   {name} ({took:.1f} s)")
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
