// The orthographic view of a spatial scene, assembly or grasp (`--svg` on spatial input):
// the bodies' faces shaded back to front, their edges where two faces meet, the contacts
// with their normals, candidate points, motion arrows, an axis triad and a side panel.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "polycone/picture/svg.hpp"
#include "svg_writer.hpp"
#include "view3.hpp"

namespace polycone::picture {
namespace {

using detail::sub;
using detail::unit3;
using detail::V3;
using detail::v3;
using svg::Attrs;
using svg::num;
using svg::Pt;
using svg::Writer;

constexpr double kSideW = 318;
constexpr std::size_t kMaxNamed = 10;
// The largest number of triangles put in a BSP tree (the tree's cost grows with their
// square on a curved mesh, where every triangle is a face).
constexpr std::size_t kMaxBspTriangles = 6000;

struct Style {
  const char* fill;
  const char* edge;
  double opacity;
};

Style style_of(const std::string& role) {
  if (role == "fixed") return {"#b0b0b0", "#555", 0.45};
  if (role == "moved") return {"#7f8fa8", "#1f3050", 0.9};
  if (role == "ghost") return {"#ffffff", "#888", 0.0};
  return {"#9db4d8", "#1f3050", 0.85};  // the part
}

class SpatialDrawing {
 public:
  SpatialDrawing(std::ostream& out, const SpatialPicture& p, double fs, double width, double height,
                 svg::Placer* placer)
      : w_(out, placer), p_(p), fs_(fs), width_(width), height_(height) {
    const detail::View3 view = detail::standard_view();
    right_ = view.right;
    up_ = view.up;
    toward_ = view.toward;
  }
  void draw();
  double panel_bottom() const { return panel_bottom_; }

 private:
  Pt at(V3 x) const {
    return {centre_.x + scale_ * (dot(x, right_) - mid_.x),
            centre_.y - scale_ * (dot(x, up_) - mid_.y)};
  }
  Pt dir(V3 d) const { return {dot(d, right_), -dot(d, up_)}; }
  void fit();
  void draw_bodies();
  void draw_region(std::size_t r, bool front, const std::string& clip);
  void draw_contacts();
  void draw_arrows();
  void draw_triad();
  void draw_panel();

