// The picture of a polytope of R^2 or R^3 (`polycone plot FILE --svg OUT` on an
// inhomogeneous cdd file): its vertices and facets, found from each other by the exact
// conversion, drawn flat in R^2 and as an orthographic view in R^3, with the axes named.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "polycone/core/errors.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/io/cdd_cone.hpp"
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

constexpr double kPanelW = 330;

// A rational row as the integer vector of the same direction (denominators cleared).
Vector integer_row(const std::vector<Rational>& row) {
  Integer l = 1;
  for (const Rational& q : row) l = lcm(l, Integer(q.get_den()));
  Vector out;
  for (const Rational& q : row) {
    const Rational s = q * l;
    out.push_back(s.get_num());
  }
  Integer g = 0;
  for (const Integer& x : out) g = gcd(g, x);
  if (g > 1)
    for (Integer& x : out) x /= g;
  return out;
}

std::string point_text(const std::vector<Rational>& p) {
  std::string s = "(";
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + p[i].get_str();
  return s + ")";
}

// "x1 + x2 ≤ 1" for the cdd row b + a.x >= 0, i.e. -a.x <= b (or "= b" for an equality).
std::string facet_text(const std::vector<Rational>& row, bool equality,
                       const std::vector<std::string>& axes) {
  const Vector v = integer_row(row);  // (b, a) scaled
  Vector minus_a;
  for (std::size_t k = 1; k < v.size(); ++k) minus_a.push_back(-v[k]);
  return io::linear_form(minus_a, axes) + (equality ? " = " : " ≤ ") + v[0].get_str();
}

struct Polytope {
  std::size_t dim = 0;
  std::vector<std::vector<Rational>> vertices;
  std::vector<std::vector<Rational>> facets;  // cdd rows b a: b + a.x >= 0
  std::vector<bool> equality;
};

Polytope polytope_of(const io::CddMatrix& m, const std::string& name) {
  Polytope p;
  p.dim = m.cols - 1;
  if (p.dim != 2 && p.dim != 3)
    throw InputError(name + ": plot draws polytopes of R^2 and R^3; this one lives in R^" +
                     std::to_string(p.dim));
  const io::CddMatrix other = io::convert(m);
  const bool is_h = m.representation == io::Representation::H;
  const io::CddMatrix& h = is_h ? m : other;
  const io::CddMatrix& v = is_h ? other : m;
  for (std::size_t i = 0; i < v.rows.size(); ++i) {
    const auto& row = v.rows[i];
    if (sgn(row[0]) == 0)
      throw InputError(name + ": plot draws bounded polytopes; this polyhedron is unbounded (" +
                       std::string(std::binary_search(v.linearity.begin(), v.linearity.end(), i)
                                       ? "a line"
                                       : "a ray") +
                       " along " + point_text({row.begin() + 1, row.end()}) + ")");
    std::vector<Rational> x;
    for (std::size_t k = 1; k < row.size(); ++k) x.push_back(row[k] / row[0]);
    p.vertices.push_back(x);
  }
  if (p.vertices.empty()) throw InputError(name + ": the polytope is empty: nothing to draw");
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    bool nonzero = false;
    for (std::size_t k = 1; k < h.rows[i].size(); ++k) nonzero = nonzero || sgn(h.rows[i][k]) != 0;
    if (!nonzero) continue;  // 1 >= 0, cdd's row for the far side
    p.facets.push_back(h.rows[i]);
    p.equality.push_back(std::binary_search(h.linearity.begin(), h.linearity.end(), i));
  }
  return p;
}

bool on_facet(const std::vector<Rational>& f, const std::vector<Rational>& x) {
  Rational s = f[0];
  for (std::size_t k = 0; k < x.size(); ++k) s += f[k + 1] * x[k];
  return sgn(s) == 0;
}

