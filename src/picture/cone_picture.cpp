// Pictures of a cone and its polar (the paper's Fig. 4): a wedge in R^2, plane sections
// in R^3 (polycone/picture/svg.hpp documents the choices).
#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <sstream>

#include "polycone/core/errors.hpp"
#include "polycone/picture/svg.hpp"
#include "svg_writer.hpp"

namespace polycone::picture {
namespace {

using svg::Attrs;
using svg::num;
using svg::Pt;
using svg::Stroke;
using svg::Writer;
using V3 = std::array<double, 3>;

const Stroke kConeEdge{"#1f4e96", 2.2, ""};
const Stroke kPolarEdge{"#9c2f1c", 2.2, "7 4"};
const Stroke kClipped{"#999", 1.2, "3 3"};
const char* const kConeFill = "#c8d6ee";
const char* const kPolarFill = "url(#polar-hatch)";

V3 scaled(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
V3 plus(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
double len3(const V3& a) { return std::sqrt(dot(a, a)); }
V3 unit3(const V3& a) {
  const double n = len3(a);
  return n > 0 ? scaled(a, 1 / n) : V3{0, 0, 0};
}
V3 to_v3(const Vector& v) {
  const std::vector<double> d = svg::direction(v);
  return {d[0], d[1], d[2]};
}

std::string tuple(const Vector& v) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i].get_str();
  return s + ")";
}

// The vectors of one panel and their names: the cone's rays and lines (vertices of the
// section) and its face rows and equalities (its edges).
struct Named {
  const Matrix* m;
  std::string prefix;
};
struct PanelData {
  std::string cone;  // "A" or "polar"
  std::string title;
  Named rays, lines, faces, eqs;
  Stroke edge;
  std::string fill;
};

void begin_svg(Writer& w, double width, double height, const std::string& title) {
  open_svg(w, width, height);
  w.text("title", {}, title);
  w.open("defs");
  svg::hatch_pattern(w, "polar-hatch", "#c98c80", -45);
  w.close();
  w.leaf("rect", {{"width", num(width)}, {"height", num(height)}, {"fill", "#fff"}});
}

// Lists "u1 = (1, 0, 2)" lines under a heading; returns the next baseline.
double list_vectors(Writer& w, double x, double y, double fs, const PanelData& p,
                    std::size_t max_lines) {
  std::size_t n = 0;
  const Named* groups[] = {&p.rays, &p.lines};
  for (const Named* g : groups)
    for (std::size_t i = 0; i < g->m->size(); ++i) {
      if (n++ >= max_lines) continue;
      const std::string kind = g == &p.rays ? "ray " : "line ";
      svg::label(w, {x, y}, kind + g->prefix + std::to_string(i + 1) + " = " + tuple((*g->m)[i]),
                 fs);
      y += 1.3 * fs;
    }
  if (n > max_lines) {
    svg::label(w, {x, y}, "... " + std::to_string(n) + " vectors in all", fs);
    y += 1.3 * fs;
  }
  return y;
}

// "u1, u2, u3" or "u1..u7".
std::string names(const Named& g) {
  const std::size_t n = g.m->size();
  if (n > 3) return g.prefix + "1.." + g.prefix + std::to_string(n);
  std::string s;
  for (std::size_t i = 0; i < n; ++i)
    s.append(i ? ", " : "").append(g.prefix + std::to_string(i + 1));
  return s;
}

// "span{u1, u2} + lin{l1}", "{0}" for no generators.
std::string span_name(const PanelData& p) {
  const bool k = !p.rays.m->empty(), l = !p.lines.m->empty();
  if (!k && !l) return "{0}";
  std::string s;
  if (k) s.append("span{").append(names(p.rays)).append("}");
  if (l) s.append(k ? " + " : "").append("lin{").append(names(p.lines)).append("}");
  return s;
}

// "A = span{u1, u2} = face{a1, a2}", with "e1.x = 0" for equalities (Theorem 1's pairing).
std::string heading(const PanelData& p) {
  std::string s = p.title + " = " + span_name(p) + " = ";
  if (p.faces.m->empty() && p.eqs.m->empty()) return s + "the whole space";
  if (!p.faces.m->empty()) s.append("face{").append(names(p.faces)).append("}");
  if (!p.eqs.m->empty())
    s.append(p.faces.m->empty() ? "" : ", ").append(names(p.eqs)).append(" · x = 0");
  return s;
}

// ---- R^2: the wedge and its polar around the origin, in one panel -------------------

void draw_plane(Writer& w, const PanelData& a, const PanelData& polar, double width, double height,
                double fs) {
  const double side = std::min(width - 340, height - 80);
  const Pt c{20 + side / 2, 60 + side / 2};
  const double r = 0.42 * side;
  w.open("g", {{"class", "axes"}});
  for (const auto& [d, name] : {std::pair{Pt{1, 0}, "x1"}, std::pair{Pt{0, -1}, "x2"}}) {
    Attrs l = {{"d", svg::polyline_path({c - (r + 30) * d, c + (r + 30) * d}, false)}};
    for (auto& kv : svg::stroke_attrs({"#aaa", 1, ""})) l.push_back(kv);
    w.leaf("path", l);
    svg::label(w, c + (r + 36) * d + Pt{0, 0.35 * fs}, name, fs, "middle", "normal", "#555");
  }
  w.close();
  auto panel = [&](const PanelData& p) {
    w.open("g", {{"class", "panel"}, {"data-cone", p.cone}});
    std::vector<Pt> rays, lines;
    for (const Vector& v : *p.rays.m) rays.push_back({svg::direction(v)[0], svg::direction(v)[1]});
    for (const Vector& v : *p.lines.m)
      lines.push_back({svg::direction(v)[0], svg::direction(v)[1]});
    Stroke thin = p.edge;
    thin.width = 1.2;
    svg::cone_sector(w, c, r, rays, lines, {{"fill", p.fill}, {"fill-opacity", "0.85"}}, thin);
    w.close();
  };
  panel(a);
  panel(polar);
  // The generators on top of both wedges, each labelled: u_j (A's rays) and a_i (A's face
  // vectors, which span A*: Theorem 1).
  auto arrows = [&](const PanelData& p, const Named& g, bool line, const std::string& cls) {
    for (std::size_t i = 0; i < g.m->size(); ++i) {
      const std::vector<double> d = svg::direction((*g.m)[i]);
      const Pt u = svg::unit({d[0], -d[1]});
      w.open("g", {{"class", cls}, {"data-v", to_string((*g.m)[i])}, {"data-cone", p.cone}});
      Stroke s = p.edge;
      s.dash = "";
      svg::arrow(w, line ? c - r * u : c, c + r * u, s, line, 12);
      svg::label_beside(w, c + r * u, u, 8, g.prefix + std::to_string(i + 1), fs * 1.1, "bold",
                        p.edge.color);
      if (line)
        svg::label_beside(w, c - r * u, -1.0 * u, 8, "-" + g.prefix + std::to_string(i + 1),
                          fs * 1.1, "bold", p.edge.color);
      w.close();
    }
  };
  arrows(a, a.rays, false, "ray");
  arrows(a, a.lines, true, "ray");
  arrows(polar, polar.rays, false, "face");
  arrows(polar, polar.lines, true, "face");
  w.leaf("circle", {{"cx", num(c.x)}, {"cy", num(c.y)}, {"r", "3"}, {"fill", "#000"}});
  double x = 20 + side + 30, y = 90;
  for (const PanelData* p : {&a, &polar}) {
    svg::label(w, {x, y}, heading(*p), fs * 1.08, "start", "bold", p->edge.color);
    y = list_vectors(w, x, y + 1.4 * fs, fs, *p, 8) + 0.8 * fs;
  }
  svg::label(w, {x, y}, "A: shaded, solid edges", fs);
  svg::label(w, {x, y + 1.3 * fs}, "A*: hatched, dashed edges", fs);
  svg::label(w, {x, y + 2.6 * fs}, "A* = span{a} = face{u} (Theorem 1)", fs);
}

// ---- R^3: a plane section of each cone ------------------------------------------------

struct Vert {
  double s, t;
  int edge;  // the constraint the edge from this vertex to the next lies on; -1: the square
};

// Sutherland-Hodgman on a convex polygon, keeping g.(s, t) <= h, tagging the new edge.
std::vector<Vert> clip(const std::vector<Vert>& poly, double gs, double gt, double h, int tag) {
  std::vector<Vert> out;
  const double eps = 1e-9 * (1 + std::abs(h) + std::hypot(gs, gt));
  auto val = [&](const Vert& v) { return gs * v.s + gt * v.t - h; };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vert& p = poly[i];
    const Vert& q = poly[(i + 1) % poly.size()];
    const double vp = val(p), vq = val(q);
    const bool in_p = vp <= eps, in_q = vq <= eps;
    auto cut = [&](int edge) {
      const double k = vp / (vp - vq);
      return Vert{p.s + k * (q.s - p.s), p.t + k * (q.t - p.t), edge};
    };
    if (in_p) out.push_back(p);
    if (in_p && !in_q) out.push_back(cut(tag));
    if (!in_p && in_q) out.push_back(cut(p.edge));
  }
  return out;
}

void draw_section(Writer& w, const PanelData& p, Pt lo, Pt hi, double fs) {
  w.open("g", {{"class", "panel"}, {"data-cone", p.cone}});
  const Pt mid = 0.5 * (lo + hi);
  svg::label(w, {mid.x, lo.y + 1.2 * fs}, p.title, fs * 1.25, "middle", "bold", p.edge.color);
  const Matrix& rays = *p.rays.m;
  const Matrix& lines = *p.lines.m;
  if (rays.empty() && lines.empty()) {
    w.leaf("circle", {{"cx", num(mid.x)}, {"cy", num(mid.y)}, {"r", "4"}, {"fill", "#000"}});
    svg::label(w, mid + Pt{0, 2 * fs}, "{0}: the origin alone", fs, "middle");
    return w.close();
  }
  // w: inside the cone. Pointed: -sum of unit face rows, positive on every nonzero element,
  // so the section is a bounded polygon with the rays as vertices. With lines: the rays
  // made orthogonal to the lines (Gram-Schmidt), tilted toward the lines; a plane parallel
  // to the lines would show the whole plane, a tilted one shows the faces meeting at the
  // images of the lines.
  std::vector<V3> basis;
  for (const Vector& l : lines) {
    V3 v = to_v3(l);
    for (const V3& b : basis) v = plus(v, scaled(b, -dot(v, b)));
    if (len3(v) > 1e-12) basis.push_back(unit3(v));
  }
  V3 wv{0, 0, 0};
  if (lines.empty()) {
    for (const Vector& a : *p.faces.m) wv = plus(wv, scaled(unit3(to_v3(a)), -1));
  } else {
    for (const Vector& r : rays) {
      V3 v = to_v3(r);
      for (const V3& b : basis) v = plus(v, scaled(b, -dot(v, b)));
      wv = plus(wv, unit3(v));
    }
    wv = unit3(wv);
    for (const V3& b : basis) wv = plus(wv, scaled(b, 0.6));
  }
  if (len3(wv) < 1e-12) wv = lines.empty() ? V3{0, 0, 1} : unit3(to_v3(lines[0]));
  wv = unit3(wv);
  const V3 axis = std::abs(wv[2]) < 0.9 ? V3{0, 0, 1} : V3{1, 0, 0};
  const V3 e1 = unit3(cross(axis, wv)), e2 = cross(wv, e1);
  // Images of the rays (and of lines not parallel to the plane) on w . x = 1.
  struct Mark {
    double s, t;
    std::string name, v;
  };
  std::vector<Mark> marks;
  double extent = 0;
  auto image = [&](const Vector& x, const std::string& name, bool line) {
    V3 v = to_v3(x);
    double h = dot(wv, v);
    if (line && h < 0) v = scaled(v, -1), h = -h;
    if (h <= 1e-12) return;
    v = scaled(v, 1 / h);
    marks.push_back({dot(v, e1), dot(v, e2), (line ? "±" : "") + name, to_string(x)});
    extent = std::max({extent, std::abs(marks.back().s), std::abs(marks.back().t)});
  };
  for (std::size_t i = 0; i < rays.size(); ++i)
    image(rays[i], p.rays.prefix + std::to_string(i + 1), false);
  for (std::size_t i = 0; i < lines.size(); ++i)
    image(lines[i], p.lines.prefix + std::to_string(i + 1), true);
  const bool bounded = lines.empty();
  const double big = std::max(extent, 0.5) * (bounded ? 1.5 : 2.0);
  std::vector<Vert> poly = {{-big, -big, -1}, {big, -big, -1}, {big, big, -1}, {-big, big, -1}};
  const std::size_t nf = p.faces.m->size();
  auto constrain = [&](const Vector& a, int tag, double sign) {
    const V3 g = scaled(to_v3(a), sign);
    // g . (w + s e1 + t e2) <= 0, with w . x = 1 at the point w itself (|w| = 1).
    poly = clip(poly, dot(g, e1), dot(g, e2), -dot(g, wv), tag);
  };
  for (std::size_t i = 0; i < nf && !poly.empty(); ++i)
    constrain((*p.faces.m)[i], static_cast<int>(i), 1);
  for (std::size_t j = 0; j < p.eqs.m->size() && !poly.empty(); ++j) {
    constrain((*p.eqs.m)[j], static_cast<int>(nf + j), 1);
    constrain((*p.eqs.m)[j], static_cast<int>(nf + j), -1);
  }
  // Fit the section and the marks into the panel, centred.
  Pt blo{1e300, 1e300}, bhi{-1e300, -1e300};
  auto widen = [&](double s, double t) {
    blo = {std::min(blo.x, s), std::min(blo.y, t)};
    bhi = {std::max(bhi.x, s), std::max(bhi.y, t)};
  };
  for (const Vert& v : poly) widen(v.s, v.t);
  for (const Mark& m : marks) widen(m.s, m.t);
  // The axes: where the positive x_i axis pierces the plane w . x = 1 (w_i > 0), when that
  // is near the section; the caption names the axes that do not.
  struct Axis {
    double s, t;
    std::string name;
  };
  std::vector<Axis> axes;
  std::string unseen;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string name = "x" + std::to_string(i + 1);
    V3 e{0, 0, 0};
    e[i] = 1;
    if (wv[i] > 1e-9) {
      const V3 q = scaled(e, 1 / wv[i]);
      const double s = dot(q, e1), t = dot(q, e2);
      if (std::max(std::abs(s), std::abs(t)) <= 1.3 * std::max(extent, 0.5)) {
        axes.push_back({s, t, name});
        widen(s, t);
        continue;
      }
    }
    unseen.append(unseen.empty() ? "" : ", ").append(name);
  }
  if (blo.x > bhi.x) widen(0, 0);
  const double span = std::max({bhi.x - blo.x, bhi.y - blo.y, 1e-9});
  const double bw = std::max(bhi.x - blo.x, 0.3 * span), bh = std::max(bhi.y - blo.y, 0.3 * span);
  // Between the panel's title and its caption, with room for the labels around.
  const double top = lo.y + 2 * fs, bottom = hi.y - 2.9 * fs;
  const double scale = std::min((hi.x - lo.x - 120) / bw, (bottom - top - 80) / bh);
  const Pt centre{mid.x, 0.5 * (top + bottom)};
  const Pt bc = 0.5 * (blo + bhi);
  auto at = [&](double s, double t) {
    return centre + Pt{scale * (s - bc.x), -scale * (t - bc.y)};
  };
  std::vector<Pt> pts;
  Pt mean{0, 0};
  for (const Vert& v : poly) pts.push_back(at(v.s, v.t)), mean = mean + at(v.s, v.t);
  if (!pts.empty()) mean = (1.0 / static_cast<double>(pts.size())) * mean;
  if (pts.size() >= 2) {
    w.leaf("path", {{"d", svg::polyline_path(pts, true)}, {"fill", p.fill}, {"stroke", "none"}});
    std::vector<int> labelled;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Pt a = pts[i], b = pts[(i + 1) % pts.size()];
      if (svg::norm(b - a) < 0.5) continue;
      const int e = poly[i].edge;
      Attrs path = {{"d", svg::polyline_path({a, b}, false)}};
      for (auto& kv : svg::stroke_attrs(e < 0 ? kClipped : p.edge)) path.push_back(kv);
      if (e < 0) {
        w.leaf("path", path);
        continue;
      }
      const bool eq = static_cast<std::size_t>(e) >= nf;
      const Named& g = eq ? p.eqs : p.faces;
      const std::size_t k = eq ? static_cast<std::size_t>(e) - nf : static_cast<std::size_t>(e);
      // A section that lies in an equality's plane is flat: its "edges" there are the
      // section itself, and the listing below names the equalities.
      if (eq || std::find(labelled.begin(), labelled.end(), e) != labelled.end()) {
        w.leaf("path", path);
        continue;
      }
      labelled.push_back(e);
      w.open("g", {{"class", "face"}, {"data-v", to_string((*g.m)[k])}});
      w.leaf("path", path);
      Pt out = svg::unit(0.5 * (a + b) - mean);
      if (svg::norm(out) == 0) out = svg::unit(Pt{-(b - a).y, (b - a).x});
      svg::label_beside(w, 0.5 * (a + b), out, 10, g.prefix + std::to_string(k + 1), fs, "bold",
                        p.edge.color, lo, hi);
      w.close();
    }
  }
  for (const Mark& m : marks) {
    const Pt q = at(m.s, m.t);
    w.open("g", {{"class", "ray"}, {"data-v", m.v}});
    w.leaf("circle", {{"cx", num(q.x)}, {"cy", num(q.y)}, {"r", "4"}, {"fill", "#000"}});
    Pt out = svg::unit(q - mean);
    if (svg::norm(out) == 0) out = {0.7, -0.7};
    svg::label_beside(w, q, out, 10, m.name, fs, "bold", "#000", lo, hi);
    w.close();
  }
  w.open("g", {{"class", "axes"}});
  for (const Axis& x : axes) {
    const Pt q = at(x.s, x.t);
    for (const Pt d : {Pt{6, 0}, Pt{0, 6}}) {
      Attrs l = {{"d", svg::polyline_path({q - d, q + d}, false)}};
      for (auto& kv : svg::stroke_attrs({"#777", 1.4, ""})) l.push_back(kv);
      w.leaf("path", l);
    }
    Pt out = svg::unit(q - mean);
    if (svg::norm(out) == 0) out = {0.7, -0.7};
    svg::label_beside(w, q, out, 8, "+" + x.name, fs, "normal", "#555", lo, hi);
  }
  w.close();
  const std::string where = "cut by w·x = 1, w ≈ (" + num(wv[0]) + ", " + num(wv[1]) + ", " +
                            num(wv[2]) + ")" + (bounded ? "" : "; unbounded, clipped");
  if (!axes.empty() || !unseen.empty())
    svg::label(w, {mid.x, hi.y - 1.9 * fs},
               "+ marks an axis x_i piercing the plane" +
                   (unseen.empty() ? std::string() : " (" + unseen + " off the picture)"),
               fs * 0.9, "middle", "normal", "#333");
  svg::label(w, {mid.x, hi.y - 0.6 * fs}, where, fs * 0.9, "middle", "normal", "#333");
  w.leaf("rect", {{"x", num(lo.x)},
                  {"y", num(lo.y)},
                  {"width", num(hi.x - lo.x)},
                  {"height", num(hi.y - lo.y)},
                  {"fill", "none"},
                  {"stroke", "#bbb"}});
  w.close();
}