  Writer w_;
  const SpatialPicture& p_;
  double fs_, width_, height_;
  V3 right_, up_, toward_;
  Pt mid_, centre_;
  double scale_ = 1;
  Pt lo_, hi_;
  double panel_bottom_ = 0;
};

void SpatialDrawing::fit() {
  lo_ = {16, 56};
  hi_ = {width_ - kSideW - 16, height_ - 16};
  Pt blo{1e300, 1e300}, bhi{-1e300, -1e300};
  auto widen = [&](V3 x) {
    const Pt s{dot(x, right_), dot(x, up_)};
    blo = {std::min(blo.x, s.x), std::min(blo.y, s.y)};
    bhi = {std::max(bhi.x, s.x), std::max(bhi.y, s.y)};
  };
  for (const SpatialBody& b : p_.bodies)
    for (const auto& v : b.mesh->vertices) widen(v3(v));
  for (const Contact& c : p_.contacts) widen(v3(c.point));
  for (const auto& q : p_.points) widen(v3(q));
  for (const SpatialArrow& a : p_.arrows) widen(v3(a.from));
  if (blo.x > bhi.x) widen({0, 0, 0});
  const double span = std::max({bhi.x - blo.x, bhi.y - blo.y, 1e-9});
  mid_ = 0.5 * (blo + bhi);
  // Room around for the normals, the arrows and their labels.
  scale_ = std::min((hi_.x - lo_.x - 220) / std::max(bhi.x - blo.x, 0.3 * span),
                    (hi_.y - lo_.y - 200) / std::max(bhi.y - blo.y, 0.3 * span));
  if (!(scale_ > 0) || !std::isfinite(scale_)) scale_ = 1;
  centre_ = 0.5 * (lo_ + hi_);
}

// ---- the painter's order: a BSP tree of the bodies' faces (Fuchs, Kedem and Naylor 1980) ----
// Every face is cut into convex pieces (its triangles, split where another face's plane
// crosses them), and the tree gives an order in which each piece is drawn after every piece
// behind it, for any set of faces that do not cross (the bodies' surfaces). Each piece keeps
// which of its edges lie on its face's boundary, so that the face's edges are drawn with it
// and covered by what is in front.

// A convex piece of a face: its corners, and per edge k (corner k to k + 1) whether it lies on
// the face's boundary.
struct Piece {
  std::vector<V3> pts;
  std::vector<char> boundary;
  std::size_t face = 0;
};

struct Plane {
  V3 n;
  double c = 0;
};

struct BspNode {
  Plane plane;
  std::vector<Piece> on;  // the pieces in its plane
  std::ptrdiff_t front = -1, back = -1;
};

// Cuts a piece whose corners lie on both sides of `pl` (distances `d`, sides `side`) into
// its front and back parts; the cut's edges are no boundary.
void split(const Piece& p, const std::vector<double>& d, const std::vector<int>& side, Piece& front,
           Piece& back) {
  front = Piece{{}, {}, p.face};
  back = Piece{{}, {}, p.face};
  const std::size_t n = p.pts.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    const int sa = side[k], sb = side[k1];
    const char f = p.boundary[k];
    if (sa >= 0) {
      front.pts.push_back(p.pts[k]);
      front.boundary.push_back(sa > 0 || sb >= 0 ? f : 0);
    }
    if (sa <= 0) {
      back.pts.push_back(p.pts[k]);
      back.boundary.push_back(sa < 0 || sb <= 0 ? f : 0);
    }
    if ((sa > 0 && sb < 0) || (sa < 0 && sb > 0)) {
      const double t = d[k] / (d[k] - d[k1]);
      const V3& a = p.pts[k];
      const V3& b = p.pts[k1];
      const V3 x{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
      front.pts.push_back(x);
      front.boundary.push_back(sa < 0 ? f : 0);
      back.pts.push_back(x);
      back.boundary.push_back(sa > 0 ? f : 0);
    }
  }
}

// The pieces back to front as seen from `toward` (an orthographic view: the eye at infinity
// along it). `planes[f]` is face f's plane; `eps` the distance within which a corner counts
// as on a plane.
std::vector<Piece> painter_order(std::vector<Piece> pieces, const std::vector<Plane>& planes,
                                 const V3& toward, double eps) {
  std::vector<BspNode> nodes;
  // Build without recursion (a convex body's tree is a path as long as its faces).
  struct Work {
    std::vector<Piece> pieces;
    std::ptrdiff_t parent;
    bool front;
  };
  std::vector<Work> work;
  work.push_back({std::move(pieces), -1, false});
  while (!work.empty()) {
    Work job = std::move(work.back());
    work.pop_back();
    if (job.pieces.empty()) continue;
    const auto index = static_cast<std::ptrdiff_t>(nodes.size());
    nodes.push_back(BspNode{planes[job.pieces.front().face], {}, -1, -1});
    if (job.parent >= 0)
      (job.front ? nodes[static_cast<std::size_t>(job.parent)].front
                 : nodes[static_cast<std::size_t>(job.parent)].back) = index;
    const Plane pl = nodes.back().plane;
    std::vector<Piece> on, front, back;
    std::vector<double> d;
    std::vector<int> side;
    for (Piece& p : job.pieces) {
      d.assign(p.pts.size(), 0);
      side.assign(p.pts.size(), 0);
      bool pos = false, neg = false;
      for (std::size_t k = 0; k < p.pts.size(); ++k) {
        d[k] = dot(pl.n, p.pts[k]) - pl.c;
        side[k] = d[k] > eps ? 1 : d[k] < -eps ? -1 : 0;
        pos = pos || side[k] > 0;
        neg = neg || side[k] < 0;
      }
      if (pos && neg) {
        Piece f, b;
        split(p, d, side, f, b);
        front.push_back(std::move(f));
        back.push_back(std::move(b));
      } else if (pos) {
        front.push_back(std::move(p));
      } else if (neg) {
        back.push_back(std::move(p));
      } else {
        on.push_back(std::move(p));
      }
    }
    nodes[static_cast<std::size_t>(index)].on = std::move(on);
    work.push_back({std::move(front), index, true});
    work.push_back({std::move(back), index, false});
  }
  // Back to front: at each node the side away from the eye, the node, the side toward it.
  std::vector<Piece> out;
  struct Visit {
    std::ptrdiff_t node;
    bool emit;  // the node's own pieces (its far side done)
  };
  std::vector<Visit> stack;
  if (!nodes.empty()) stack.push_back({0, false});
  while (!stack.empty()) {
    const Visit v = stack.back();
    stack.pop_back();
    if (v.node < 0) continue;
    BspNode& node = nodes[static_cast<std::size_t>(v.node)];
    const bool eye_in_front = dot(node.plane.n, toward) >= 0;
    const std::ptrdiff_t far = eye_in_front ? node.back : node.front;
    const std::ptrdiff_t near = eye_in_front ? node.front : node.back;
    if (v.emit) {
      for (Piece& p : node.on) out.push_back(std::move(p));
      continue;
    }
    stack.push_back({near, false});
    stack.push_back({v.node, true});
    stack.push_back({far, false});
  }
  return out;
}

void SpatialDrawing::draw_bodies() {
  // Every face of every body (the triangles of one face id), drawn in a painter's order that
  // is right for every pair of pieces (a BSP tree, painter_order); a face is its pieces filled
  // (no stroke), the front faces only, and its edges where it meets another face (hidden
  // ones dashed), drawn with it. Past kMaxBspTriangles, the triangles by the depth of their
  // middles instead (a dense mesh: the order of neighbours is then right nearly everywhere).
  struct Face {
    std::size_t body;
    std::vector<std::size_t> triangles;
    bool front = false;
    std::string fill;
  };
  std::vector<Face> faces;
  std::size_t triangle_count = 0;
  for (std::size_t b = 0; b < p_.bodies.size(); ++b) {
    const geometry::Polyhedron& m = *p_.bodies[b].mesh;
    std::map<std::size_t, std::size_t> index;  // face id -> position in faces
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const std::size_t f = t < m.face_of.size() ? m.face_of[t] : t;
      auto [it, fresh] = index.try_emplace(f, faces.size());
      if (fresh) faces.push_back({b, {}, false, ""});
      faces[it->second].triangles.push_back(t);
    }
    triangle_count += m.triangles.size();
  }
  const V3 light = unit3({0.25, -0.6, 1});
  std::vector<Plane> planes;
  std::vector<Piece> pieces;
  double extent = 0;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    Face& f = faces[fi];
    const geometry::Polyhedron& m = *p_.bodies[f.body].mesh;
    V3 normal{0, 0, 0};
    std::map<std::pair<std::size_t, std::size_t>, int> count;  // the face's boundary: once
    for (std::size_t t : f.triangles) {
      const auto& tri = m.triangles[t];
      const V3 a = v3(m.vertices[tri[0]]), b = v3(m.vertices[tri[1]]), c = v3(m.vertices[tri[2]]);
      const V3 n = cross(sub(b, a), sub(c, a));
      normal = {normal[0] + n[0], normal[1] + n[1], normal[2] + n[2]};
      for (std::size_t k = 0; k < 3; ++k) ++count[std::minmax(tri[k], tri[(k + 1) % 3])];
      for (const V3& x : {a, b, c})
        extent = std::max({extent, std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
    }
    const V3 u = unit3(normal);
    f.front = dot(normal, toward_) > 0;
    const double shade = 0.6 + 0.4 * std::max(0.0, dot(u, light));
    const Style st = style_of(p_.bodies[f.body].role);
    unsigned r = 0, g = 0, bl = 0;
    std::sscanf(st.fill, "#%02x%02x%02x", &r, &g, &bl);
    char fill[16];
    std::snprintf(fill, sizeof fill, "#%02x%02x%02x", static_cast<unsigned>(r * shade),
                  static_cast<unsigned>(g * shade), static_cast<unsigned>(bl * shade));
    f.fill = fill;
    const V3 a0 = v3(m.vertices[m.triangles[f.triangles.front()][0]]);
    planes.push_back({u, dot(u, a0)});
    for (std::size_t t : f.triangles) {
      const auto& tri = m.triangles[t];
      Piece p{{}, {}, fi};
      for (std::size_t k = 0; k < 3; ++k) {
        p.pts.push_back(v3(m.vertices[tri[k]]));
        p.boundary.push_back(count[std::minmax(tri[k], tri[(k + 1) % 3])] == 1 ? 1 : 0);
      }
      pieces.push_back(std::move(p));
    }
  }
  if (triangle_count <= kMaxBspTriangles) {
    pieces = painter_order(std::move(pieces), planes, toward_, 1e-9 * std::max(extent, 1.0));
  } else {
    std::stable_sort(pieces.begin(), pieces.end(), [&](const Piece& a, const Piece& b) {
      auto depth = [&](const Piece& p) {
        double s = 0;
        for (const V3& x : p.pts) s += dot(x, toward_);
        return s / static_cast<double>(p.pts.size());
      };
      return depth(a) < depth(b);
    });
  }
  // Each contact region's face: the one whose triangle holds its centroid.
  constexpr std::size_t kNoFace = static_cast<std::size_t>(-1);
  std::vector<std::size_t> region_face(p_.regions.size(), kNoFace);
  for (std::size_t r = 0; r < p_.regions.size(); ++r) {
    const auto& vs = p_.regions[r].vertices;
    if (vs.size() < 3) continue;
    V3 c{0, 0, 0};
    for (const auto& v : vs) {
      const V3 x = v3(v);
      c = {c[0] + x[0] / 3, c[1] + x[1] / 3, c[2] + x[2] / 3};
    }
    for (std::size_t fi = 0; fi < faces.size() && region_face[r] == kNoFace; ++fi) {
      const geometry::Polyhedron& m = *p_.bodies[faces[fi].body].mesh;
      for (std::size_t t : faces[fi].triangles) {
        const auto& tri = m.triangles[t];
        const V3 a = v3(m.vertices[tri[0]]), b = v3(m.vertices[tri[1]]), e = v3(m.vertices[tri[2]]);
        const V3 n = cross(sub(b, a), sub(e, a));
        const double nn = dot(n, n);
        if (!(nn > 0) || std::abs(dot(n, sub(c, a))) > 1e-9 * std::sqrt(nn) * (1 + extent))
          continue;
        // inside: c on the inner side of each edge (within a little)
        const double tol = -1e-9 * nn;
        if (dot(cross(sub(b, a), sub(c, a)), n) >= tol &&
            dot(cross(sub(e, b), sub(c, b)), n) >= tol &&
            dot(cross(sub(a, e), sub(c, e)), n) >= tol) {
          region_face[r] = fi;
          break;
        }
      }
    }
  }
  std::size_t clips = 0;
  w_.open("g", {{"class", "faces"},
                {"data-order", triangle_count <= kMaxBspTriangles ? "bsp" : "depth"}});
  // A run of pieces of one face is one path, followed by its boundary's edges.
  for (std::size_t i = 0; i < pieces.size();) {
    std::size_t j = i;
    while (j < pieces.size() && pieces[j].face == pieces[i].face) ++j;
    const Face& f = faces[pieces[i].face];
    const SpatialBody& body = p_.bodies[f.body];
    const Style st = style_of(body.role);
    if (body.role != "ghost" && f.front) {
      std::string d;
      for (std::size_t k = i; k < j; ++k) {
        std::vector<Pt> pts;
        for (const V3& x : pieces[k].pts) pts.push_back(at(x));
        d += (d.empty() ? "" : " ") + svg::polyline_path(pts, true);
      }
      w_.leaf("path", {{"class", "face"},
                       {"data-body", body.name},
                       {"data-index", std::to_string(f.body)},
                       {"d", d},
                       {"fill", f.fill},
                       {"fill-opacity", num(st.opacity)},
                       {"stroke", "none"}});
    }
    const svg::Stroke stroke = f.front && body.role != "ghost" ? svg::Stroke{st.edge, 1.3, ""}
                                                               : svg::Stroke{"#999", 0.8, "3 3"};
    for (std::size_t k = i; k < j; ++k) {
      const Piece& p = pieces[k];
      for (std::size_t e = 0; e < p.pts.size(); ++e) {
        if (!p.boundary[e]) continue;
        Attrs a = {
            {"class", f.front ? "edge" : "hidden-edge"},
            {"d", svg::polyline_path({at(p.pts[e]), at(p.pts[(e + 1) % p.pts.size()])}, false)}};
        for (auto& kv : svg::stroke_attrs(stroke)) a.push_back(kv);
        w_.leaf("path", a);
      }
    }
    // The contact regions on this face: clipped to this run's pieces (what is drawn of the
    // face here), so that the faces in front paint over them as over the face.
    for (std::size_t r = 0; r < p_.regions.size(); ++r) {
      if (region_face[r] != pieces[i].face) continue;
      std::string clip;
      if (f.front && body.role != "ghost") {
        std::string d;
        for (std::size_t k = i; k < j; ++k) {
          std::vector<Pt> pts;
          for (const V3& x : pieces[k].pts) pts.push_back(at(x));
          d += (d.empty() ? "" : " ") + svg::polyline_path(pts, true);
        }
        clip = "region-clip-" + std::to_string(clips++);
        w_.open("clipPath", {{"id", clip}});
        w_.leaf("path", {{"d", d}});
        w_.close();
      }
      draw_region(r, f.front && body.role != "ghost", clip);
    }
    i = j;
  }
  for (std::size_t r = 0; r < p_.regions.size(); ++r)
    if (region_face[r] == kNoFace) draw_region(r, true, "");
  w_.close();
  // Names, at each body's middle.
  for (const SpatialBody& body : p_.bodies) {
    if (body.name.empty() || body.role == "ghost") continue;
    V3 c{0, 0, 0};
    for (const auto& v : body.mesh->vertices) {
      const V3 x = v3(v);
      c = {c[0] + x[0], c[1] + x[1], c[2] + x[2]};
    }
    const double n = static_cast<double>(std::max<std::size_t>(body.mesh->vertices.size(), 1));
    svg::label_near(w_, at({c[0] / n, c[1] / n, c[2] / n}), body.name, fs_, "normal", "#000", lo_,
                    hi_);
  }
}

void SpatialDrawing::draw_region(std::size_t r, bool front, const std::string& clip) {
  // A translucent triangle in the finger's colour on a face toward the viewer; on a face
  // away from it, its outline dashed (as the hidden edges).
  const SpatialRegion& region = p_.regions[r];
  std::vector<Pt> pts;
  std::string exact;
  for (const auto& v : region.vertices) {
    pts.push_back(at(v3(v)));
    for (std::size_t k = 0; k < 3; ++k)
      exact.append(exact.empty() ? "" : " ").append(k < v.size() ? v[k].get_str() : "0");
  }
  Attrs a = {{"class", "region"},
             {"data-candidate", std::to_string(region.candidate)},
             {"data-vertices", exact},
             {"data-front", front ? "true" : "false"},
             {"d", svg::polyline_path(pts, true)}};
  if (front) {
    a.insert(a.end(), {{"fill", region.colour},
                       {"fill-opacity", "0.55"},
                       {"stroke", region.colour},
                       {"stroke-width", "1.5"}});
    if (!clip.empty()) a.emplace_back("clip-path", "url(#" + clip + ")");
  } else {
    a.insert(a.end(), {{"fill", "none"},
                       {"stroke", region.colour},
                       {"stroke-width", "1.2"},
                       {"stroke-dasharray", "3 3"}});
  }
  w_.leaf("path", a);
}

void SpatialDrawing::draw_contacts() {
  for (const auto& q : p_.points) {
    const Pt s = at(v3(q));
    w_.leaf("circle", {{"class", "candidate"},
                       {"cx", num(s.x)},
                       {"cy", num(s.y)},
                       {"r", "2.2"},
                       {"fill", "#888"}});
  }
  for (std::size_t i = 0; i < p_.contacts.size(); ++i) {
    const Contact& c = p_.contacts[i];
    const std::string name = c.name.empty() ? "C" + std::to_string(i + 1) : c.name;
    w_.open("g",
            {{"class", "contact"}, {"id", "contact-" + std::to_string(i)}, {"data-name", name}});
    const Pt p = at(v3(c.point));
    Pt mean{0, 0};
    for (const auto& n : c.normals) {
      const Pt d = dir(unit3(v3(n)));
      mean = mean + d;
      // A normal toward the viewer projects short: drawn at least a little.
      const double len = 42 * std::max(svg::norm(d), 0.25);
      w_.open("g", {{"class", "normal"}});
      svg::arrow(w_, p, p + len * svg::unit(d), {"#000", 1.8, ""}, false, 9);
      w_.close();
    }
    w_.leaf("circle", {{"class", "contact-point"},
                       {"cx", num(p.x, 3)},
                       {"cy", num(p.y, 3)},
                       {"r", "4.5"},
                       {"fill", "#000"}});
    Pt u = svg::unit(-1.0 * mean);
    if (svg::norm(u) == 0) u = {-0.7, 0.7};
    // Many contacts (a mesh's patch corners) are not named: the report lists them.
    if (p_.contacts.size() <= kMaxNamed)
      svg::label_beside(w_, p, u, 12, name, fs_, "bold", "#000", lo_, hi_);
    w_.close();
  }
}

void SpatialDrawing::draw_arrows() {
  for (const SpatialArrow& a : p_.arrows) {
    const Pt from = at(v3(a.from));
    const Pt d = svg::unit(dir(unit3({a.direction[0], a.direction[1], a.direction[2]})));
    w_.open("g", {{"class", "motion"}, {"data-label", a.label}});
    if (svg::norm(d) == 0) {
      // Straight at the viewer (or away): a ring.
      w_.leaf("circle", {{"cx", num(from.x)},
                         {"cy", num(from.y)},
                         {"r", "9"},
                         {"fill", "none"},
                         {"stroke", "#1f4e96"},
                         {"stroke-width", "3"}});
    } else {
      svg::arrow(w_, from, from + 90.0 * d, {"#1f4e96", 3, ""}, false, 13);
    }
    svg::label_beside(w_, from + 90.0 * d, svg::norm(d) == 0 ? Pt{0.7, -0.7} : d, 8, a.label, fs_,
                      "bold", "#1f4e96", lo_, hi_);
    w_.close();
  }
}

void SpatialDrawing::draw_triad() {
  w_.open("g", {{"class", "axes"}});
  const Pt o = lo_ + Pt{50, hi_.y - lo_.y - 50};
  const char* names[] = {"x", "y", "z"};
  for (std::size_t k = 0; k < 3; ++k) {
    V3 e{0, 0, 0};
    e[k] = 1;
    const Pt d = dir(e);
    if (svg::norm(d) < 0.05) continue;
    svg::arrow(w_, o, o + 36.0 * d, {"#555", 1.4, ""}, false, 8);
    svg::label_beside(w_, o + 36.0 * d, svg::unit(d), 4, names[k], fs_, "bold", "#555", lo_, hi_);
  }
  w_.close();
}

void SpatialDrawing::draw_panel() {
  const double x = width_ - kSideW + 4, max_w = kSideW - 20;
  double y = 76;
  w_.open("g", {{"class", "sets"}});
  std::vector<std::string> lines = p_.panel;
  if (p_.contacts.size() > kMaxNamed)
    lines.push_back(std::to_string(p_.contacts.size()) +
                    " contacts, too many to name in the picture: the report lists them");
  for (const std::string& line : lines) {
    const bool heading = line.rfind("# ", 0) == 0;
    if (heading && y > 80) y += 0.4 * fs_;
    for (const std::string& l : svg::wrap(heading ? line.substr(2) : line, max_w, fs_)) {
      svg::label(w_, {x, y}, l, heading ? 1.08 * fs_ : fs_, "start", heading ? "bold" : "normal");
      y += 1.3 * fs_;
    }
  }
  w_.close();
  panel_bottom_ = y;
}

void SpatialDrawing::draw() {
  fit();
  open_svg(w_, width_, height_);
  w_.text("title", {}, p_.title);
  w_.text("desc", {}, "polycone: an orthographic view of a spatial answer");
  w_.leaf("rect", {{"width", num(width_)}, {"height", num(height_)}, {"fill", "#fff"}});
  svg::label(w_, {16, 34}, p_.title, 1.4 * fs_, "start", "bold", "#000", {{"class", "title"}});
  w_.leaf("rect", {{"class", "frame"},
                   {"x", num(lo_.x)},
                   {"y", num(lo_.y)},
                   {"width", num(hi_.x - lo_.x)},
                   {"height", num(hi_.y - lo_.y)},
                   {"fill", "none"},
                   {"stroke", "#bbb"}});
  w_.open("g", {{"class", "view"},
                {"data-projection", "orthographic"},
                {"data-toward",
                 num(toward_[0], 4) + " " + num(toward_[1], 4) + " " + num(toward_[2], 4)},
                // the screen point of x: (cx + s (x . right - mx), cy - s (x . up - my))
                {"data-map", num(scale_, 6) + " " + num(centre_.x, 6) + " " + num(centre_.y, 6) +
                                 " " + num(mid_.x, 6) + " " + num(mid_.y, 6)}});
  draw_triad();
  draw_bodies();
  draw_arrows();
  draw_contacts();
  w_.close();
  draw_panel();
  w_.finish();
}

}  // namespace

void write_spatial_svg(std::ostream& out, const SpatialPicture& p, const SvgOptions& options) {
  const double fs = std::max(12.0, options.font_size);
  const double width = std::isfinite(options.width) ? std::max(options.width, 640.0) : 980;
  double height = std::isfinite(options.height) ? std::max(options.height, 480.0) : 660;
  {
    // The panel's height first (a dry run without placement).
    std::ostringstream scratch;
    SpatialDrawing dry(scratch, p, fs, width, height, nullptr);
    dry.draw();
    height = std::max(height, std::ceil(dry.panel_bottom() + fs));
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg::Placer placer;
  placer.set_page(width, height);
  {
    std::ostringstream scratch;
    SpatialDrawing(scratch, p, fs, width, height, &placer).draw();
  }
  placer.place();
  SpatialDrawing(out, p, fs, width, height, &placer).draw();
}

}  // namespace polycone::picture