// The vertices of facet f, in order around it (angles in the facet's plane).
std::vector<std::size_t> facet_cycle(const Polytope& p, const std::vector<Rational>& f) {
  std::vector<std::size_t> on;
  for (std::size_t i = 0; i < p.vertices.size(); ++i)
    if (on_facet(f, p.vertices[i])) on.push_back(i);
  if (on.size() < 3) return on;
  V3 c{0, 0, 0};
  for (std::size_t i : on) {
    const V3 x = v3(p.vertices[i]);
    c = {c[0] + x[0], c[1] + x[1], c[2] + x[2]};
  }
  const double n = static_cast<double>(on.size());
  c = {c[0] / n, c[1] / n, c[2] / n};
  const V3 normal = p.dim == 3 ? unit3({f[1].get_d(), f[2].get_d(), f[3].get_d()}) : V3{0, 0, 1};
  const V3 e1 = unit3(sub(v3(p.vertices[on[0]]), c));
  const V3 e2 = cross(normal, e1);
  auto angle = [&](std::size_t i) {
    const V3 d = sub(v3(p.vertices[i]), c);
    return std::atan2(dot(d, e2), dot(d, e1));
  };
  std::sort(on.begin(), on.end(),
            [&](std::size_t a, std::size_t b) { return angle(a) < angle(b); });
  return on;
}

class PolytopePicture {
 public:
  PolytopePicture(std::ostream& out, const Polytope& p, std::string title, double fs, double width,
                  double height, svg::Placer* placer)
      : w_(out, placer), p_(p), title_(std::move(title)), fs_(fs), width_(width), height_(height) {}
  void draw();

 private:
  Pt at(V3 x) const {
    return {centre_.x + scale_ * (dot(x, right_) - mid_.x),
            centre_.y - scale_ * (dot(x, up_) - mid_.y)};
  }
  void draw_axes();
  void draw_panel();

  Writer w_;
  const Polytope& p_;
  std::string title_;
  double fs_, width_, height_;
  V3 right_{1, 0, 0}, up_{0, 1, 0}, toward_{0, 0, 1};  // the view: screen x, y, and depth
  Pt mid_, centre_;
  double scale_ = 1;
  Pt lo_, hi_;  // the drawing's frame
};

