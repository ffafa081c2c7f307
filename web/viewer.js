// polycone's 3-D viewer: the script of the pages that `polycone ... --html OUT` writes.
// The page holds the answer as JSON (<script id="polycone-data">, described in
// include/polycone/picture/html.hpp) and three.js as text (<script id="three-source">),
// which is imported from a blob: URL, so that the page fetches nothing and works offline.
// window.polyconeViewer is the handle tests use: ready, project(x, y, z), orbit(da, de),
// still(), render(), errors.
(function () {
  'use strict';
  var viewer = { ready: false, errors: [] };
  window.polyconeViewer = viewer;

  function fail(e) {
    viewer.errors.push(String(e && e.stack ? e.stack : e));
    var box = document.createElement('div');
    box.id = 'error';
    box.textContent = 'polycone viewer: ' + e;
    document.body.appendChild(box);
    console.error('polycone viewer:', e);
  }

  var data;
  try {
    data = JSON.parse(document.getElementById('polycone-data').textContent);
    var source = document.getElementById('three-source').textContent;
    var url = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
    import(url).then(function (THREE) {
      URL.revokeObjectURL(url);
      try { start(THREE, data); } catch (e) { fail(e); }
    }, fail);
  } catch (e) { fail(e); }

  // ---- numbers and vectors: exact JSON numbers are integers or strings "p/q" ----
  function num(x) {
    if (typeof x === 'number') return x;
    var s = String(x), k = s.indexOf('/');
    return k < 0 ? Number(s) : Number(s.slice(0, k)) / Number(s.slice(k + 1));
  }
  function vec(a) { return a.map(num); }
  function v3(a) { var p = vec(a); return [p[0], p[1], p.length > 2 ? p[2] : 0]; }
  function add(a, b) { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function scale(a, s) { return [a[0] * s, a[1] * s, a[2] * s]; }
  function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  function cross(a, b) {
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  }
  function norm(a) { return Math.sqrt(dot(a, a)); }
  function unit(a) { var n = norm(a); return n > 0 ? scale(a, 1 / n) : [0, 0, 1]; }
  function fmt(x) {
    var v = num(x);
    if (Math.abs(v - Math.round(v)) < 1e-12) return String(Math.round(v));
    return typeof x === 'string' && x.length < 12 ? x : v.toPrecision(4);
  }
  function fmtVec(a) { return '(' + a.map(fmt).join(', ') + ')'; }
  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  var COLOURS = {
    part: 0x4f81bd, environment: 0x9a9a9a, fixed: 0x8c8c8c, finger: 0x333333,
    single: 0xd62728, all: 0xff7f0e, any: 0x9467bd, normal: 0x222222, friction: 0xf2b134,
    translation: 0x2ca02c, axis: 0x7b3294, cone: 0x4f81bd, polar: 0xe66101, candidate: 0x777777,
    chosen: 0xd62728, remove: 0xd62728, touch: 0xf0a030
  };
  // the fingers' colours (a finger and its contact region), by its place in the grasp, as in
  // the grasp pictures (src/picture/grasp_picture.cpp)
  var FINGER_COLOURS = [0xd62728, 0x1f77b4, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf];
  function css(c) { return '#' + ('000000' + c.toString(16)).slice(-6); }

  function start(THREE, d) {
    var view = document.getElementById('view');
    var panel = document.getElementById('panel');
    var labels = document.getElementById('labels');
    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xffffff, 1);
    view.appendChild(renderer.domElement);
    var scene = new THREE.Scene();
    var camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
    camera.up.set(0, 0, 1);
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    var light = new THREE.DirectionalLight(0xffffff, 2.2);
    light.position.set(0.4, 0.3, 1);
    camera.add(light);
    scene.add(camera);

    var planar = d.space === 'planar' || d.dim === 2;
    var points = [];   // every point drawn, for the frame
    var pickables = [];
    var labelList = [];
    var deferred = [];  // what runs once the camera is placed: the first item chosen
    var partGroup = new THREE.Group();
    scene.add(partGroup);

    // ---- drawing helpers ----
    function material(colour, opacity) {
      return new THREE.MeshStandardMaterial({
        color: colour, roughness: 0.75, metalness: 0.0, flatShading: true,
        transparent: opacity < 1, opacity: opacity, side: THREE.DoubleSide,
        depthWrite: opacity >= 1, polygonOffset: true, polygonOffsetFactor: 1,
        polygonOffsetUnits: 1
      });
    }
    function lineMaterial(colour, width) {
      return new THREE.LineBasicMaterial({ color: colour, linewidth: width || 1 });
    }
    function segments(pairs, colour, parent) {
      var g = new THREE.BufferGeometry();
      var flat = [];
      pairs.forEach(function (p) { flat.push(p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2]); });
      g.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
      var l = new THREE.LineSegments(g, lineMaterial(colour));
      (parent || scene).add(l);
      return l;
    }
    function label(text, at, colour, parent) {
      var div = el('div', {}, text);
      if (colour !== undefined) div.style.color = css(colour);
      labels.appendChild(div);
      var entry = { div: div, at: at, parent: parent || null };
      labelList.push(entry);
      return entry;
    }
    function meshFrom(vertices, triangles, colour, opacity, parent, info) {
      var g = new THREE.BufferGeometry();
      var flat = [];
      vertices.forEach(function (p) { flat.push(p[0], p[1], p[2]); points.push(p); });
      g.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
      g.setIndex([].concat.apply([], triangles));
      var soup = g.toNonIndexed();
      soup.computeVertexNormals();
      var mesh = new THREE.Mesh(soup, material(colour, opacity));
      mesh.userData.info = info;
      (parent || scene).add(mesh);
      var edges = new THREE.LineSegments(new THREE.EdgesGeometry(g, 10), lineMaterial(0x222222));
      (parent || scene).add(edges);
      if (info) pickables.push(mesh);
      return mesh;
    }
    function polygonMesh(polygon, colour, opacity, parent, info, z) {
      var shape = new THREE.Shape(polygon.map(function (p) { return new THREE.Vector2(p[0], p[1]); }));
      var g = new THREE.ShapeGeometry(shape);
      var mesh = new THREE.Mesh(g, material(colour, opacity));
      mesh.position.z = z || 0;
      mesh.userData.info = info;
      (parent || scene).add(mesh);
      var ring = polygon.map(function (p) { return [p[0], p[1], z || 0]; });
      ring.forEach(function (p) { points.push(p); });
      var pairs = ring.map(function (p, i) { return [p, ring[(i + 1) % ring.length]]; });
      segments(pairs, 0x222222, parent);
      if (info) pickables.push(mesh);
      return mesh;
    }
    // a contact region: unlit and translucent (REGION_OPACITY), drawn over its face
    var REGION_OPACITY = 0.55;
    function regionMaterial(colour) {
      return new THREE.MeshBasicMaterial({
        color: colour, transparent: true, opacity: REGION_OPACITY, side: THREE.DoubleSide,
        depthWrite: false, polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -4
      });
    }
    function regionTriangle(vs, colour, parent, info) {
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute([].concat(vs[0], vs[1], vs[2]), 3));
      var m = new THREE.Mesh(g, regionMaterial(colour));
      m.userData.info = info;
      parent.add(m);
      segments([[vs[0], vs[1]], [vs[1], vs[2]], [vs[2], vs[0]]], colour, parent);
    }
    function regionSegment(vs, colour, parent, info) {
      // a band along the edge, size / 50 wide, in the plane z = 0 of a planar scene
      var d = sub(vs[1], vs[0]), n = norm(d);
      if (!(n > 0)) return;
      var w = scale(unit([-d[1], d[0], 0]), size * 0.01);
      var q = [add(vs[0], w), sub(vs[0], w), sub(vs[1], w), add(vs[1], w)];
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute([].concat(q[0], q[1], q[2], q[0], q[2], q[3]), 3));
      var m = new THREE.Mesh(g, regionMaterial(colour));
      m.material.opacity = 0.8;
      m.userData.info = info;
      parent.add(m);
    }
    function sphere(at, radius, colour, parent, info, onTop) {
      var m = new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 14),
        new THREE.MeshBasicMaterial({ color: colour, depthTest: !onTop, transparent: !!onTop }));
      m.position.set(at[0], at[1], at[2]);
      if (onTop) m.renderOrder = 10;
      m.userData.info = info;
      (parent || scene).add(m);
      if (info) pickables.push(m);
      return m;
    }
    function arrow(from, dir, length, colour, parent, onTop) {
      var a = new THREE.ArrowHelper(new THREE.Vector3(dir[0], dir[1], dir[2]).normalize(),
        new THREE.Vector3(from[0], from[1], from[2]), length, colour, length * 0.25, length * 0.12);
      if (onTop) {
        a.traverse(function (o) {
          if (o.material) { o.material.depthTest = false; o.material.transparent = true; o.renderOrder = 9; }
        });
      }
      (parent || scene).add(a);
      return a;
    }

    // ---- the frame: every point of the answer ----
    function bodiesPoints() {
      var ps = [];
      (d.bodies || []).forEach(function (b) {
        (b.polygon || []).forEach(function (p) { ps.push(v3(p)); });
        (b.vertices || []).forEach(function (p) { ps.push(v3(p)); });
        if (b.point) ps.push(v3(b.point));
      });
      ((d.scene && d.scene.contacts) || []).forEach(function (c) { ps.push(v3(c.point)); });
      return ps;
    }
    function boxOf(ps) {
      var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      ps.forEach(function (p) {
        for (var k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
      });
      if (!ps.length) { lo = [-1, -1, -1]; hi = [1, 1, 1]; }
      return { lo: lo, hi: hi, centre: scale(add(lo, hi), 0.5), size: Math.max(norm(sub(hi, lo)), 1e-9) };
    }
    // the frame: the part and the contacts (the environment may reach past it), else all
    function focusPoints() {
      var ps = [];
      (d.bodies || []).forEach(function (b) {
        if (b.role === 'part' || b.role === 'finger') ((b.polygon || b.vertices) || (b.point ? [b.point] : [])).forEach(function (p) { ps.push(v3(p)); });
      });
      ((d.scene && d.scene.contacts) || []).forEach(function (c) { ps.push(v3(c.point)); });
      return ps.length && d.kind !== 'assembly' ? ps : bodiesPoints();
    }
    var frame = boxOf(focusPoints());
    var size = frame.size > 1e-9 && isFinite(frame.size) ? frame.size : 2;
    if (d.kind === 'cone' || d.kind === 'polytope') size = 2;
    // cwc: the cone's picture beside the part, a cube of half-width insetScale, in the frame
    var insetScale = size * 0.3, insetAt = [frame.hi[0] + size * 0.8, frame.centre[1], frame.centre[2]];
    var cwcInset = null, framePoints = [];
    if (d.kind === 'cwc') [-1, 1].forEach(function (a) { framePoints.push(add(insetAt, [a * insetScale * 1.8, a * insetScale * 1.8, a * insetScale * 1.8])); });

    // ---- the panel ----
    panel.appendChild(el('h1', {}, d.title || 'polycone'));
    function section(title) { panel.appendChild(el('h2', {}, title)); }
    function line(text, cls) { var p = el('div', cls ? { class: cls } : {}, text); panel.appendChild(p); return p; }
    function verdict(name, value) {
      var p = el('div', {});
      p.appendChild(document.createTextNode(name + ': '));
      var s = el('span', { class: value ? 'yes' : 'no', 'data-test': name }, value ? 'yes' : 'no');
      p.appendChild(s);
      panel.appendChild(p);
    }
    var info = el('div', { class: 'small', id: 'picked' }, 'Drag to orbit, wheel to zoom, right-drag to pan, click to pick.');

    // ---- bodies and contacts of a scene ----
    var partCentre = frame.centre;
    function drawBodies(filter) {
      (d.bodies || []).forEach(function (b, i) {
        if (filter && !filter(b)) return;
        var role = b.role;
        var colour = COLOURS[role] !== undefined ? COLOURS[role] : COLOURS.environment;
        var parent = role === 'part' && d.kind !== 'assembly' ? partGroup : scene;
        var text = (role === 'part' ? 'part' : role) + ' ' + (b.name || '');
        var opacity = role === 'part' ? 0.9 : 0.3;
        if (b.polygon) b.object = polygonMesh(b.polygon.map(vec), colour, opacity, parent, text, role === 'part' ? 0 : -0.001 * size);
        else if (b.vertices) b.object = meshFrom(b.vertices.map(v3), b.triangles, colour, opacity, parent, text);
        else if (b.point) {
          b.object = sphere(v3(b.point), size * 0.02, COLOURS.finger, scene, 'finger ' + b.name);
          label(b.name, v3(b.point), COLOURS.finger).owner = b.object;
        }
        if (role === 'part') {
          var ps = (b.polygon || b.vertices).map(v3);
          partCentre = boxOf(ps).centre;
        }
      });
    }
    function contactKind(c) {
      if (c.normal) return 'single';
      return c.combine === 'any' ? 'any' : 'all';
    }
    var contactObjects = [];
    function drawContacts(contacts, highlight) {
      contactObjects.forEach(function (o) { o.parent.remove(o); });
      contactObjects = [];
      labelList = labelList.filter(function (l) {
        if (l.contact) { l.div.remove(); return false; }
        return true;
      });
      (contacts || []).forEach(function (c, i) {
        if (highlight && !highlight(i)) return;
        var p = v3(c.point);
        var kind = contactKind(c);
        var normals = c.normal ? [c.normal] : c.normals || [];
        var g = new THREE.Group();
        scene.add(g);
        contactObjects.push(g);
        var name = c.name || 'contact ' + (i + 1);
        sphere(p, size * 0.018, COLOURS[kind], g,
          name + ': ' + kind + ' contact at ' + fmtVec(c.point) + ', normal' + (normals.length > 1 ? 's ' : ' ') +
          normals.map(fmtVec).join(' ') + (c.friction !== undefined ? ', friction ' + fmt(c.friction) : ''), true);
        normals.forEach(function (n) {
          var u = unit(v3(n));
          arrow(p, u, size * 0.16, COLOURS.normal, g, true);
          var mu = c.friction !== undefined ? num(c.friction) : 0;
          if (mu > 0) frictionCone(p, u, mu, g);
        });
        var l = label(name, p, COLOURS[kind]);
        l.contact = true;
      });
    }
    function frictionCone(p, u, mu, parent) {
      var h = size * 0.12, r = h * mu;
      if (planar) {
        var t = [-u[1], u[0], 0];
        var a = add(p, add(scale(u, h), scale(t, r))), b = add(p, sub(scale(u, h), scale(t, r)));
        var g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.Float32BufferAttribute([].concat(p, a, b), 3));
        var m = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: COLOURS.friction, transparent: true, opacity: 0.45, side: THREE.DoubleSide, depthWrite: false }));
        parent.add(m);
        segments([[p, a], [p, b]], COLOURS.friction, parent);
        return;
      }
      var cone = new THREE.Mesh(new THREE.ConeGeometry(r, h, 32, 1, true),
        new THREE.MeshBasicMaterial({ color: COLOURS.friction, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false }));
      // ConeGeometry: apex at +h/2 on y; turn it so that the apex sits on p and it opens along u
      cone.geometry.rotateX(Math.PI);
      cone.geometry.translate(0, h / 2, 0);
      cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(u[0], u[1], u[2]));
      cone.position.set(p[0], p[1], p[2]);
      parent.add(cone);
    }

    // ---- motions: a twist [v; w] (planar [dx, dy, dtheta]) as a screw motion ----
    function twist3(t) {
      var x = vec(t);
      if (x.length === 3) return { v: [x[0], x[1], 0], w: [0, 0, x[2]] };
      return { v: [x[0], x[1], x[2]], w: [x[3], x[4], x[5]] };
    }
    function screwOf(t) {
      var s = twist3(t), w2 = dot(s.w, s.w);
      if (w2 === 0) return { translation: true, v: s.v, w: s.w };
      return { translation: false, v: s.v, w: s.w, axisPoint: scale(cross(s.w, s.v), 1 / w2),
        pitch: dot(s.w, s.v) / w2, direction: unit(s.w) };
    }
    // The pose after time s: points p move as dp/ds = v + w x p.
    function screwMatrix(sc, s) {
      var m = new THREE.Matrix4();
      if (sc.translation) return m.makeTranslation(sc.v[0] * s, sc.v[1] * s, sc.v[2] * s);
      var q = sc.axisPoint, angle = norm(sc.w) * s;
      var along = scale(sc.direction, sc.pitch * angle);
      var r = new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(sc.direction[0], sc.direction[1], sc.direction[2]), angle);
      m.makeTranslation(q[0] + along[0], q[1] + along[1], q[2] + along[2]);
      m.multiply(r);
      m.multiply(new THREE.Matrix4().makeTranslation(-q[0], -q[1], -q[2]));
      return m;
    }
    function screwRange(sc, ps) {
      // the motion's time that moves the part by about a fifth of the frame (rotations by 35 degrees at most)
      var far = 0;
      ps.forEach(function (p) { far = Math.max(far, norm(add(sc.v, cross(sc.w, p)))); });
      var s = far > 0 ? 0.2 * size / far : 0;
      if (!sc.translation) s = Math.min(s, 0.6 / norm(sc.w));
      return s;
    }
    var motion = null;  // {group, screw, range, trail}
    function setMotion(group, t, ps, showAxis) {
      if (motion && motion.axis) { scene.remove(motion.axis); }
      if (motion) motion.group.matrix.identity();
      motion = null;
      if (!t) return;
      var sc = screwOf(t);
      if (norm(sc.v) === 0 && norm(sc.w) === 0) return;
      motion = { group: group, screw: sc, range: screwRange(sc, ps) };
      group.matrixAutoUpdate = false;
      if (showAxis && !sc.translation) {
        var q = sc.axisPoint, u = sc.direction;
        var a = add(q, scale(u, -size)), b = add(q, scale(u, size));
        var g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(a[0], a[1], a[2]), new THREE.Vector3(b[0], b[1], b[2])]);
        var l = new THREE.Line(g, new THREE.LineDashedMaterial({ color: COLOURS.axis, dashSize: size * 0.03, gapSize: size * 0.02 }));
        l.computeLineDistances();
        motion.axis = l;
        scene.add(l);
      }
    }
    function describeScrew(t) {
      var sc = screwOf(t);
      if (sc.translation) return 'a translation along ' + fmtVec(sc.v.map(function (x) { return +x.toPrecision(6); }));
      var r = function (a) { return fmtVec(a.map(function (x) { return +x.toPrecision(4); })); };
      return 'a screw motion: axis through ' + r(sc.axisPoint) + ' along ' + r(sc.direction) +
        ', pitch ' + (+sc.pitch.toPrecision(4)) + ', turning ' + (planar ? (sc.w[2] > 0 ? 'counter-clockwise' : 'clockwise') : 'right-handed about the axis');
    }

    function translationArrows(cones, from, parent, dims) {
      var n = 0;
      (cones || []).forEach(function (c) {
        (c.rays || []).forEach(function (r) { arrow(from, v3(r.slice(0, dims)), size * 0.3, COLOURS.translation, parent, true); ++n; });
        (c.lines || []).forEach(function (r) {
          var u = v3(r.slice(0, dims));
          arrow(from, u, size * 0.3, COLOURS.translation, parent, true);
          arrow(from, scale(u, -1), size * 0.3, COLOURS.translation, parent, true);
          ++n;
        });
      });
      return n;
    }

    function legend(items) {
      var p = el('div', { class: 'small' });
      items.forEach(function (it) {
        var s = el('span', { class: 'swatch' });
        s.style.background = css(it[0]);
        p.appendChild(s);
        p.appendChild(document.createTextNode(it[1] + '   '));
      });
      panel.appendChild(p);
    }
    function list(items, onChoose, ordered) {
      var ol = el(ordered === false ? 'ul' : 'ol', {});
      var lis = items.map(function (text, i) {
        var li = el('li', { class: 'item', 'data-index': String(i) }, text);
        li.addEventListener('click', function () {
          lis.forEach(function (x) { x.classList.remove('chosen'); });
          li.classList.add('chosen');
          onChoose(i);
          render();
        });
        ol.appendChild(li);
        return li;
      });
      panel.appendChild(ol);
      return lis;
    }

    // ---- each kind ----
    var contacts = (d.scene && d.scene.contacts) || [];
    var report = d.report || {};
    if (d.kind === 'cone' || d.kind === 'polytope') drawConeKind();
    else if (d.kind === 'assembly') drawAssembly();
    else drawSceneKind();

    function drawSceneKind() {
      drawBodies();
      drawContacts(contacts);
      var dims = planar ? 2 : 3;
      if (report.form_closure !== undefined) {
        section('Verdicts');
        verdict('form closure', report.form_closure);
        if (report.accessible !== undefined) verdict('accessible', report.accessible);
        if (report.force_closure !== undefined && report.force_closure !== null) verdict('force closure', report.force_closure === true);
      }
      var escape = report.form_closure_certificate && report.form_closure_certificate.escape;
      if (escape) {
        section('Escape motion');
        line('twist ' + fmtVec(escape) + ': ' + describeScrew(escape), 'small');
        setMotion(partGroup, escape, partPoints(), true);
      }
      if (report.translational_directions && report.translational_directions.length) {
        var n = translationArrows(report.translational_directions, partCentre, scene, dims);
        if (n) { section('Translations'); line(n + ' translational direction' + (n > 1 ? 's' : '') + ' of A (green arrows from the part\'s centre)', 'small'); }
      }
      if (d.kind === 'modes' && report.modes) {
        section('Contact modes (' + report.modes.length + ')');
        line('Click a mode to show its witness motion; its contacts that stay on are marked.', 'small');
        list(report.modes.map(function (m) {
          var s = Object.keys(m.sliding || {});
          return 'on ' + (m.contacting.length ? m.contacting.map(cname).join(', ') : 'none') +
            (s.length ? '; sliding ' + s.map(function (k) { return cname(+k); }).join(', ') : '') +
            '; twist ' + fmtVec(m.twist);
        }), function (i) {
          var m = report.modes[i];
          drawContacts(contacts, function (k) { return m.contacting.indexOf(k) >= 0; });
          setMotion(partGroup, m.twist, partPoints(), true);
          info.textContent = 'mode ' + (i + 1) + ': ' + describeScrew(m.twist);
        });
      }
      if (d.kind === 'grasps' && report.grasps) {
        var candidates = (report.candidates || []).map(v3);
        candidates.forEach(function (p, i) { sphere(p, size * 0.01, COLOURS.candidate, scene, 'candidate ' + i); });
        section('Grasps (' + report.grasps.length + ' reported, best first)');
        if (!report.grasps.length) line('No subset of the candidates holds the part.', 'small');
        var chosen = new THREE.Group();
        scene.add(chosen);
        var lis = list(report.grasps.map(function (g, i) {
          return '#' + (i + 1) + '  epsilon ' + (g.quality === null || g.quality === undefined ? '-' : (+num(g.quality).toPrecision(4))) +
            '  candidates ' + g.candidates.join(' ');
        }), function (i) {
          while (chosen.children.length) chosen.remove(chosen.children[0]);
          var regs = report.grasps[i].regions;
          report.grasps[i].points.forEach(function (p, k) {
            sphere(v3(p), size * 0.022, regs ? FINGER_COLOURS[k % FINGER_COLOURS.length] : COLOURS.chosen, chosen, 'finger of grasp ' + (i + 1), true);
          });
          regionsNote.textContent = '';
          viewer.regions = [];
          if (regs) {
            // --regions: each finger's independent contact region, in the finger's colour: a
            // translucent triangle on its face (spatial), a thick segment along its edge
            // (planar); a region of one vertex (a corner, a mesh edge) draws nothing more
            var regionGroup = new THREE.Group();
            chosen.add(regionGroup);
            var word = report.grasps[i].regions_exact ? 'maximal' : 'guaranteed';
            regs.forEach(function (r, k) {
              var colour = FINGER_COLOURS[k % FINGER_COLOURS.length];
              var vs = r.vertices.map(v3);
              var what = 'contact region of c' + r.candidate + ' (' + word + ')';
              if (vs.length === 3) regionTriangle(vs, colour, regionGroup, what);
              else if (vs.length === 2) regionSegment(vs, colour, regionGroup, what);
              else return;
              var c = scale(vs.reduce(add, [0, 0, 0]), 1 / vs.length);
              viewer.regions.push({ candidate: r.candidate, finger: k, vertices: vs, centre: c, colour: colour, opacity: REGION_OPACITY });
            });
            viewer.showRegions = function (on) { regionGroup.visible = on; render(); };
            regionsNote.textContent = 'Coloured on the part: grasp ' + (i + 1) + "'s independent contact regions, " +
              'one per finger (every choice of one point in each still closes): ' + word +
              (report.grasps[i].regions_exact ? ' (none can grow a step on the grid 1/' + report.region_steps + ')'
                : ' (maybe not the largest on the grid 1/' + report.region_steps + ')') + '.';
          }
          var cone = d.grasp_cones && d.grasp_cones[i];
          if (cone) {
            // its contact wrench cone, projected on the forces, clipped to a cube beside the part
            var inset = new THREE.Group();
            inset.position.set(frame.hi[0] + size * 0.22, frame.centre[1], frame.centre[2]);
            inset.scale.setScalar(size * 0.1);
            chosen.add(inset);
            drawRegionInto(inset, conePlanes(cone, 3), COLOURS.polar, 0.5, 'grasp ' + (i + 1) + "'s wrench cone on " + (planar ? '(fx, fy, m)' : '(fx, fy, fz)'));
            segments([[[-1, -1, -1], [1, -1, -1]], [[-1, -1, -1], [-1, 1, -1]], [[-1, -1, -1], [-1, -1, 1]]], 0x888888, inset);
            cwcNote.textContent = 'Orange, beside the part: grasp ' + (i + 1) + "'s contact wrench cone " +
              (planar ? 'in (fx, fy, m)' : 'projected on the forces (fx, fy, fz)') + ', clipped to a cube (' + (cone.rays || []).length + ' rays, ' + (cone.lines || []).length + ' lines).';
          }
        });
        var cwcNote = line('', 'small');
        var regionsNote = line('', 'small');
        if (lis.length) deferred.push(function () { lis[0].click(); });
      }
      if (d.kind === 'fixtures' && report.fixtures) {
        section('Fixtures (' + report.fixtures.length + ' reported, best first)');
        if (!report.fixtures.length) line('No fixture holds the part.', 'small');
        var fixtureGroup = new THREE.Group();
        scene.add(fixtureGroup);
        var pitch = num(report.lattice || 1);
        var fl = list(report.fixtures.map(function (f, i) {
          return '#' + (i + 1) + (f.quality !== undefined ? '  quality ' + (+num(f.quality).toPrecision(4)) : '') +
            '  locators ' + f.locators.map(fmtVec).join(' ');
        }), function (i) {
          var f = report.fixtures[i];
          var R = f.pose.rotation.map(vec), t = vec(f.pose.translation);
          var m = new THREE.Matrix4().set(R[0][0], R[0][1], 0, t[0], R[1][0], R[1][1], 0, t[1], 0, 0, 1, 0, 0, 0, 0, 1);
          partGroup.matrixAutoUpdate = false;
          partGroup.matrix.copy(m);
          while (fixtureGroup.children.length) fixtureGroup.remove(fixtureGroup.children[0]);
          f.locators.forEach(function (l) { sphere([num(l[0]) * pitch, num(l[1]) * pitch, 0], size * 0.03, COLOURS.finger, fixtureGroup, 'locator at ' + fmtVec(l)); });
          if (f.clamp_segment) segments([f.clamp_segment.map(v3)].map(function (p) { return [p[0], p[1]]; }), COLOURS.chosen, fixtureGroup);
          drawContacts(f.contacts);
          info.textContent = 'fixture ' + (i + 1) + ': the part posed by rotation ' + JSON.stringify(R.map(function (r) { return r.map(function (x) { return +x.toPrecision(4); }); })) + ', translation ' + fmtVec(t.map(function (x) { return +x.toPrecision(4); }));
        });
        if (fl.length) deferred.push(function () { fl[0].click(); });
      }
      if (d.kind === 'cwc' && d.cwc) {
        section('Contact wrench cone');
        line((d.cwc.rays || []).length + ' extreme rays, ' + (d.cwc.lines || []).length + ' lines; ' + (d.cwc.faces || []).length + ' facets, ' + (d.cwc.equalities || []).length + ' equalities (wrenches ' + (planar ? '(fx, fy, m)' : '(fx, fy, fz, mx, my, mz)') + ')', 'small');
        var views = d.cwc_views || [];
        if (views.length) {
          line(planar ? 'Drawn beside the part (orange), clipped to a cube: its rays w, its facets c.'
            : 'Drawn beside the part (orange), clipped to a cube: a projection (click to choose), its rays w, its facets c.', 'small');
          var cwcGroup = new THREE.Group();
          scene.add(cwcGroup);
          var cwcDetails = el('div', { id: 'cwc-view' });
          var showView = function (k) {
            while (cwcGroup.children.length) cwcGroup.remove(cwcGroup.children[0]);
            labelList = labelList.filter(function (l) { if (l.cwc) { l.div.remove(); return false; } return true; });
            var before = labelList.length;
            var v = views[k];
            cwcInset = new THREE.Group();
            cwcInset.position.set(insetAt[0], insetAt[1], insetAt[2]);
            cwcInset.scale.setScalar(insetScale);
            cwcGroup.add(cwcInset);
            cwcInset.updateMatrixWorld(true);
            drawRegionInto(cwcInset, conePlanes(v.cone, 3), COLOURS.polar, 0.6, 'the contact wrench cone ' + v.name, 'c');
            v.axes.forEach(function (name, j) {
              var e = [0, 0, 0]; e[j] = 1;
              segments([[scale(e, -1.25), scale(e, 1.25)]], 0x888888, cwcInset);
              label(name, scale(e, 1.35), 0x555555, cwcInset);
            });
            var n = 0;
            (v.cone.rays || []).forEach(function (r) {
              var u = unit(v3(r));
              arrow([0, 0, 0], u, 1.0, COLOURS.cone, cwcInset, true);
              label('w' + (++n), scale(u, 1.12), COLOURS.cone, cwcInset).ray = true;
            });
            (v.cone.lines || []).forEach(function (r) {
              var u = unit(v3(r));
              arrow([0, 0, 0], u, 1.0, COLOURS.cone, cwcInset, true);
              arrow([0, 0, 0], scale(u, -1), 1.0, COLOURS.cone, cwcInset, true);
              label('\u00b1w' + (++n), scale(u, 1.12), COLOURS.cone, cwcInset).ray = true;
            });
            labelList.slice(before).forEach(function (l) { l.cwc = true; });
            cwcDetails.innerHTML = '';
            cwcDetails.appendChild(el('h2', {}, 'Drawn: ' + v.name));
            var c = v.cone;
            cwcDetails.appendChild(el('div', { class: 'small' }, (c.rays || []).length + ' rays, ' + (c.lines || []).length + ' lines; ' + (c.faces || []).length + ' facets, ' + (c.equalities || []).length + ' equalities' +
              ((c.faces || []).length + (c.equalities || []).length === 0 ? ': all of R^3 (every ' + (planar ? 'wrench' : v.name.indexOf('forces') >= 0 ? 'force' : 'moment') + ' is reached)' : '')));
            (c.rays || []).forEach(function (r, j) { cwcDetails.appendChild(el('div', { class: 'small' }, 'w' + (j + 1) + ' = ' + fmtVec(r))); });
            (c.faces || []).forEach(function (r, j) { cwcDetails.appendChild(el('div', { class: 'small' }, 'c' + (j + 1) + ' = ' + fmtVec(r) + '  (c . w <= 0)')); });
            viewer.cwcView = k;
          };
          var viewItems = views.length > 1 ? list(views.map(function (v) { return v.name; }), showView) : null;
          panel.appendChild(cwcDetails);
          deferred.push(function () { if (viewItems) viewItems[0].click(); else showView(0); });
        }
        if (!planar || !views.length) {
          section('Its facets (in all ' + (planar ? '3' : '6') + ' coordinates)');
          (d.cwc.faces || []).slice(0, 12).forEach(function (r, i) { line('a' + (i + 1) + ' = ' + fmtVec(r) + '  (a . w <= 0)', 'small'); });
          if ((d.cwc.faces || []).length > 12) line('... ' + d.cwc.faces.length + ' in all (the report lists them)', 'small');
        }
      }
      if (d.kind === 'quality' && report.quality !== undefined) {
        section('Quality');
        line('epsilon ' + JSON.stringify(report.quality).slice(0, 80), 'small');
      }
      if (d.kind === 'contacts' || d.kind === 'cwc' || d.kind === 'fixtures') {
        section('Contacts (' + contacts.length + ')');
      }
      section('Legend');
      legend([[COLOURS.single, 'contact (one normal)'], [COLOURS.all, 'concave corner (all normals)'],
        [COLOURS.any, 'convex corner (any normal)'], [COLOURS.friction, 'friction cone'],
        [COLOURS.translation, 'translation'], [COLOURS.axis, 'screw axis']]);
      section('Picked');
      panel.appendChild(info);
    }
    function cname(i) { var c = contacts[i]; return c && c.name ? c.name : 'contact ' + (i + 1); }
    function partPoints() {
      var ps = [];
      (d.bodies || []).forEach(function (b) {
        if (b.role === 'part') ((b.polygon || b.vertices) || []).forEach(function (p) { ps.push(v3(p)); });
      });
      if (!ps.length) contacts.forEach(function (c) { ps.push(v3(c.point)); });
      return ps;
    }

    // ---- assemblies: each step moves its parts along its direction ----
    // Each step has its own picture: the parts removed before are hidden, the parts it
    // removes are red and move along its direction, the parts they touch are orange, the
    // translations their contacts allow are green arrows; beside it, the blocking graph of
    // the parts left at that step along its direction (its NDBG cell's arcs among them).
    function drawAssembly() {
      var parts = {};
      (d.bodies || []).forEach(function (b) {
        var g = parts[b.part] || (parts[b.part] = new THREE.Group());
        scene.add(g);
        var ps = (b.polygon || b.vertices).map(v3);
        var colour = b.role === 'fixed' ? COLOURS.fixed : COLOURS.part;
        var m = b.polygon ? polygonMesh(b.polygon.map(vec), colour, 0.85, g, 'part ' + b.part)
          : meshFrom(ps, b.triangles, colour, 0.85, g, 'part ' + b.part);
        g.userData.meshes = (g.userData.meshes || []).concat([m]);
        g.userData.colour = colour;
        g.userData.points = (g.userData.points || []).concat(ps);
      });
      Object.keys(parts).forEach(function (name) { label(name, boxOf(parts[name].userData.points).centre, 0x222222, parts[name]).owner = parts[name]; });
      section('Verdict');
      verdict('disassemblable', report.disassemblable === true);
      var steps = report.sequence || [];
      section('Disassembly (' + steps.length + ' step' + (steps.length === 1 ? '' : 's') + ')');
      line('Click a step to see it: its parts (red) move along its direction, the parts they touch are orange, the parts removed before are hidden.', 'small');
      var graph = el('div', { id: 'step-graph' });
      var arrows = new THREE.Group();
      scene.add(arrows);
      list(steps.map(function (s, i) {
        return 'remove ' + s.remove.join(', ') + ' from ' + (s.from.length ? s.from.join(', ') : 'nothing') + ' along ' + fmtVec(s.direction);
      }), function (i) {
        var step = steps[i];
        var touched = touchedBy(step);
        Object.keys(parts).forEach(function (n) {
          var g = parts[n];
          g.visible = step.remove.indexOf(n) >= 0 || step.from.indexOf(n) >= 0;
          g.matrix.identity();
          var colour = step.remove.indexOf(n) >= 0 ? COLOURS.remove : touched[n] ? COLOURS.touch : g.userData.colour;
          g.userData.meshes.forEach(function (m) { m.material.color.setHex(colour); });
          g.userData.role = step.remove.indexOf(n) >= 0 ? 'remove' : touched[n] ? 'touch' : step.from.indexOf(n) >= 0 ? 'rest' : 'gone';
        });
        motion = null;
        var moving = step.remove.map(function (n) { return parts[n]; }).filter(Boolean);
        assemblyMotion = { parts: moving, dir: unit(v3(step.direction)) };
        while (arrows.children.length) arrows.remove(arrows.children[0]);
        var ps = [];
        moving.forEach(function (g) { ps = ps.concat(g.userData.points); });
        var centre = boxOf(ps).centre;
        arrow(centre, v3(step.direction), size * 0.35, COLOURS.remove, arrows, true);
        var m = motionOf(step);
        if (m) translationArrows(m.translations, centre, arrows, planar ? 2 : 3);
        drawGraph(graph, step, i, touched, m);
        viewer.step = i;
      });
      panel.appendChild(graph);
      section('Legend');
      legend([[COLOURS.remove, 'removed at this step, its direction'], [COLOURS.touch, 'touched by it'],
        [COLOURS.translation, 'the translations its contacts allow']]);
      section('Picked');
      panel.appendChild(info);
      if (steps.length) deferred.push(function () { panel.querySelector('li.item').click(); });
    }
    var assemblyMotion = null;
    // the parts of the step's `from` that its removed parts touch: name -> contacts
    function touchedBy(step) {
      var out = {};
      (report.touching || []).forEach(function (t) {
        var a = t.parts[0], b = t.parts[1];
        if (step.remove.indexOf(a) >= 0 && step.from.indexOf(b) >= 0) out[b] = (out[b] || 0) + num(t.contacts);
        if (step.remove.indexOf(b) >= 0 && step.from.indexOf(a) >= 0) out[a] = (out[a] || 0) + num(t.contacts);
      });
      return out;
    }
    function sameSet(a, b) { return a.length === b.length && a.every(function (x) { return b.indexOf(x) >= 0; }); }
    // the separating motion of the step's parts from the rest (the report's motions)
    function motionOf(step) {
      var ms = report.motions || [];
      for (var k = 0; k < ms.length; ++k)
        if (sameSet(ms[k].moving, step.remove) && sameSet(ms[k].rest, step.from)) return ms[k];
      return null;
    }
    function cellFor(step) {
      // the step's NDBG cell (its "cell" in the extended graph's list), else the cell of its
      // direction
      var ext = report.ndbg && report.ndbg.extended, cells = (ext && ext.cells) || [];
      if (step.cell !== undefined && cells[step.cell]) return cells[step.cell];
      var u = unit(v3(step.direction));
      for (var k = 0; k < cells.length; ++k)
        if (norm(sub(unit(v3(cells[k].direction)), u)) < 1e-9) return cells[k];
      return null;
    }
    function drawGraph(holder, step, i, touched, m) {
      // the blocking graph of the parts left at this step, along its direction: an arrow
      // from each blocker to the part it blocks (none enters the removed parts)
      holder.innerHTML = '';
      var names = (report.parts || []).map(function (p) { return p.name; });
      var group = names.filter(function (n) { return step.remove.indexOf(n) >= 0 || step.from.indexOf(n) >= 0; });
      var cell = cellFor(step);
      holder.appendChild(el('h2', {}, 'Step ' + (i + 1) + ': remove ' + step.remove.join(', ') + ' along ' + fmtVec(step.direction)));
      var n = group.length, w = 300, h = 230, r = 82;
      var ns = 'http://www.w3.org/2000/svg';
      var svg = document.createElementNS(ns, 'svg');
      svg.setAttribute('class', 'graph');
      svg.setAttribute('width', w);
      svg.setAttribute('height', h);
      svg.setAttribute('data-step', String(i));
      svg.innerHTML = '<defs><marker id="head" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" markerHeight="7" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#444444"/></marker>' +
        '<marker id="headred" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" markerHeight="7" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="' + css(COLOURS.remove) + '"/></marker></defs>';
      var at = group.map(function (_, k) { var a = 2 * Math.PI * k / Math.max(n, 1) - Math.PI / 2; return [w / 2 + r * Math.cos(a), h / 2 + r * Math.sin(a)]; });
      var removed = function (k) { return step.remove.indexOf(group[k]) >= 0; };
      function edge(a, b, arrowHead, red, bend) {
        var dx = at[b][0] - at[a][0], dy = at[b][1] - at[a][1], len = Math.sqrt(dx * dx + dy * dy) || 1;
        var ux = dx / len, uy = dy / len, off = bend ? 5 : 0;
        var x1 = at[a][0] + ux * 9 - uy * off, y1 = at[a][1] + uy * 9 + ux * off;
        var x2 = at[b][0] - ux * 9 - uy * off, y2 = at[b][1] - uy * 9 + ux * off;
        var ln = document.createElementNS(ns, 'line');
        ln.setAttribute('x1', x1); ln.setAttribute('y1', y1); ln.setAttribute('x2', x2); ln.setAttribute('y2', y2);
        ln.setAttribute('stroke', red ? css(COLOURS.remove) : arrowHead ? '#444444' : '#999999');
        ln.setAttribute('stroke-width', red ? 2.2 : arrowHead ? 1.4 : 1.2);
        ln.setAttribute('class', arrowHead ? 'arc' : 'touch');
        ln.setAttribute(arrowHead ? 'data-from' : 'data-a', group[a]);
        ln.setAttribute(arrowHead ? 'data-to' : 'data-b', group[b]);
        if (arrowHead) ln.setAttribute('marker-end', red ? 'url(#headred)' : 'url(#head)');
        else ln.setAttribute('stroke-dasharray', '4 3');
        svg.appendChild(ln);
      }
      var arcs = [];
      ((cell && cell.arcs) || []).forEach(function (a) {
        var x = group.indexOf(names[a[0]]), y = group.indexOf(names[a[1]]);
        if (x >= 0 && y >= 0) arcs.push([x, y]);
      });
      arcs.forEach(function (a) {
        var both = arcs.some(function (b) { return b[0] === a[1] && b[1] === a[0]; });
        edge(a[0], a[1], true, removed(a[0]) || removed(a[1]), both);
      });
      (report.touching || []).forEach(function (t) {
        var a = group.indexOf(t.parts[0]), b = group.indexOf(t.parts[1]);
        if (a < 0 || b < 0 || arcs.some(function (x) { return (x[0] === a && x[1] === b) || (x[0] === b && x[1] === a); })) return;
        edge(a, b, false, false, false);
      });
      group.forEach(function (name, k) {
        var c = document.createElementNS(ns, 'circle');
        c.setAttribute('cx', at[k][0]); c.setAttribute('cy', at[k][1]); c.setAttribute('r', 6);
        c.setAttribute('fill', removed(k) ? css(COLOURS.remove) : touched[name] ? css(COLOURS.touch) : '#555555');
        c.setAttribute('class', 'node');
        c.setAttribute('data-name', name);
        svg.appendChild(c);
        var t = document.createElementNS(ns, 'text');
        t.setAttribute('x', at[k][0] + 9); t.setAttribute('y', at[k][1] - 6);
        t.setAttribute('font-size', '12');
        t.textContent = name;
        svg.appendChild(t);
      });
      holder.appendChild(svg);
      holder.appendChild(el('div', { class: 'small' }, cell && cell.arcs
        ? 'The blocking graph of the parts left (' + group.join(', ') + ') along ' + fmtVec(step.direction) +
          ': an arrow from a blocker to the part it blocks; no arrow enters the removed parts (red). Dashed: parts that touch with no blocking between them.'
        : 'Which parts touch (the report has no blocking arcs); red the removed parts.'));
      var ts = Object.keys(touched);
      var blocks = arcs.filter(function (a) { return removed(a[0]) && !removed(a[1]); }).map(function (a) { return group[a[1]]; });
      holder.appendChild(el('div', { class: 'small', 'data-test': 'touches' }, 'Touches: ' + (ts.length ? ts.map(function (x) { return x + ' (' + touched[x] + ' contacts)'; }).join(', ') : 'nothing')));
      holder.appendChild(el('div', { class: 'small', 'data-test': 'blocks' }, 'Blocks along ' + fmtVec(step.direction) + ' (they wait for it): ' + (blocks.length ? blocks.filter(function (x, k) { return blocks.indexOf(x) === k; }).join(', ') : 'nothing')));
      if (m && m.translations) {
        var rays = [];
        m.translations.forEach(function (c) {
          (c.rays || []).forEach(function (x) { rays.push(fmtVec(x)); });
          (c.lines || []).forEach(function (x) { rays.push('\u00b1' + fmtVec(x)); });
        });
        holder.appendChild(el('div', { class: 'small', 'data-test': 'allowed' }, 'Its contacts with the rest allow the translations spanned by ' + (rays.length ? rays.join(' ') : 'none') + ' (green)'));
      }
    }

    // ---- cones of R^2 and R^3 (clipped to the cube [-1, 1]^d) and polytopes ----
    // A convex region { x | a . x <= b } of R^3: its vertices (every three planes that meet
    // in one point inside all), its faces (the vertices on each plane, in order around it).
    function region(planes) {
      var vs = [];
      var eps = 1e-9;
      for (var i = 0; i < planes.length; ++i)
        for (var j = i + 1; j < planes.length; ++j)
          for (var k = j + 1; k < planes.length; ++k) {
            var a = planes[i].a, b = planes[j].a, c = planes[k].a;
            var bc = cross(b, c), det = dot(a, bc);
            if (Math.abs(det) < 1e-12) continue;
            var x = scale(add(add(scale(bc, planes[i].b), scale(cross(c, a), planes[j].b)), scale(cross(a, b), planes[k].b)), 1 / det);
            if (planes.every(function (p) { return dot(p.a, x) <= p.b + eps * (1 + Math.abs(p.b)); })) {
              if (!vs.some(function (v) { return norm(sub(v, x)) < 1e-7; })) vs.push(x);
            }
          }
      var faces = [];
      planes.forEach(function (p, index) {
        var on = vs.filter(function (v) { return Math.abs(dot(p.a, v) - p.b) < 1e-7 * (1 + norm(p.a)); });
        if (on.length < 3) return;
        var c = scale(on.reduce(add, [0, 0, 0]), 1 / on.length);
        var n = unit(p.a), e1 = unit(sub(on[0], c)), e2 = cross(n, e1);
        on.sort(function (u, v) {
          return Math.atan2(dot(sub(u, c), e2), dot(sub(u, c), e1)) - Math.atan2(dot(sub(v, c), e2), dot(sub(v, c), e1));
        });
        faces.push({ plane: index, ring: on, centre: c });
      });
      return { vertices: vs, faces: faces };
    }
    function cubePlanes(dims) {
      var ps = [];
      for (var k = 0; k < 3; ++k) {
        var e = [0, 0, 0]; e[k] = 1;
        var r = k < dims ? 1 : 0;  // R^2: the plane z = 0
        ps.push({ a: e, b: r, cube: true });
        ps.push({ a: scale(e, -1), b: r, cube: true });
      }
      return ps;
    }
    function conePlanes(c, dims) {
      var ps = cubePlanes(dims);
      (c.faces || []).forEach(function (f, i) { ps.push({ a: v3(f.slice(0, dims)), b: 0, face: i }); });
      (c.equalities || []).forEach(function (f) { var a = v3(f.slice(0, dims)); ps.push({ a: a, b: 0 }); ps.push({ a: scale(a, -1), b: 0 }); });
      return ps;
    }
    function drawRegion(planes, colour, opacity, what, faceLabels) {
      return drawRegionInto(scene, planes, colour, opacity, what, faceLabels);
    }
    function drawRegionInto(parent, planes, colour, opacity, what, faceLabels) {
      var r = region(planes);
      var g = new THREE.Group();
      parent.add(g);
      r.faces.forEach(function (f) {
        var tri = [];
        for (var k = 1; k + 1 < f.ring.length; ++k) tri.push([0, k, k + 1]);
        var p = planes[f.plane];
        meshFrom(f.ring, tri, colour, opacity, g, what + (p.face !== undefined ? ', on its face a' + (p.face + 1) : p.cube ? ' (clipped by the cube)' : ''));
        if (faceLabels && p.face !== undefined) {
          label(faceLabels + (p.face + 1), f.centre, colour, parent === scene ? null : parent);
        }
      });
      if (!r.faces.length && r.vertices.length >= 2) {  // a segment: a ray alone, say
        segments([[r.vertices[0], r.vertices[1]]], colour, g);
      }
      return r;
    }
    function drawConeKind() {
      var dims = d.dim || 3;
      var axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]].slice(0, dims);
      axes.forEach(function (a, k) {
        segments([[scale(a, -1.2), scale(a, 1.2)]], 0x888888);
        label('x' + (k + 1), scale(a, 1.25), 0x555555);
      });
      points.push([-1.2, -1.2, -1.2], [1.2, 1.2, dims === 3 ? 1.2 : 0]);
      if (d.kind === 'polytope') return drawPolytope(dims);
      var A = d.cone, P = d.polar;
      section('The cone A (blue) and its polar A* (orange)');
      line('Both clipped by the cube [-1, 1]^' + dims + '. Rays u_j of A and the face normals a_i, which span A*.', 'small');
      drawRegion(conePlanes(A, dims), COLOURS.cone, 0.55, 'A', 'a');
      drawRegion(conePlanes(P, dims), COLOURS.polar, 0.35, 'A*', null);
      function rayArrows(c, colour, name) {
        var k = 0;
        (c.rays || []).forEach(function (r) {
          var u = unit(v3(r.slice(0, dims)));
          arrow([0, 0, 0], u, 1.0, colour, scene, true);
          label(name + (++k), scale(u, 1.08), colour);
        });
        (c.lines || []).forEach(function (r) {
          var u = unit(v3(r.slice(0, dims)));
          arrow([0, 0, 0], u, 1.0, colour, scene, true);
          arrow([0, 0, 0], scale(u, -1), 1.0, colour, scene, true);
          label('line ' + name + (++k), scale(u, 1.08), colour);
        });
      }
      rayArrows(A, COLOURS.cone, 'u');
      (A.faces || []).forEach(function (f, i) {
        var u = unit(v3(f.slice(0, dims)));
        arrow([0, 0, 0], u, 0.8, COLOURS.polar, scene, true);
        label('a' + (i + 1), scale(u, 0.88), COLOURS.polar);
      });
      section('A');
      line((A.rays || []).length + ' rays, ' + (A.lines || []).length + ' lines; ' + (A.faces || []).length + ' faces, ' + (A.equalities || []).length + ' equalities', 'small');
      (A.rays || []).forEach(function (r, i) { line('u' + (i + 1) + ' = ' + fmtVec(r), 'small'); });
      (A.faces || []).forEach(function (r, i) { line('a' + (i + 1) + ' = ' + fmtVec(r) + '  (a . x <= 0)', 'small'); });
      section('Legend');
      legend([[COLOURS.cone, 'A, its rays u'], [COLOURS.polar, 'A*, spanned by the face normals a']]);
      section('Picked');
      panel.appendChild(info);
    }
    function drawPolytope(dims) {
      // d.facets: rows [b, a1 .. ad] meaning b + a . x >= 0 (cdd's H form)
      var planes = (d.facets || []).map(function (r, i) { var x = vec(r); return { a: v3(scale(x.slice(1), -1)), b: x[0], face: i }; });
      if (dims === 2) planes = planes.concat([{ a: [0, 0, 1], b: 0, cube: true }, { a: [0, 0, -1], b: 0, cube: true }]);
      var r = drawRegion(planes, COLOURS.cone, 0.6, 'the polytope', 'f');
      var vs = (d.vertices || []).map(v3);
      vs.forEach(function (v, i) { sphere(v, 0.03, 0x222222, scene, 'vertex ' + (i + 1) + ' ' + fmtVec(d.vertices[i]), true); });
      section('Polytope');
      line(vs.length + ' vertices, ' + (d.facets || []).length + ' facets (' + r.faces.length + ' drawn)', 'small');
      vs.forEach(function (v, i) { line('v' + (i + 1) + ' = ' + fmtVec(d.vertices[i]), 'small'); });
      section('Picked');
      panel.appendChild(info);
    }

    // ---- camera and orbit ----
    var framed = d.kind === 'cone' || d.kind === 'polytope' ? points : focusPoints().concat(framePoints);
    if (!framed.length) framed = points.length ? points : [[-1, -1, -1], [1, 1, 1]];
    var all = boxOf(framed);
    var target = new THREE.Vector3(all.centre[0], all.centre[1], all.centre[2]);
    var radius = Math.max(all.size, 1e-6);
    var orbit = { azimuth: planar ? -Math.PI / 2 : -Math.PI / 3, elevation: planar ? Math.PI / 2 - 0.001 : 0.45, distance: radius * 2.2 };
    if (planar && d.kind === 'cwc') { orbit.azimuth = -Math.PI / 3; orbit.elevation = 0.6; }  // the cone beside the part is 3-D
    function placeCamera() {
      var ce = Math.cos(orbit.elevation), se = Math.sin(orbit.elevation);
      camera.position.set(target.x + orbit.distance * ce * Math.cos(orbit.azimuth),
        target.y + orbit.distance * ce * Math.sin(orbit.azimuth), target.z + orbit.distance * se);
      camera.near = orbit.distance / 100;
      camera.far = orbit.distance * 100;
      camera.lookAt(target);
      camera.updateProjectionMatrix();
      camera.updateMatrixWorld();
    }
    function resize() {
      var w = view.clientWidth || 640, h = view.clientHeight || 480;
      renderer.setSize(w, h);
      camera.aspect = w / h;
      placeCamera();
    }
    var clock = { t: 0, running: true, last: null };
    // Labels on what is hidden do not show through: a label is hidden when a surface drawn
    // opaque enough (opacity 0.5 or more, depth-tested) lies between the eye and its point,
    // other than its owner's (a part's name sits inside the part). Computed by casting the
    // ray from the eye, on every still frame and at most every 150 ms while it moves.
    var occlusion = { last: -1e9, ray: new THREE.Raycaster() };
    function isWithin(o, owner) { while (o) { if (o === owner) return true; o = o.parent; } return false; }
    function occluders() {
      var list = [];
      scene.traverseVisible(function (o) {
        var m = o.material;
        if (o.isMesh && m && m.depthTest !== false && (m.opacity === undefined || m.opacity >= 0.5)) list.push(o);
      });
      return list;
    }
    function updateOcclusion(quick) {
      var now = (window.performance && performance.now()) || Date.now();
      if (quick && now - occlusion.last < 150) return;
      occlusion.last = now;
      var list = occluders(), eye = camera.getWorldPosition(new THREE.Vector3());
      var tolerance = 2e-3 * Math.max(radius, 1e-9);
      labelList.forEach(function (l) {
        var p = new THREE.Vector3(l.at[0], l.at[1], l.at[2]);
        if (l.parent) p.applyMatrix4(l.parent.matrixWorld);
        var dir = p.clone().sub(eye), dist = dir.length();
        l.occluded = false;
        if (!(dist > tolerance)) return;
        occlusion.ray.set(eye, dir.divideScalar(dist));
        occlusion.ray.near = 0;
        occlusion.ray.far = dist - tolerance;
        var hits = occlusion.ray.intersectObjects(list, false);
        l.occluded = hits.some(function (h) { return !(l.owner && isWithin(h.object, l.owner)); });
        l.div.setAttribute('data-occluded', l.occluded ? 'true' : 'false');
      });
    }
    function render(quick) {
      if (motion && motion.range > 0) {
        var s = motion.range * 0.5 * (1 - Math.cos(clock.t * 1.6));
        motion.group.matrix.copy(screwMatrix(motion.screw, s));
        motion.group.matrixWorldNeedsUpdate = true;
      }
      if (assemblyMotion) {
        var a = 0.5 * (1 - Math.cos(clock.t * 1.6)) * radius * 0.6;
        assemblyMotion.parts.forEach(function (g) {
          g.matrixAutoUpdate = false;
          g.matrix.makeTranslation(assemblyMotion.dir[0] * a, assemblyMotion.dir[1] * a, assemblyMotion.dir[2] * a);
          g.matrixWorldNeedsUpdate = true;
        });
      }
      scene.updateMatrixWorld(true);
      renderer.render(scene, camera);
      updateOcclusion(quick === true);
      var w = view.clientWidth, h = view.clientHeight;
      labelList.forEach(function (l) {
        var v = new THREE.Vector3(l.at[0], l.at[1], l.at[2]);
        if (l.parent) v.applyMatrix4(l.parent.matrixWorld);
        v.project(camera);
        var hidden = v.z > 1 || (l.parent && !l.parent.visible) || l.occluded;
        l.div.style.display = hidden ? 'none' : '';
        l.div.style.left = ((v.x + 1) / 2 * w).toFixed(1) + 'px';
        l.div.style.top = ((1 - v.y) / 2 * h).toFixed(1) + 'px';
      });
    }
    function loop(now) {
      if (clock.running) {
        if (clock.last !== null) clock.t += (now - clock.last) / 1000;
        clock.last = now;
        render(true);
      }
      requestAnimationFrame(loop);
    }

    var drag = null;
    renderer.domElement.addEventListener('contextmenu', function (e) { e.preventDefault(); });
    renderer.domElement.addEventListener('pointerdown', function (e) {
      drag = { x: e.clientX, y: e.clientY, button: e.button, moved: false };
      renderer.domElement.setPointerCapture(e.pointerId);
    });
    renderer.domElement.addEventListener('pointermove', function (e) {
      if (!drag) return;
      var dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
      drag.x = e.clientX; drag.y = e.clientY;
      if (drag.button === 2 || e.shiftKey) {
        var k = orbit.distance / view.clientHeight;
        var right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
        var up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
        target.addScaledVector(right, -dx * k).addScaledVector(up, dy * k);
      } else {
        viewer.orbit(-dx * 0.008, dy * 0.008);
      }
      placeCamera();
      render();
    });
    renderer.domElement.addEventListener('pointerup', function (e) {
      if (drag && !drag.moved) pick(e);
      drag = null;
    });
    renderer.domElement.addEventListener('wheel', function (e) {
      e.preventDefault();
      orbit.distance *= Math.exp(e.deltaY * 0.001);
      placeCamera();
      render();
    }, { passive: false });
    var raycaster = new THREE.Raycaster();
    function pick(e) {
      var rect = renderer.domElement.getBoundingClientRect();
      var m = new THREE.Vector2((e.clientX - rect.left) / rect.width * 2 - 1, -(e.clientY - rect.top) / rect.height * 2 + 1);
      raycaster.setFromCamera(m, camera);
      var hits = raycaster.intersectObjects(pickables, false).filter(function (h) {
        var o = h.object;
        while (o) { if (!o.visible) return false; o = o.parent; }
        return true;
      });
      // markers drawn on top win over the surfaces behind them
      hits.sort(function (a, b) { return (b.object.renderOrder - a.object.renderOrder) || (a.distance - b.distance); });
      info.textContent = hits.length ? hits[0].object.userData.info : 'nothing here';
      if (hits.length) {
        var p = hits[0].point;
        info.textContent += '  [picked at (' + p.x.toPrecision(4) + ', ' + p.y.toPrecision(4) + ', ' + p.z.toPrecision(4) + ')]';
      }
    }

    // ---- the handle for tests ----
    viewer.orbit = function (da, de) {
      orbit.azimuth += da;
      orbit.elevation = Math.max(-Math.PI / 2 + 0.01, Math.min(Math.PI / 2 - 0.001, orbit.elevation + de));
      placeCamera();
      render();
    };
    viewer.project = function (x, y, z) {
      var v = new THREE.Vector3(x, y, z || 0).project(camera);
      var rect = renderer.domElement.getBoundingClientRect();
      return [rect.left + (v.x + 1) / 2 * rect.width, rect.top + (1 - v.y) / 2 * rect.height];
    };
    viewer.still = function () { clock.running = false; clock.t = 0; render(); };
    // the animation at time t (seconds), stopped there; the moving part's pose as a 4x4 matrix
    // (column-major, three.js's order), or null when nothing moves
    viewer.seek = function (t) { clock.running = false; clock.t = t; render(); };
    viewer.motionMatrix = function () { return motion ? motion.group.matrix.toArray() : null; };
    viewer.render = function () { render(); };
    // cwc: the point of the cone's picture at cone coordinates x (the cube [-1, 1]^3 it is clipped to)
    viewer.insetPoint = function (x) {
      if (!cwcInset) return null;
      return new THREE.Vector3(x[0], x[1], x[2]).applyMatrix4(cwcInset.matrixWorld).toArray();
    };
    // the eye's position, for tests (which labels face it)
    viewer.eye = function () { return camera.getWorldPosition(new THREE.Vector3()).toArray(); };
    viewer.data = d;
    viewer.contactColour = function (i) { return COLOURS[contactKind(contacts[i])]; };
    viewer.background = 0xffffff;

    window.addEventListener('resize', function () { resize(); render(); });
    resize();
    deferred.forEach(function (f) { f(); });
    render();
    requestAnimationFrame(loop);
    viewer.ready = true;
  }
})();
