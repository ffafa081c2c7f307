// The picture of a planar scene and its analysis (polycone/io/svg.hpp documents the
// structure). Exact where it is cheap and matters (the part's centroid, the cone of
// forces through it), doubles for drawing.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <ostream>

#include "polycone/errors.hpp"
#include "polycone/io/report.hpp"
#include "polycone/io/svg.hpp"
#include "svg_writer.hpp"

namespace polycone {
namespace {

using svg::Attrs;
using svg::num;
using svg::Pt;
using svg::Stroke;
using svg::Writer;
using QPoint = std::array<Rational, 2>;

constexpr double kPi = std::numbers::pi;
// Styles told apart in grey scale: motion is heavy and solid, force dashed and hatched,
// normals thin and black, friction dotted and light.
const char* const kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";
const Stroke kBodyEdge{"#222", 1.6, ""};
const Stroke kMotion{"#1f4e96", 3.0, ""};
const Stroke kMotionThin{"#1f4e96", 1.0, ""};
const Stroke kForce{"#9c2f1c", 2.0, "7 4"};
const Stroke kForceSolid{"#9c2f1c", 2.2, ""};
const Stroke kNormal{"#000", 1.8, ""};
const Stroke kNormalAny{"#000", 1.8, "4 3"};
const Stroke kFriction{"#666", 1.2, "2 3"};
const char* const kBodyFill = "#e4e4e4";
const char* const kMotionFill = "#c8d6ee";
// Pixel sizes of the glyphs, independent of the scene's scale.
constexpr double kNormalLen = 42, kMoveLen = 104, kWedgeR = 66, kCoupleR = 84;
constexpr double kSideW = 318, kMargin = 70;

Rational qcross(const QPoint& o, const QPoint& a, const QPoint& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Andrew's monotone chain, exact; collinear points dropped.
std::vector<QPoint> convex_hull(std::vector<QPoint> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<QPoint> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && sgn(qcross(h[k - 2], h[k - 1], p[i])) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && sgn(qcross(h[k - 2], h[k - 1], p[i])) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// The area centroid of a polygon; the mean of its vertices when its area is 0.
QPoint centroid(const std::vector<QPoint>& poly) {
  if (poly.empty()) return {Rational(0), Rational(0)};
  Rational area2 = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const QPoint& a = poly[i];
    const QPoint& b = poly[(i + 1) % poly.size()];
    const Rational c = a[0] * b[1] - b[0] * a[1];
    area2 += c;
    cx += (a[0] + b[0]) * c;
    cy += (a[1] + b[1]) * c;
  }
  if (sgn(area2) != 0) return {cx / (3 * area2), cy / (3 * area2)};
  Rational sx = 0, sy = 0;
  for (const QPoint& p : poly) sx += p[0], sy += p[1];
  return {sx / Rational(poly.size()), sy / Rational(poly.size())};
}

std::string vec_attr(const Vector& v) { return to_string(v); }

// {f | (f, c x f) in F}: the forces through c that the contacts balance. A face row
// (a_f, a_m) of F becomes a_f . f + a_m (c_x f_y - c_y f_x) <= 0.
Cone forces_through(const Cone& f, const QPoint& c) {
  auto restrict = [&](const Matrix& rows) {
    Matrix out;
    for (const Vector& a : rows) {
      const Rational gx = Rational(a[0]) - Rational(a[2]) * c[1];
      const Rational gy = Rational(a[1]) + Rational(a[2]) * c[0];
      Vector g = primitive_integer_vector({gx, gy});
      if (g[0] != 0 || g[1] != 0) out.push_back(std::move(g));
    }
    return out;
  };
  FaceForm face{2, restrict(f.face().inequalities), restrict(f.face().equalities)};
  return Cone::from_face(std::move(face));
}

struct Twist {
  Vector dq;
  bool line = false;
  std::vector<std::size_t> pieces;
};

class ScenePicture {
 public:
  ScenePicture(std::ostream& out, const Scene& scene, const Analysis& a, const SvgOptions& o)
      : w_(out), scene_(scene), a_(a), fs_(std::max(12.0, o.font_size)), width_(o.width),
        height_(o.height), title_(o.title) {}
  void draw();

 private:
  Pt px(double x, double y) const { return {s_ * x + tx_, -s_ * y + ty_}; }
  Pt px(const QPoint& p) const { return px(p[0].get_d(), p[1].get_d()); }
  // A scene direction as a unit vector in pixels (y flipped).
  static Pt dir(double dx, double dy) { return svg::unit({dx, -dy}); }
  bool inside(Pt p, double inset) const {
    return p.x >= lo_.x + inset && p.x <= hi_.x - inset && p.y >= lo_.y + inset &&
           p.y <= hi_.y - inset;
  }
  void collect();
  void fit();
  void label(Pt at, const std::string& s, double size, const std::string& anchor = "start",
             const std::string& weight = "normal", const std::string& color = "#000");
  void draw_part();
  void draw_friction();
  void draw_forces();
  void draw_couple(const Vector& p, bool line);
  void draw_translations();
  void draw_twists();
  void draw_contacts();
  void draw_side_panel();
  void draw_legend(double x, double y);
  double text_lines(double x, double y, const std::string& s, double max_w);

  Writer w_;
  const Scene& scene_;
  const Analysis& a_;
  double fs_, width_, height_;
  std::string title_;
  std::vector<QPoint> part_;
  std::string part_source_ = "none";
  QPoint centroid_;
  std::vector<Vector> moves_, move_lines_;
  std::vector<Twist> twists_;
  // Frame: scene to pixels, and the scene panel [lo_, hi_] in pixels.
  double s_ = 1, tx_ = 0, ty_ = 0;
  Pt lo_, hi_;
  std::vector<std::string> notes_;  // things pinned or left off, written in the panel
};

void ScenePicture::collect() {
  for (const auto& v : scene_.outline)
    if (v.size() == 2) part_.push_back({v[0], v[1]});
  if (!part_.empty()) {
    part_source_ = "outline";
  } else if (!scene_.contacts.empty()) {
    std::vector<QPoint> pts;
    for (const Contact& c : scene_.contacts) pts.push_back({c.point[0], c.point[1]});
    part_ = convex_hull(pts);
    part_source_ = "hull";
  }
  centroid_ = centroid(part_);
  // Translational directions, each drawn once however many pieces hold it.
  auto add_unique = [](std::vector<Vector>& list, Vector v) {
    if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(std::move(v));
  };
  for (const Cone& piece : a_.translational.pieces()) {
    for (const Vector& r : piece.span().rays) add_unique(moves_, r);
    for (const Vector& l : piece.span().lines) add_unique(move_lines_, l);
  }
  // Rotating extreme rays of the pieces of A; the same twist in two pieces is drawn once.
  for (std::size_t k = 0; k < a_.displacement_set.pieces.size(); ++k) {
    const SpanForm& span = a_.displacement_set.pieces[k].cone.span();
    auto add = [&](const Vector& dq, bool line) {
      if (dq.size() != 3 || dq[2] == 0) return;
      for (Twist& t : twists_)
        if (t.dq == dq && t.line == line) return t.pieces.push_back(k);
      twists_.push_back({dq, line, {k}});
    };
    for (const Vector& r : span.rays) add(r, false);
    for (const Vector& l : span.lines) add(l, true);
  }
}

QPoint centre_of(const Vector& dq) {
  // Velocity of p is (dx - dth p_y, dy + dth p_x): zero at p = (-dy/dth, dx/dth).
  return {Rational(-dq[1], dq[2]), Rational(dq[0], dq[2])};
}

void ScenePicture::fit() {
  std::vector<Pt> core;
  for (const QPoint& p : part_) core.push_back({p[0].get_d(), p[1].get_d()});
  for (const Contact& c : scene_.contacts) core.push_back({c.point[0].get_d(), c.point[1].get_d()});
  core.push_back({centroid_[0].get_d(), centroid_[1].get_d()});
  Pt lo = core[0], hi = core[0];
  for (const Pt& p : core) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  double size = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(size > 0)) size = 2;  // one point or none: a window of 2 units around it
  const Pt mid = 0.5 * (lo + hi);
  // Instantaneous centres and lines of action near the part widen the view; far ones
  // would shrink the part to a dot, so they are pinned to the border instead.
  auto near = [&](Pt p) { return svg::norm(p - mid) <= 2.5 * size; };
  for (const Twist& t : twists_) {
    const QPoint c = centre_of(t.dq);
    const Pt p{c[0].get_d(), c[1].get_d()};
    if (near(p)) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)},
                 hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double bw = std::max(hi.x - lo.x, 0.4 * size), bh = std::max(hi.y - lo.y, 0.4 * size);
  lo_ = {16, 56};
  hi_ = {std::max(width_ - kSideW - 16, 200.0), std::max(height_ - 16, 200.0)};
  const double aw = std::max(hi_.x - lo_.x - 2 * kMargin, 40.0);
  const double ah = std::max(hi_.y - lo_.y - 2 * kMargin, 40.0);
  s_ = std::min(aw / bw, ah / bh);
  const Pt c = 0.5 * (lo + hi), pc = 0.5 * (lo_ + hi_);
  tx_ = pc.x - s_ * c.x;
  ty_ = pc.y + s_ * c.y;
}

void ScenePicture::label(Pt at, const std::string& s, double size, const std::string& anchor,
                         const std::string& weight, const std::string& color) {
  w_.text("text", {{"x", num(at.x)}, {"y", num(at.y)}, {"font-size", num(size)},
                   {"font-family", kFont}, {"font-weight", weight}, {"text-anchor", anchor},
                   {"fill", color}},
          s);
}

void ScenePicture::draw_part() {
  w_.open("g", {{"class", "part"}, {"data-source", part_source_}});
  std::vector<Pt> pts;
  for (const QPoint& p : part_) pts.push_back(px(p));
  if (pts.size() >= 2) {
    Attrs attrs = {{"d", svg::polyline_path(pts, pts.size() >= 3)}};
    for (auto& kv : svg::stroke_attrs(kBodyEdge)) attrs.push_back(kv);
    if (pts.size() >= 3) attrs[1] = {"fill", kBodyFill};
    w_.leaf("path", attrs);
  }
  w_.close();
}

void ScenePicture::draw_friction() {
  for (const Contact& c : scene_.contacts) {
    if (!c.friction || sgn(*c.friction) <= 0) continue;
    w_.open("g", {{"class", "friction-cone"}, {"data-mu", c.friction->get_str()}});
    const Pt p = px(c.point[0].get_d(), c.point[1].get_d());
    for (const auto& n : c.normals) {
      std::vector<Pt> edges;  // the forces the contact exerts on the body: -(n +- mu t)
      for (const auto& e : friction_edges(Space::planar, n, *c.friction, 2))
        edges.push_back({-e[0].get_d(), -e[1].get_d()});
      svg::cone_sector(w_, p, 38, edges, {}, {{"fill", "#eeeeee"}}, kFriction);
    }
    w_.close();
  }
}

void ScenePicture::draw_couple(const Vector& p, bool line) {
  const Pt c = px(centroid_);
  const double sense = p[2] > 0 ? 1 : -1;
  svg::arc_arrow(w_, c, kCoupleR, 0.55 * kPi, 0.55 * kPi + sense * 0.9 * kPi, kForceSolid, line);
  label(c + Pt{-kCoupleR - 6, -kCoupleR * 0.45}, line ? "±m" : (sense > 0 ? "+m" : "−m"),
        fs_, "end", "normal", kForce.color);
}

void ScenePicture::draw_forces() {
  w_.open("g", {{"class", "force-set"}});
  const Cone fc = forces_through(a_.force_set, centroid_);
  if (!fc.span().rays.empty() || !fc.span().lines.empty()) {
    std::vector<Pt> rays, lines;
    for (const Vector& r : fc.span().rays) rays.push_back({svg::direction(r)[0], svg::direction(r)[1]});
    for (const Vector& l : fc.span().lines) lines.push_back({svg::direction(l)[0], svg::direction(l)[1]});
    w_.open("g", {{"class", "force-wedge"}});
    Stroke edge = kForce;
    edge.width = 1.4;
    svg::cone_sector(w_, px(centroid_), kWedgeR, rays, lines, {{"fill", "url(#force-hatch)"}},
                     edge);
    w_.close();
  }
  const std::vector<std::string> axes = {"fx", "fy", "m"};
  auto generator = [&](const Vector& p, bool line) {
    Attrs attrs = {{"class", line ? "force-line" : "force-ray"}, {"data-wrench", vec_attr(p)}};
    const std::vector<double> v = svg::direction(p);
    const Pt f{v[0], v[1]};
    if (svg::norm(f) == 0) {
      attrs.emplace_back("data-couple", "true");
      w_.open("g", attrs);
      draw_couple(p, line);
      return w_.close();
    }
    // The line of action {x | x cross f = m}: its point nearest the centroid, and on.
    const double ff = svg::dot(f, f);
    const Pt p0 = (v[2] / ff) * Pt{f.y, -f.x};
    const Pt c{centroid_[0].get_d(), centroid_[1].get_d()};
    const Pt q = p0 + (svg::dot(c - p0, f) / ff) * f;
    Pt a, b;
    const bool shown = svg::clip_line(px(q.x, q.y), dir(f.x, f.y), lo_, hi_, a, b);
    if (!shown) attrs.emplace_back("data-offscreen", "true");
    w_.open("g", attrs);
    if (shown) {
      Attrs path = {{"d", svg::polyline_path({a, b}, false)}};
      for (auto& kv : svg::stroke_attrs(kForce)) path.push_back(kv);
      w_.leaf("path", path);
      Pt mid = px(q.x, q.y);
      if (!inside(mid, 30)) mid = 0.5 * (a + b);
      const Pt d = dir(f.x, f.y);
      svg::arrow(w_, mid - 30.0 * d, mid + 30.0 * d, kForceSolid, line, 11);
      const Pt n{-d.y, d.x};
      label(mid + 36.0 * d + 12.0 * n, (line ? "±(" : "+(") + linear_form(p, axes) + ")",
            fs_ * 0.9, "middle", "normal", kForce.color);
    } else {
      notes_.push_back("line of action of the force " + linear_form(p, axes) +
                       " lies off the picture");
    }
    w_.close();
  };
  for (const Vector& r : a_.force_set.span().rays) generator(r, false);
  for (const Vector& l : a_.force_set.span().lines) generator(l, true);
  w_.close();
}

void ScenePicture::draw_translations() {
  const Pt c = px(centroid_);
  for (const Cone& piece : a_.translational.pieces()) {
    std::vector<Pt> rays, lines;
    for (const Vector& r : piece.span().rays) rays.push_back({svg::direction(r)[0], svg::direction(r)[1]});
    for (const Vector& l : piece.span().lines) lines.push_back({svg::direction(l)[0], svg::direction(l)[1]});
    w_.open("g", {{"class", "translation-cone"}});
    svg::cone_sector(w_, c, kWedgeR + 6, rays, lines, {{"fill", kMotionFill}}, kMotionThin);
    w_.close();
  }
  const std::vector<std::string> axes = {"dx", "dy", "dθ"};
  auto draw = [&](const Vector& t, bool line) {
    const Vector dq = {t[0], t[1], 0};
    w_.open("g", {{"class", line ? "displacement-line" : "displacement-ray"},
                  {"data-kind", "translation"},
                  {"data-dq", vec_attr(dq)}});
    const std::vector<double> v = svg::direction(t);
    const Pt d = dir(v[0], v[1]);
    svg::arrow(w_, line ? c - kMoveLen * d : c, c + kMoveLen * d, kMotion, line, 13);
    const Pt at = c + (kMoveLen + 10) * d + Pt{0, 0.35 * fs_};
    const std::string anchor = d.x > 0.3 ? "start" : d.x < -0.3 ? "end" : "middle";
    label(at + Pt{0, d.y > 0.3 ? 0.6 * fs_ : d.y < -0.3 ? -0.4 * fs_ : 0},
          (line ? "±(" : "+(") + linear_form(dq, axes) + ")", fs_, anchor, "bold", kMotion.color);
    w_.close();
  };
  for (const Vector& t : moves_) draw(t, false);
  for (const Vector& t : move_lines_) draw(t, true);
}

void ScenePicture::draw_twists() {
  const std::vector<std::string> axes = {"dx", "dy", "dθ"};
  std::vector<Pt> used;  // centres drawn so far: a second arc at one centre goes outside
  for (const Twist& t : twists_) {
    const QPoint qc = centre_of(t.dq);
    Pt c = px(qc);
    Attrs attrs = {{"class", t.line ? "displacement-line" : "displacement-ray"},
                   {"data-kind", "rotation"},
                   {"data-dq", vec_attr(t.dq)},
                   {"data-cx", qc[0].get_str()},
                   {"data-cy", qc[1].get_str()}};
    std::string pieces;
    for (std::size_t k : t.pieces) pieces += (pieces.empty() ? "" : " ") + std::to_string(k + 1);
    attrs.emplace_back("data-piece", pieces);
    const bool far = !inside(c, 24);
    if (far) {
      // Pinned where the segment from the centroid toward the centre leaves the panel.
      attrs.emplace_back("data-offscreen", "true");
      const Pt from = px(centroid_);
      Pt a, b;
      const Pt lo = lo_ + Pt{24, 24}, hi = hi_ - Pt{24, 24};
      if (svg::clip_line(from, c - from, lo, hi, a, b))
        c = svg::dot(b - from, c - from) > 0 ? b : a;
      else
        c = from;
    }
    w_.open("g", attrs);
    int k = 0;
    for (const Pt& u : used) k += svg::norm(u - c) < 3;
    used.push_back(c);
    const double r = 16 + 8 * k;
    const double sense = t.dq[2] > 0 ? 1 : -1;
    svg::arc_arrow(w_, c, r, 0.3 * kPi, 0.3 * kPi + sense * 1.45 * kPi, kMotion, t.line, 10);
    if (k == 0) {
      w_.leaf("circle", {{"cx", num(c.x)}, {"cy", num(c.y)}, {"r", "4.5"}, {"fill", "#fff"},
                         {"stroke", kMotion.color}, {"stroke-width", "2"}});
      w_.leaf("circle", {{"cx", num(c.x)}, {"cy", num(c.y)}, {"r", "1.6"},
                         {"fill", kMotion.color}});
    }
    std::string text = (t.line ? "±(" : "+(") + linear_form(t.dq, axes) + ")";
    if (a_.displacement_set.pieces.size() > 1) text = "A" + pieces + " " + text;
    if (far)
      text += " about (" + num(qc[0].get_d()) + ", " + num(qc[1].get_d()) + ")";
    const bool left = c.x > 0.5 * (lo_.x + hi_.x);
    label(c + Pt{left ? -(r + 6) : r + 6, -(r + 2) + fs_ * 0.0}, text, fs_ * 0.9,
          left ? "end" : "start", "normal", kMotion.color);
    w_.close();
  }
}

void ScenePicture::draw_contacts() {
  for (std::size_t i = 0; i < scene_.contacts.size(); ++i) {
    const Contact& ct = scene_.contacts[i];
    const std::string kind =
        ct.normals.size() == 1 ? "single" : ct.combine == Combine::all ? "all" : "any";
    const std::string name = ct.name.empty() ? "C" + std::to_string(i + 1) : ct.name;
    w_.open("g", {{"class", "contact"},
                  {"id", "contact-" + std::to_string(i)},
                  {"data-name", name},
                  {"data-kind", kind},
                  {"data-x", ct.point[0].get_str()},
                  {"data-y", ct.point[1].get_str()}});
    const Pt p = px(ct.point[0].get_d(), ct.point[1].get_d());
    Pt mean{0, 0};
    for (const auto& n : ct.normals) {
      const Pt d = dir(n[0].get_d(), n[1].get_d());
      mean = mean + d;
      w_.open("g", {{"class", "normal"}, {"data-n", n[0].get_str() + " " + n[1].get_str()}});
      svg::arrow(w_, p, p + kNormalLen * d, kind == "any" ? kNormalAny : kNormal, false, 9);
      w_.close();
    }
    if (kind == "single") {
      w_.leaf("circle", {{"class", "contact-marker"}, {"cx", num(p.x)}, {"cy", num(p.y)},
                         {"r", "5.5"}, {"fill", "#000"}});
    } else if (kind == "all") {
      w_.leaf("rect", {{"class", "contact-marker"}, {"x", num(p.x - 6)}, {"y", num(p.y - 6)},
                       {"width", "12"}, {"height", "12"}, {"fill", "#000"}});
    } else {
      w_.leaf("circle", {{"class", "contact-marker"}, {"cx", num(p.x)}, {"cy", num(p.y)},
                         {"r", "7"}, {"fill", "#fff"}, {"stroke", "#000"},
                         {"stroke-width", "2.2"}});
    }
    w_.leaf("circle", {{"class", "contact-point"}, {"cx", num(p.x, 3)}, {"cy", num(p.y, 3)},
                       {"r", "2.2"}, {"fill", "#000"}});
    // The name goes on the side away from the normals, where the arrows are not.
    Pt u = svg::unit(-1.0 * mean);
    if (svg::norm(u) == 0) u = {-0.7, 0.7};
    const std::string anchor = u.x > 0.35 ? "start" : u.x < -0.35 ? "end" : "middle";
    const double dy = u.y > 0.35 ? 0.9 * fs_ : u.y < -0.35 ? -0.15 * fs_ : 0.35 * fs_;
    label(p + 16.0 * u + Pt{0, dy}, name, fs_, anchor, "bold");
    w_.close();
  }
}

// Writes s wrapped to max_w pixels from (x, y) down; returns the next baseline.
double ScenePicture::text_lines(double x, double y, const std::string& s, double max_w) {
  std::string line;
  std::size_t start = 0;
  const double lh = 1.3 * fs_;
  while (start <= s.size()) {
    std::size_t end = s.find(' ', start);
    if (end == std::string::npos) end = s.size();
    const std::string word = s.substr(start, end - start);
    const std::string trial = line.empty() ? word : line + " " + word;
    if (!line.empty() && svg::text_width(trial, fs_) > max_w) {
      label({x, y}, line, fs_);
      y += lh;
      line = "    " + word;
    } else {
      line = trial;
    }
    start = end + 1;
  }
  if (!line.empty()) label({x, y}, line, fs_), y += lh;
  return y;
}

std::string span_text(const SpanForm& s, const std::vector<std::string>& axes) {
  std::string out;
  for (const Vector& r : s.rays) out += (out.empty() ? "" : ", ") + ("+(" + linear_form(r, axes) + ")");
  for (const Vector& l : s.lines) out += (out.empty() ? "" : ", ") + ("±(" + linear_form(l, axes) + ")");
  return out.empty() ? "{0}" : out;
}

void ScenePicture::draw_side_panel() {
  const double x = width_ - kSideW + 4, max_w = kSideW - 20;
  const std::vector<std::string> dq = {"dx", "dy", "dθ"}, fp = {"fx", "fy", "m"};
  double y = 76;
  auto heading = [&](const std::string& s) {
    label({x, y}, s, fs_ * 1.08, "start", "bold");
    y += 1.35 * fs_;
  };
  w_.open("g", {{"class", "verdicts"}});
  heading("Verdicts");
  auto verdict = [&](const std::string& test, const std::string& what, bool value,
                     const std::string& why) {
    w_.text("text", {{"class", "verdict"}, {"data-test", test}, {"data-value", value ? "yes" : "no"},
                     {"x", num(x)}, {"y", num(y)}, {"font-size", num(fs_)}, {"font-family", kFont}},
            what + ": " + (value ? "yes" : "no") + why);
    y += 1.3 * fs_;
  };
  const FormClosure& fc = a_.form_closure;
  verdict("form-closure", "form closure", fc.closed,
          fc.closed || fc.escape.empty() ? "" : " (escape " + linear_form(fc.escape, dq) + ")");
  verdict("accessible", "accessible, detachable", a_.accessible, "");
  verdict("force-closure", "force closure", a_.force_closure.closed,
          a_.has_friction ? " (friction)" : " (frictionless)");
  w_.close();
  y += 0.5 * fs_;
  w_.open("g", {{"class", "sets"}});
  heading("Admissible displacements A");
  const auto& pieces = a_.displacement_set.pieces;
  if (pieces.empty()) y = text_lines(x, y, "A = {0}: nothing moves", max_w);
  constexpr std::size_t kMaxPieces = 4;
  for (std::size_t k = 0; k < pieces.size() && k < kMaxPieces; ++k)
    y = text_lines(x, y, "A" + std::to_string(k + 1) + ": " + span_text(pieces[k].cone.span(), dq),
                   max_w);
  if (pieces.size() > kMaxPieces)
    y = text_lines(x, y, "... " + std::to_string(pieces.size()) + " pieces in all", max_w);
  std::string moves;
  for (const Vector& t : moves_) moves += (moves.empty() ? "" : ", ") + ("+(" + linear_form(t, dq) + ")");
  for (const Vector& t : move_lines_) moves += (moves.empty() ? "" : ", ") + ("±(" + linear_form(t, dq) + ")");
  if (!pieces.empty()) y = text_lines(x, y, "translations: " + (moves.empty() ? "none" : moves), max_w);
  y += 0.3 * fs_;
  heading("Admissible forces F");
  const FaceForm& ff = a_.force_set.face();
  std::size_t shown = 0;
  for (const Vector& r : ff.inequalities)
    if (shown++ < 5) y = text_lines(x, y, linear_form(r, fp) + " ≤ 0", max_w);
  for (const Vector& e : ff.equalities)
    if (shown++ < 5) y = text_lines(x, y, linear_form(e, fp) + " = 0", max_w);
  if (shown == 0) y = text_lines(x, y, "every wrench is balanced", max_w);
  if (shown > 5) y = text_lines(x, y, "... " + std::to_string(shown) + " constraints in all", max_w);
  w_.close();
  draw_legend(x, y + 0.6 * fs_);
}

void ScenePicture::draw_legend(double x, double y) {
  w_.open("g", {{"class", "legend"}});
  label({x, y}, "Legend", fs_ * 1.08, "start", "bold");
  y += 1.1 * fs_;
  const double lh = std::max(24.0, 1.55 * fs_);
  auto entry = [&](const std::string& text, auto&& glyph) {
    glyph(Pt{x + 18, y});
    label({x + 44, y + 0.35 * fs_}, text, fs_);
    y += lh;
  };
  const bool any_kind[3] = {
      std::any_of(scene_.contacts.begin(), scene_.contacts.end(), [](const Contact& c) { return c.normals.size() == 1; }),
      std::any_of(scene_.contacts.begin(), scene_.contacts.end(), [](const Contact& c) { return c.normals.size() > 1 && c.combine == Combine::all; }),
      std::any_of(scene_.contacts.begin(), scene_.contacts.end(), [](const Contact& c) { return c.normals.size() > 1 && c.combine == Combine::any; })};
  if (part_source_ != "none")
    entry(part_source_ == "outline" ? "the part" : "the part (hull of the contacts)", [&](Pt p) {
      w_.leaf("rect", {{"x", num(p.x - 14)}, {"y", num(p.y - 8)}, {"width", "28"}, {"height", "16"},
                       {"fill", kBodyFill}, {"stroke", kBodyEdge.color}, {"stroke-width", "1.4"}});
    });
  if (any_kind[0])
    entry("contact, normal n (no motion along n)", [&](Pt p) {
      svg::arrow(w_, p - Pt{12, 0}, p + Pt{16, 0}, kNormal, false, 8);
      w_.leaf("circle", {{"cx", num(p.x - 12)}, {"cy", num(p.y)}, {"r", "5"}, {"fill", "#000"}});
    });
  if (any_kind[1])
    entry("concave corner: all normals", [&](Pt p) {
      svg::arrow(w_, p - Pt{12, 0}, p + Pt{16, 0}, kNormal, false, 8);
      w_.leaf("rect", {{"x", num(p.x - 18)}, {"y", num(p.y - 6)}, {"width", "12"}, {"height", "12"}, {"fill", "#000"}});
    });
  if (any_kind[2])
    entry("convex vertex: any one normal", [&](Pt p) {
      svg::arrow(w_, p - Pt{12, 0}, p + Pt{16, 0}, kNormalAny, false, 8);
      w_.leaf("circle", {{"cx", num(p.x - 12)}, {"cy", num(p.y)}, {"r", "6"}, {"fill", "#fff"},
                         {"stroke", "#000"}, {"stroke-width", "2.2"}});
    });
  if (a_.has_friction)
    entry("friction cone (contact forces)", [&](Pt p) {
      svg::cone_sector(w_, p - Pt{14, 0}, 30, {{1, 0.35}, {1, -0.35}}, {}, {{"fill", "#eeeeee"}}, kFriction);
    });
  if (!moves_.empty() || !move_lines_.empty())
    entry("translation from the centroid", [&](Pt p) {
      svg::arrow(w_, p - Pt{16, 0}, p + Pt{16, 0}, kMotion, false, 11);
    });
  if (!twists_.empty())
    entry("rotation about its centre", [&](Pt p) {
      svg::arc_arrow(w_, p, 9, 0.3 * kPi, 1.75 * kPi, kMotion, false, 7);
      w_.leaf("circle", {{"cx", num(p.x)}, {"cy", num(p.y)}, {"r", "3"}, {"fill", "#fff"},
                         {"stroke", kMotion.color}, {"stroke-width", "1.6"}});
    });
  entry("forces balanced at the centroid", [&](Pt p) {
    svg::cone_sector(w_, p - Pt{14, -8}, 28, {{1, 0}, {1, 0.6}}, {}, {{"fill", "url(#force-hatch)"}},
                     kForce);
  });
  entry("balanced force: line of action", [&](Pt p) {
    Attrs path = {{"d", svg::polyline_path({p - Pt{18, 0}, p + Pt{18, 0}}, false)}};
    for (auto& kv : svg::stroke_attrs(kForce)) path.push_back(kv);
    w_.leaf("path", path);
    svg::arrow(w_, p - Pt{6, 0}, p + Pt{12, 0}, kForceSolid, false, 9);
  });
  entry("centroid of the part", [&](Pt p) {
    w_.leaf("circle", {{"cx", num(p.x)}, {"cy", num(p.y)}, {"r", "3.5"}, {"fill", "#444"}});
  });
  label({x, y + 0.2 * fs_}, "two heads: both senses", fs_ * 0.9, "start", "normal", "#333");
  w_.close();
}

void ScenePicture::draw() {
  collect();
  fit();
  w_.open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
                  {"version", "1.1"},
                  {"width", num(width_)},
                  {"height", num(height_)},
                  {"viewBox", "0 0 " + num(width_) + " " + num(height_)}});
  const std::string title = !title_.empty() ? title_ : !scene_.name.empty() ? scene_.name
                                                                             : "planar scene";
  w_.text("title", {}, title);
  w_.text("desc", {}, "polycone analyze: the part, its contacts, its admissible displacements "
                      "and the forces the contacts balance");
  w_.open("defs");
  svg::hatch_pattern(w_, "force-hatch", "#c98c80", 45);
  w_.close();
  w_.leaf("rect", {{"width", num(width_)}, {"height", num(height_)}, {"fill", "#fff"}});
  w_.text("text", {{"class", "title"}, {"x", "16"}, {"y", "34"}, {"font-size", num(1.4 * fs_)},
                   {"font-family", kFont}, {"font-weight", "bold"}},
          title);
  w_.leaf("rect", {{"class", "frame"}, {"x", num(lo_.x)}, {"y", num(lo_.y)},
                   {"width", num(hi_.x - lo_.x)}, {"height", num(hi_.y - lo_.y)},
                   {"fill", "none"}, {"stroke", "#bbb"}, {"stroke-width", "1"}});
  const std::string m = "matrix(" + num(s_, 6) + " 0 0 " + num(-s_, 6) + " " + num(tx_, 6) +
                        " " + num(ty_, 6) + ")";
  w_.open("g", {{"class", "scene"}, {"data-transform", m}, {"data-scale", num(s_, 6)},
                {"data-tx", num(tx_, 6)}, {"data-ty", num(ty_, 6)}});
  draw_part();
  draw_friction();
  draw_forces();
  draw_translations();
  draw_twists();
  draw_contacts();
  const Pt c = px(centroid_);
  w_.open("g", {{"class", "centroid"}, {"data-x", centroid_[0].get_str()},
                {"data-y", centroid_[1].get_str()}});
  w_.leaf("circle", {{"cx", num(c.x)}, {"cy", num(c.y)}, {"r", "3.5"}, {"fill", "#444"}});
  w_.close();
  double ny = hi_.y - 10 - 1.3 * fs_ * static_cast<double>(notes_.size() - (notes_.empty() ? 0 : 1));
  for (const std::string& note : notes_) label({lo_.x + 8, ny}, note, fs_ * 0.9), ny += 1.3 * fs_;
  w_.close();
  draw_side_panel();
  w_.finish();
}

}  // namespace

void write_scene_svg(std::ostream& out, const Scene& scene, const Analysis& analysis,
                     const SvgOptions& options) {
  if (scene.space != Space::planar)
    throw InputError("SVG pictures are drawn for planar scenes only; this scene is spatial");
  if (analysis.dof != 3 || analysis.force_set.ambient_dim() != 3)
    throw InputError("SVG picture: the analysis is not of a planar scene (dof " +
                     std::to_string(analysis.dof) + ")");
  validate(scene);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  ScenePicture(out, scene, analysis, options).draw();
}

}  // namespace polycone