void PolytopePicture::draw() {
  const std::vector<std::string> axes = p_.dim == 3 ? std::vector<std::string>{"x1", "x2", "x3"}
                                                    : std::vector<std::string>{"x1", "x2"};
  if (p_.dim == 3) {
    // Orthographic, seen from azimuth -55 degrees and elevation 25 (x3 up).
    const detail::View3 view = detail::standard_view();
    right_ = view.right;
    up_ = view.up;
    toward_ = view.toward;
  }
  lo_ = {16, 56};
  hi_ = {width_ - kPanelW - 12, height_ - 16};
  // Fit the vertices and the origin (where the axes start).
  Pt blo{0, 0}, bhi{0, 0};
  for (const auto& x : p_.vertices) {
    const V3 q = v3(x);
    const Pt s{dot(q, right_), dot(q, up_)};
    blo = {std::min(blo.x, s.x), std::min(blo.y, s.y)};
    bhi = {std::max(bhi.x, s.x), std::max(bhi.y, s.y)};
  }
  const double span = std::max({bhi.x - blo.x, bhi.y - blo.y, 1e-9});
  mid_ = 0.5 * (blo + bhi);
  scale_ = std::min((hi_.x - lo_.x - 140) / std::max(bhi.x - blo.x, 0.3 * span),
                    (hi_.y - lo_.y - 140) / std::max(bhi.y - blo.y, 0.3 * span));
  centre_ = 0.5 * (lo_ + hi_);
  open_svg(w_, width_, height_);
  w_.text("title", {}, title_);
  w_.text("desc", {}, "polycone plot: a polytope, its vertices and its facets");
  w_.leaf("rect", {{"width", num(width_)}, {"height", num(height_)}, {"fill", "#fff"}});
  svg::label(w_, {16, 34}, title_, 1.4 * fs_, "start", "bold", "#000", {{"class", "title"}});
  w_.leaf("rect", {{"class", "frame"},
                   {"x", num(lo_.x)},
                   {"y", num(lo_.y)},
                   {"width", num(hi_.x - lo_.x)},
                   {"height", num(hi_.y - lo_.y)},
                   {"fill", "none"},
                   {"stroke", "#bbb"}});
  draw_axes();
  w_.open("g", {{"class", "polytope"}, {"data-dim", std::to_string(p_.dim)}});
  // Facets: the hidden ones' edges dashed first, then the visible ones shaded, back to front.
  struct Face {
    std::size_t index;
    std::vector<std::size_t> cycle;
    double depth;
    double facing;  // > 0: seen from outside
  };
  std::vector<Face> faces;
  for (std::size_t i = 0; i < p_.facets.size(); ++i) {
    if (p_.equality[i]) continue;
    const auto& f = p_.facets[i];
    const std::vector<std::size_t> cyc = facet_cycle(p_, f);
    if (p_.dim == 3 && cyc.size() < 3) continue;
    if (p_.dim == 2 && cyc.size() < 2) continue;
    double depth = 0;
    for (std::size_t k : cyc) depth += dot(v3(p_.vertices[k]), toward_);
    depth /= static_cast<double>(cyc.size());
    // Outward normal: -a (the row reads b + a.x >= 0).
    const V3 out = p_.dim == 3 ? unit3({-f[1].get_d(), -f[2].get_d(), -f[3].get_d()}) : V3{0, 0, 0};
    faces.push_back({i, cyc, depth, dot(out, toward_)});
  }
  auto poly = [&](const std::vector<std::size_t>& cyc) {
    std::vector<Pt> pts;
    pts.reserve(cyc.size());
    for (std::size_t k : cyc) pts.push_back(at(v3(p_.vertices[k])));
    return pts;
  };
  if (p_.dim == 2) {
    // The polygon: the vertices in order around their centroid.
    std::vector<std::size_t> all(p_.vertices.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    Pt c{0, 0};
    for (std::size_t i : all) c = c + at(v3(p_.vertices[i]));
    c = (1.0 / static_cast<double>(all.size())) * c;
    std::sort(all.begin(), all.end(), [&](std::size_t a, std::size_t b) {
      const Pt pa = at(v3(p_.vertices[a])) - c, pb = at(v3(p_.vertices[b])) - c;
      return std::atan2(-pa.y, pa.x) < std::atan2(-pb.y, pb.x);
    });
    w_.leaf("path", {{"class", "face"},
                     {"d", svg::polyline_path(poly(all), all.size() >= 3)},
                     {"fill", "#c8d6ee"},
                     {"stroke", "#1f4e96"},
                     {"stroke-width", "2"}});
    for (const Face& f : faces) {
      const std::vector<Pt> e = poly(f.cycle);
      const Pt m = 0.5 * (e.front() + e.back());
      const Pt out = svg::unit(m - c);
      svg::label_beside(w_, m, out, 10, "f" + std::to_string(f.index + 1), fs_, "bold", "#9c2f1c",
                        lo_, hi_);
    }
  } else {
    std::sort(faces.begin(), faces.end(),
              [](const Face& a, const Face& b) { return a.depth < b.depth; });
    const V3 light = unit3({0.25, -0.6, 1});
    for (const Face& f : faces) {
      if (f.facing <= 1e-9) continue;
      const auto& r = p_.facets[f.index];
      const V3 out = unit3({-r[1].get_d(), -r[2].get_d(), -r[3].get_d()});
      const double shade = 0.55 + 0.45 * std::max(0.0, dot(out, light));
      const int g = static_cast<int>(std::lround(150 + 90 * shade));
      char fill[16];
      std::snprintf(fill, sizeof fill, "#%02x%02x%02x", std::min(g - 40, 255),
                    std::min(g - 20, 255), std::min(g, 255));
      w_.leaf("path", {{"class", "face"},
                       {"data-facet", std::to_string(f.index + 1)},
                       {"data-side", "front"},
                       {"d", svg::polyline_path(poly(f.cycle), true)},
                       {"fill", fill},
                       {"stroke", "#1f3050"},
                       {"stroke-width", "1.6"},
                       {"stroke-linejoin", "round"},
                       {"fill-opacity", "0.8"}});
    }
    // The hidden edges (on back facets only), dashed, seen through the faces.
    auto front_edge = [&](std::size_t a, std::size_t b) {
      for (const Face& f : faces) {
        if (f.facing <= 1e-9) continue;
        const std::size_t n = f.cycle.size();
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t c = f.cycle[k], d = f.cycle[(k + 1) % n];
          if ((c == a && d == b) || (c == b && d == a)) return true;
        }
      }
      return false;
    };
    std::vector<std::pair<std::size_t, std::size_t>> drawn;  // each hidden edge once
    for (const Face& f : faces) {
      if (f.facing > 1e-9) continue;
      const std::vector<Pt> pts = poly(f.cycle);
      for (std::size_t k = 0; k < f.cycle.size(); ++k) {
        const std::size_t next = (k + 1) % f.cycle.size();
        const std::pair<std::size_t, std::size_t> edge = std::minmax(f.cycle[k], f.cycle[next]);
        if (front_edge(f.cycle[k], f.cycle[next]) ||
            std::find(drawn.begin(), drawn.end(), edge) != drawn.end())
          continue;
        drawn.emplace_back(edge);
        Attrs a = {{"class", "hidden-edge"},
                   {"data-facet", std::to_string(f.index + 1)},
                   {"d", svg::polyline_path({pts[k], pts[next]}, false)}};
        for (auto& kv : svg::stroke_attrs({"#666", 1.1, "4 3"})) a.push_back(kv);
        w_.leaf("path", a);
      }
    }
    for (const Face& f : faces) {
      if (f.facing <= 1e-9) continue;
      Pt c{0, 0};
      for (const Pt& q : poly(f.cycle)) c = c + q;
      c = (1.0 / static_cast<double>(f.cycle.size())) * c;
      svg::label_near(w_, c, "f" + std::to_string(f.index + 1), fs_, "bold", "#9c2f1c", lo_, hi_);
    }
  }
  // The vertices, named v1, v2, .. as the panel lists them.
  Pt centroid{0, 0};
  for (const auto& x : p_.vertices) centroid = centroid + at(v3(x));
  centroid = (1.0 / static_cast<double>(p_.vertices.size())) * centroid;
  for (std::size_t i = 0; i < p_.vertices.size(); ++i) {
    const Pt q = at(v3(p_.vertices[i]));
    // Hidden: on no facet seen from outside.
    bool seen = p_.dim == 2;
    for (const Face& f : faces)
      if (f.facing > 1e-9 && std::find(f.cycle.begin(), f.cycle.end(), i) != f.cycle.end())
        seen = true;
    w_.open("g", {{"class", "vertex"},
                  {"data-v", point_text(p_.vertices[i])},
                  {"data-hidden", seen ? "false" : "true"}});
    if (seen)
      w_.leaf("circle", {{"cx", num(q.x)}, {"cy", num(q.y)}, {"r", "3.5"}, {"fill", "#000"}});
    else
      w_.leaf("circle", {{"cx", num(q.x)},
                         {"cy", num(q.y)},
                         {"r", "3"},
                         {"fill", "#fff"},
                         {"stroke", "#777"},
                         {"stroke-width", "1.2"}});
    Pt out = svg::unit(q - centroid);
    if (svg::norm(out) == 0) out = {0.7, -0.7};
    svg::label_beside(w_, q, out, 9, "v" + std::to_string(i + 1), fs_, "normal",
                      seen ? "#000" : "#777", lo_, hi_);
    w_.close();
  }
  w_.close();
  draw_panel();
  w_.finish();
}

