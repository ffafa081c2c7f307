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

void SpatialDrawing::draw_bodies() {
  // Every face of every body, back to front by the depth of its middle; a face is its
  // triangles filled (no stroke) and its edges where it meets another face.
  struct Face {
    std::size_t body;
    std::vector<std::size_t> triangles;
    double depth = 0;
    bool front = false;
  };
  std::vector<Face> faces;
  for (std::size_t b = 0; b < p_.bodies.size(); ++b) {
    const geometry::Polyhedron& m = *p_.bodies[b].mesh;
    std::map<std::size_t, std::size_t> index;  // face id -> position in faces
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const std::size_t f = t < m.face_of.size() ? m.face_of[t] : t;
      auto [it, fresh] = index.try_emplace(f, faces.size());
      if (fresh) faces.push_back({b, {}, 0, false});
      faces[it->second].triangles.push_back(t);
    }
  }
  for (Face& f : faces) {
    const geometry::Polyhedron& m = *p_.bodies[f.body].mesh;
    double depth = 0;
    V3 normal{0, 0, 0};
    for (std::size_t t : f.triangles) {
      const auto& tri = m.triangles[t];
      const V3 a = v3(m.vertices[tri[0]]), b = v3(m.vertices[tri[1]]), c = v3(m.vertices[tri[2]]);
      depth += dot(a, toward_) + dot(b, toward_) + dot(c, toward_);
      const V3 n = cross(sub(b, a), sub(c, a));
      normal = {normal[0] + n[0], normal[1] + n[1], normal[2] + n[2]};
    }
    f.depth = depth / (3.0 * static_cast<double>(f.triangles.size()));
    f.front = dot(normal, toward_) > 0;
  }
  std::stable_sort(faces.begin(), faces.end(),
                   [](const Face& a, const Face& b) { return a.depth < b.depth; });
  const V3 light = unit3({0.25, -0.6, 1});
  w_.open("g", {{"class", "faces"}});
  for (const Face& f : faces) {
    const SpatialBody& body = p_.bodies[f.body];
    const geometry::Polyhedron& m = *body.mesh;
    const Style st = style_of(body.role);
    // The face's edges: those of its triangles not shared with another triangle of it.
    std::map<std::pair<std::size_t, std::size_t>, int> count;
    std::string d;
    V3 normal{0, 0, 0};
    for (std::size_t t : f.triangles) {
      const auto& tri = m.triangles[t];
      std::vector<Pt> pts;
      for (std::size_t k = 0; k < 3; ++k) {
        pts.push_back(at(v3(m.vertices[tri[k]])));
        ++count[std::minmax(tri[k], tri[(k + 1) % 3])];
      }
      d += (d.empty() ? "" : " ") + svg::polyline_path(pts, true);
      const V3 a = v3(m.vertices[tri[0]]);
      const V3 n = cross(sub(v3(m.vertices[tri[1]]), a), sub(v3(m.vertices[tri[2]]), a));
      normal = {normal[0] + n[0], normal[1] + n[1], normal[2] + n[2]};
    }
    const double shade = 0.6 + 0.4 * std::max(0.0, dot(unit3(normal), light));
    if (body.role != "ghost" && f.front) {
      unsigned r = 0, g = 0, bl = 0;
      std::sscanf(st.fill, "#%02x%02x%02x", &r, &g, &bl);
      char fill[16];
      std::snprintf(fill, sizeof fill, "#%02x%02x%02x", static_cast<unsigned>(r * shade),
                    static_cast<unsigned>(g * shade), static_cast<unsigned>(bl * shade));
      w_.leaf("path", {{"class", "face"},
                       {"data-body", body.name},
                       {"d", d},
                       {"fill", fill},
                       {"fill-opacity", num(st.opacity)},
                       {"stroke", "none"}});
    }
    for (const auto& [e, n] : count) {
      if (n != 1) continue;
      Attrs a = {{"class", f.front ? "edge" : "hidden-edge"},
                 {"d", svg::polyline_path(
                           {at(v3(m.vertices[e.first])), at(v3(m.vertices[e.second]))}, false)}};
      for (auto& kv :
           svg::stroke_attrs(f.front && body.role != "ghost" ? svg::Stroke{st.edge, 1.3, ""}
                                                             : svg::Stroke{"#999", 0.8, "3 3"}))
        a.push_back(kv);
      w_.leaf("path", a);
    }
  }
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
                 num(toward_[0], 4) + " " + num(toward_[1], 4) + " " + num(toward_[2], 4)}});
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