void draw_cone(std::ostream& out, svg::Placer* placer, std::size_t d, const PanelData& a,
               const PanelData& polar, const std::string& title, double width, double height,
               double fs) {
  Writer w(out, placer);
  begin_svg(w, width, height, title);
  svg::label(w, {16, 34}, title, 1.4 * fs, "start", "bold");
  if (d == 2) {
    draw_plane(w, a, polar, width, height, fs);
  } else {
    const double list_h = 9 * 1.3 * fs;
    const double pw = (width - 48) / 2, top = 52, bottom = height - list_h - 12;
    draw_section(w, a, {16, top}, {16 + pw, bottom}, fs);
    draw_section(w, polar, {32 + pw, top}, {32 + 2 * pw, bottom}, fs);
    double y = bottom + 1.6 * fs;
    for (const PanelData* p : {&a, &polar}) {
      const double x = p == &a ? 20 : 36 + pw;
      svg::label(w, {x, y}, heading(*p), fs, "start", "bold", p->edge.color);
      list_vectors(w, x, y + 1.35 * fs, fs, *p, 6);
    }
  }
  w.finish();
}

}  // namespace

void write_cone_svg(std::ostream& out, const Cone& cone, const std::string& label,
                    const SvgOptions& options) {
  const std::size_t d = cone.ambient_dim();
  if (d != 2 && d != 3)
    throw InputError("plot draws cones of R^2 and R^3; this cone lives in R^" + std::to_string(d));
  const double fs = std::max(12.0, options.font_size);
  // At least 640 x 480, the room the two panels and the lists need (NaN also gives that).
  const double width = std::isfinite(options.width) ? std::max(options.width, 640.0) : 640;
  const double height = std::isfinite(options.height) ? std::max(options.height, 480.0) : 480;
  const SpanForm& span = cone.span();
  const FaceForm& face = cone.face();
  // A* = span{a} + lin{e} = face{u} with equalities l (Theorem 1): the same vectors.
  const PanelData a{"A",
                    "A",
                    {&span.rays, "u"},
                    {&span.lines, "l"},
                    {&face.inequalities, "a"},
                    {&face.equalities, "e"},
                    kConeEdge,
                    kConeFill};
  const PanelData polar{"polar",
                        "A*",
                        {&face.inequalities, "a"},
                        {&face.equalities, "e"},
                        {&span.rays, "u"},
                        {&span.lines, "l"},
                        kPolarEdge,
                        kPolarFill};
  const std::string title = !options.title.empty() ? options.title
                            : label.empty() ? "a cone of R^" + std::to_string(d) + " and its polar"
                                            : label + ": a cone and its polar";
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  // Twice: the first pass notes the ink and the labels asked for, the second writes the
  // labels where the placer put them.
  svg::Placer placer;
  placer.set_page(width, height);
  {
    std::ostringstream scratch;
    draw_cone(scratch, &placer, d, a, polar, title, width, height, fs);
  }
  placer.place();
  draw_cone(out, &placer, d, a, polar, title, width, height, fs);
}

}  // namespace polycone::picture