// The axes: in R^2 the lines x1 = 0 and x2 = 0 where they cross the frame; in R^3 a small
// triad of x1, x2, x3 in the frame's corner, in the view's directions.
void PolytopePicture::draw_axes() {
  w_.open("g", {{"class", "axes"}});
  if (p_.dim == 2) {
    const Pt o = at({0, 0, 0});
    for (int k = 0; k < 2; ++k) {
      const Pt d = k == 0 ? Pt{1, 0} : Pt{0, -1};
      Pt a, b;
      if (!svg::clip_line(o, d, lo_ + Pt{10, 10}, hi_ - Pt{10, 10}, a, b)) continue;
      const bool forward = dot(b - a, d) > 0;
      const Pt tip = forward ? b : a, tail = forward ? a : b;
      svg::arrow(w_, tail, tip, {"#999", 1, ""}, false, 8);
      svg::label_beside(w_, tip, k == 0 ? Pt{-0.3, -1} : Pt{1, 0.3}, 8, k == 0 ? "x1" : "x2", fs_,
                        "normal", "#555", lo_, hi_);
    }
  } else {
    const Pt o = lo_ + Pt{60, hi_.y - lo_.y - 60};
    const char* names[] = {"x1", "x2", "x3"};
    for (int k = 0; k < 3; ++k) {
      V3 e{0, 0, 0};
      e[static_cast<std::size_t>(k)] = 1;
      const Pt d{dot(e, right_), -dot(e, up_)};
      if (svg::norm(d) < 0.05) continue;
      svg::arrow(w_, o, o + 42.0 * d, {"#555", 1.4, ""}, false, 8);
      svg::label_beside(w_, o + 42.0 * d, svg::unit(d), 5, names[k], fs_, "bold", "#555", lo_, hi_);
    }
  }
  w_.close();
}

void PolytopePicture::draw_panel() {
  const std::vector<std::string> axes = p_.dim == 3 ? std::vector<std::string>{"x1", "x2", "x3"}
                                                    : std::vector<std::string>{"x1", "x2"};
  const double x = width_ - kPanelW + 4, max_w = kPanelW - 20;
  double y = 76;
  w_.open("g", {{"class", "listing"}});
  auto line = [&](const std::string& s, const std::string& weight) {
    for (const std::string& l : svg::wrap(s, max_w, fs_)) {
      svg::label(w_, {x, y}, l, fs_, "start", weight);
      y += 1.3 * fs_;
    }
  };
  std::size_t n_faces = 0;
  for (std::size_t i = 0; i < p_.facets.size(); ++i) n_faces += !p_.equality[i];
  line(std::to_string(p_.vertices.size()) + " vertices", "bold");
  constexpr std::size_t kMax = 12;
  for (std::size_t i = 0; i < p_.vertices.size() && i < kMax; ++i)
    line("v" + std::to_string(i + 1) + " = " + point_text(p_.vertices[i]), "normal");
  if (p_.vertices.size() > kMax) line("...", "normal");
  y += 0.5 * fs_;
  line(std::to_string(n_faces) + (p_.dim == 3 ? " facets" : " edges"), "bold");
  std::size_t shown = 0;
  for (std::size_t i = 0; i < p_.facets.size(); ++i) {
    if (shown >= kMax) break;
    const std::string tag = p_.equality[i] ? "" : "f" + std::to_string(i + 1) + ": ";
    line(tag + facet_text(p_.facets[i], p_.equality[i], axes), "normal");
    ++shown;
  }
  if (p_.facets.size() > kMax) line("...", "normal");
  if (p_.dim == 3) {
    y += 0.5 * fs_;
    line("orthographic view; hidden edges dashed", "normal");
  }
  w_.close();
}

}  // namespace

void write_polytope_svg(std::ostream& out, const io::CddMatrix& m, const std::string& label,
                        const SvgOptions& options) {
  const Polytope p = polytope_of(m, label.empty() ? "polytope" : label);
  const double fs = std::max(12.0, options.font_size);
  const double width = std::isfinite(options.width) ? std::max(options.width, 640.0) : 640;
  double height = std::isfinite(options.height) ? std::max(options.height, 480.0) : 480;
  // Tall enough for the listing.
  const double rows = 4.0 + static_cast<double>(std::min<std::size_t>(p.vertices.size(), 13) +
                                                std::min<std::size_t>(p.facets.size(), 13));
  height = std::max(height, 76 + 1.3 * fs * rows + 30);
  const std::string file = std::filesystem::path(label).filename().string();
  const std::string title = !options.title.empty() ? options.title
                            : file.empty()         ? "a polytope of R^" + std::to_string(p.dim)
                                           : file + ": a polytope of R^" + std::to_string(p.dim);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg::Placer placer;
  placer.set_page(width, height);
  {
    std::ostringstream scratch;
    PolytopePicture(scratch, p, title, fs, width, height, &placer).draw();
  }
  placer.place();
  PolytopePicture(out, p, title, fs, width, height, &placer).draw();
}

}  // namespace polycone::picture
