// The picture of a planar scene and its analysis (polycone/picture/svg.hpp documents the
// structure). What it shows is computed exactly elsewhere: the part's hull and centroid by
// geometry/polygon.hpp, the forces through the centroid, the couples and the instantaneous
// centres by analysis/planar.hpp; this file only draws them, with doubles.
#include "scene_picture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <ostream>
#include <sstream>
#include <variant>

#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/picture/svg.hpp"

namespace polycone::picture::svg {
namespace {

constexpr double kPi = std::numbers::pi;
// Pixel sizes of the glyphs, independent of the scene's scale.
constexpr double kNormalLen = 42, kMoveLen = 104, kWedgeR = 66, kCoupleR = 20;
constexpr double kSideW = 318, kMargin = 70;

geometry::Point point_of(const QPoint& p) { return {p[0], p[1]}; }
QPoint qpoint_of(const geometry::Point& p) { return {p[0], p[1]}; }

// A size from the options, or the smallest that leaves room for the panels.
double at_least(double v, double lo) { return std::isfinite(v) && v > lo ? v : lo; }

std::string vec_attr(const Vector& v) { return to_string(v); }

std::vector<Pt> directions_2d(const Matrix& m) {
  std::vector<Pt> out;
  for (const Vector& v : m) out.push_back({direction(v)[0], direction(v)[1]});
  return out;
}

class ScenePicture {
 public:
  ScenePicture(std::ostream& out, const Scene& scene, const Outline& outline, const Analysis& a,
               const SvgOptions& o, const std::vector<geometry::Shape>& environment, Placer* placer)
      : w_(out, placer),
        scene_(scene),
        outline_(outline),
        environment_(environment),
        a_(a),
        fs_(std::max(12.0, o.font_size)),
        width_(at_least(o.width, 640)),
        height_(at_least(o.height, 480)),
        title_(o.title) {}
  void draw();

 private:
  Pt px(double x, double y) const { return {s_ * x + tx_, -s_ * y + ty_}; }
  Pt px(const QPoint& p) const { return px(p[0].get_d(), p[1].get_d()); }
  // A scene direction as a unit vector in pixels (y flipped).
  static Pt dir(double dx, double dy) { return unit({dx, -dy}); }
  bool inside(Pt p, double inset) const {
    return p.x >= lo_.x + inset && p.x <= hi_.x - inset && p.y >= lo_.y + inset &&
           p.y <= hi_.y - inset;
  }
  void collect();
  void fit();
  void draw_part();
  void draw_environment();
  void draw_friction();
  void draw_forces();
  void draw_line_of_action(const Vector& p, bool line);
  void draw_translations();
  void draw_twists();
  void draw_contacts();

  Writer w_;
  const Scene& scene_;
  const Outline& outline_;                           // the body's polygon, may be empty
  const std::vector<geometry::Shape>& environment_;  // the fixed bodies, planar polygons
  const Analysis& a_;
  double fs_, width_, height_;
  std::string title_;
  std::vector<QPoint> part_;
  std::string part_source_ = "none";
  QPoint centroid_;
  std::vector<Vector> moves_, move_lines_;
  std::vector<Twist> twists_;
  bool couple_plus_ = false, couple_minus_ = false;
  bool drew_wedge_ = false, drew_line_of_action_ = false;  // for the legend
  // Frame: scene to pixels, and the scene panel [lo_, hi_] in pixels.
  double s_ = 1, tx_ = 0, ty_ = 0;
  Pt lo_, hi_;
  std::vector<std::string> notes_;  // lines of action off the picture, said in words
  std::vector<Pt> crowded_;         // pixels already busy: contacts, centroid, centres
};

void ScenePicture::collect() {
  for (const auto& v : outline_)
    if (v.size() == 2) part_.push_back({v[0], v[1]});
  if (!part_.empty()) {
    part_source_ = "outline";
  } else if (!scene_.contacts.empty()) {
    std::vector<geometry::Point> pts;
    for (const Contact& c : scene_.contacts) pts.push_back({c.point[0], c.point[1]});
    for (const geometry::Point& p : geometry::convex_hull(pts)) part_.push_back(qpoint_of(p));
    part_source_ = "hull";
  }
  std::vector<geometry::Point> part;
  for (const QPoint& p : part_) part.push_back(point_of(p));
  centroid_ = qpoint_of(geometry::area_centroid(part));
  // Translational directions, each drawn once however many pieces hold it.
  auto add_unique = [](std::vector<Vector>& list, const Vector& v) {
    if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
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
      auto same = [&](const Twist& t) { return t.dq == dq && t.line == line; };
      const auto it = std::find_if(twists_.begin(), twists_.end(), same);
      if (it == twists_.end())
        twists_.push_back({dq, line, {k}});
      else
        it->pieces.push_back(k);
    };
    for (const Vector& r : span.rays) add(r, false);
    for (const Vector& l : span.lines) add(l, true);
  }
  couple_plus_ = holds_couple(a_.force_set, 1);
  couple_minus_ = holds_couple(a_.force_set, -1);
}

void ScenePicture::fit() {
  std::vector<Pt> core;
  for (const QPoint& p : part_) core.push_back({p[0].get_d(), p[1].get_d()});
  for (const Contact& c : scene_.contacts) core.push_back({c.point[0].get_d(), c.point[1].get_d()});
  core.push_back({centroid_[0].get_d(), centroid_[1].get_d()});
  Pt lo = core[0], hi = core[0];
  auto widen = [&](Pt p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  for (const Pt& p : core) widen(p);
  double size = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(size > 0)) size = 2;  // one point or none: a window of 2 units around it
  const Pt mid = 0.5 * (lo + hi);
  // Instantaneous centres near the part widen the view; far ones would shrink the part to
  // a dot, so they are pinned to the border instead.
  for (const Twist& t : twists_) {
    const QPoint c = centre_of(t.dq);
    const Pt p{c[0].get_d(), c[1].get_d()};
    if (norm(p - mid) <= 2.5 * size) widen(p);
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
  for (const Contact& ct : scene_.contacts)
    crowded_.push_back(px(ct.point[0].get_d(), ct.point[1].get_d()));
  crowded_.push_back(px(centroid_));
  for (const Twist& t : twists_) crowded_.push_back(px(centre_of(t.dq)));
  // The translation arrows, sampled, so that labels keep off them too.
  auto sample = [&](const Vector& t, double from) {
    const std::vector<double> v = direction(t);
    for (double s = from; s <= kMoveLen; s += 12)
      crowded_.push_back(px(centroid_) + s * dir(v[0], v[1]));
  };
  for (const Vector& t : moves_) sample(t, 12);
  for (const Vector& t : move_lines_) sample(t, -kMoveLen);
}

void ScenePicture::draw_part() {
  w_.open("g", {{"class", "part"}, {"data-source", part_source_}});
  std::vector<Pt> pts;
  for (const QPoint& p : part_) pts.push_back(px(p));
  if (pts.size() >= 2) {
    Attrs attrs = {{"d", polyline_path(pts, pts.size() >= 3)}};
    for (auto& kv : stroke_attrs(kBodyEdge)) attrs.push_back(kv);
    if (pts.size() >= 3) attrs[1] = {"fill", kBodyFill};
    w_.leaf("path", attrs);
  }
  w_.close();
}

// The fixed bodies of a scene with geometry, hatched, clipped to the scene's frame (a table
// may reach far past the part).
void ScenePicture::draw_environment() {
  if (environment_.empty()) return;
  w_.open("g", {{"class", "environment"}, {"clip-path", "url(#scene-clip)"}});
  for (const geometry::Shape& shape : environment_) {
    std::vector<Pt> pts;
    for (const auto& v : std::get<geometry::Polygon>(shape.body).vertices)
      if (v.size() == 2) pts.push_back(px(v[0].get_d(), v[1].get_d()));
    if (pts.size() < 3) continue;
    w_.leaf("path", {{"class", "environment-shape"},
                     {"data-name", shape.name},
                     {"d", polyline_path(pts, true)},
                     {"fill", "url(#environment-hatch)"},
                     {"stroke", "#555"},
                     {"stroke-width", "1.2"}});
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
      cone_sector(w_, p, 38, edges, {}, {{"fill", "#eeeeee"}}, kFriction);
    }
    w_.close();
  }
}

void ScenePicture::draw_line_of_action(const Vector& p, bool line) {
  Attrs attrs = {{"class", line ? "force-line" : "force-ray"}, {"data-wrench", vec_attr(p)}};
  const std::vector<double> v = direction(p);
  const Pt f{v[0], v[1]};
  // The line {x | x cross f = m}: p0 is its point nearest the origin.
  const double ff = dot(f, f);
  const Pt p0 = (v[2] / ff) * Pt{f.y, -f.x};
  const Pt d = dir(f.x, f.y);
  Pt a, b;
  const bool shown = clip_line(px(p0.x, p0.y), d, lo_, hi_, a, b);
  if (!shown) attrs.emplace_back("data-offscreen", "true");
  drew_line_of_action_ = drew_line_of_action_ || shown;
  w_.open("g", attrs);
  if (shown) {
    Attrs path = {{"d", polyline_path({a, b}, false)}};
    for (auto& kv : stroke_attrs(kForce)) path.push_back(kv);
    w_.leaf("path", path);
    // The arrow goes where it is farthest from the contacts, the centroid and the centres,
    // and, of equally free places, nearest the end the force points to.
    const bool forward = dot(b - a, d) > 0;
    const Pt end = forward ? b : a, start = forward ? a : b;
    Pt mid = end;
    double best = -1;
    for (int i = 1; i <= 16; ++i) {
      const Pt q = start + (0.06 + 0.84 * i / 16.0) * (end - start);
      double free = 1e9;
      for (const Pt& o : crowded_) free = std::min(free, norm(q - o));
      const double score = std::min(free, 120.0) + 0.01 * i;
      if (score > best) best = score, mid = q;
    }
    arrow(w_, mid - 28.0 * d, mid + 28.0 * d, kForceSolid, line, 11);
    // The wrench in the panel's words: +(4 fx - fy - m) is (fx, fy, m) = (4, -1, -1).
    label_beside(w_, mid, Pt{d.y, -d.x}, 10, force_text(p, line), fs_, "normal", kForce.color, lo_,
                 hi_);
  } else {
    notes_.push_back("force " + force_text(p, line) + ": its line of action lies off the picture");
  }
  w_.close();
}

void ScenePicture::draw_forces() {
  w_.open("g", {{"class", "force-set"}});
  const Cone fc = forces_through(a_.force_set, centroid_);
  if (!fc.span().rays.empty() || !fc.span().lines.empty()) {
    drew_wedge_ = true;
    w_.open("g", {{"class", "force-wedge"}});
    Stroke edge = kForce;
    edge.width = 1.4;
    cone_sector(w_, px(centroid_), kWedgeR, directions_2d(fc.span().rays),
                directions_2d(fc.span().lines), {{"fill", "url(#force-hatch)"}}, edge);
    w_.close();
  }
  // With both couples in F every balanced force may move along any parallel line, so its
  // line of action says nothing that the wedge at the centroid does not.
  if (!(couple_plus_ && couple_minus_)) {
    for (const Vector& r : a_.force_set.span().rays)
      if (r[0] != 0 || r[1] != 0) draw_line_of_action(r, false);
    for (const Vector& l : a_.force_set.span().lines)
      if (l[0] != 0 || l[1] != 0) draw_line_of_action(l, true);
  }
  if (couple_plus_ || couple_minus_) {
    // A couple is a free vector: drawn once, in the panel's corner.
    const bool both = couple_plus_ && couple_minus_;
    const std::string sense = both ? "±" : couple_plus_ ? "+" : "−";
    w_.open("g", {{"class", "force-couple"},
                  {"data-sense", both           ? "both"
                                 : couple_plus_ ? "+"
                                                : "-"}});
    const Pt c = lo_ + Pt{34, 34};
    const double a0 = couple_plus_ ? -0.6 * kPi : 0.9 * kPi;
    arc_arrow(w_, c, kCoupleR, a0, a0 + (couple_plus_ ? 1.5 : -1.5) * kPi, kForceSolid,
              couple_plus_ && couple_minus_, 9);
    label(w_, c + Pt{kCoupleR + 10, 0.35 * fs_}, "couple " + sense + "m balanced", fs_, "start",
          "normal", kForce.color);
    w_.close();
  }
  w_.close();
}

void ScenePicture::draw_translations() {
  const Pt c = px(centroid_);
  for (const Cone& piece : a_.translational.pieces()) {
    w_.open("g", {{"class", "translation-cone"}});
    cone_sector(w_, c, kWedgeR + 6, directions_2d(piece.span().rays),
                directions_2d(piece.span().lines), {{"fill", kMotionFill}}, kMotionThin);
    w_.close();
  }
  auto draw = [&](const Vector& t, bool line) {
    const Vector dq = {t[0], t[1], 0};
    w_.open("g", {{"class", line ? "displacement-line" : "displacement-ray"},
                  {"data-kind", "translation"},
                  {"data-dq", vec_attr(dq)}});
    const std::vector<double> v = direction(t);
    const Pt d = dir(v[0], v[1]);
    arrow(w_, line ? c - kMoveLen * d : c, c + kMoveLen * d, kMotion, line, 13);
    label_beside(w_, c + kMoveLen * d, d, 8,
                 (line ? "±(" : "+(") + io::linear_form(dq, dq_axes()) + ")", fs_, "bold",
                 kMotion.color, lo_, hi_);
    w_.close();
  };
  for (const Vector& t : moves_) draw(t, false);
  for (const Vector& t : move_lines_) draw(t, true);
}

void ScenePicture::draw_twists() {
  std::vector<Pt> used;  // centres drawn so far: a second arc at one centre goes outside
  const Pt from = px(centroid_);
  for (const Twist& t : twists_) {
    const QPoint qc = centre_of(t.dq);
    Pt c = px(qc);
    std::string pieces;
    for (std::size_t k : t.pieces)
      pieces.append(pieces.empty() ? "" : " ").append(std::to_string(k + 1));
    Attrs attrs = {{"class", t.line ? "displacement-line" : "displacement-ray"},
                   {"data-kind", "rotation"},
                   {"data-dq", vec_attr(t.dq)},
                   {"data-piece", pieces},
                   {"data-cx", qc[0].get_str()},
                   {"data-cy", qc[1].get_str()}};
    const bool far = !inside(c, 24);
    if (far) {
      // Pinned where the segment from the centroid toward the centre leaves the panel.
      attrs.emplace_back("data-offscreen", "true");
      Pt a, b;
      if (clip_line(from, c - from, lo_ + Pt{24, 24}, hi_ - Pt{24, 24}, a, b))
        c = dot(b - from, c - from) > 0 ? b : a;
      else
        c = from;
    }
    w_.open("g", attrs);
    int k = 0;
    for (const Pt& u : used) k += norm(u - c) < 3;
    used.push_back(c);
    const double r = 17 + 8 * k;
    const double sense = t.dq[2] > 0 ? 1 : -1;
    arc_arrow(w_, c, r, 0.3 * kPi, 0.3 * kPi + sense * 1.45 * kPi, kMotion, t.line, 10);
    if (k == 0) {
      w_.leaf("circle", {{"cx", num(c.x)},
                         {"cy", num(c.y)},
                         {"r", "4.5"},
                         {"fill", "#fff"},
                         {"stroke", kMotion.color},
                         {"stroke-width", "2"}});
      w_.leaf("circle",
              {{"cx", num(c.x)}, {"cy", num(c.y)}, {"r", "1.6"}, {"fill", kMotion.color}});
    }
    // A short tag, keyed in the side panel: whole twists would cover the picture.
    std::string text = "R" + std::to_string(&t - twists_.data() + 1);
    if (far) text += " at (" + num(qc[0].get_d()) + ", " + num(qc[1].get_d()) + ")";
    // Away from the centroid, where the translations and the force wedge are drawn.
    // Of eight directions, the one whose label lies farthest from what is drawn, starting
    // from the one away from the centroid (where the translations and the wedge are).
    Pt away = unit(c - from);
    if (norm(away) == 0) away = {0, 1};
    Pt best_u = away;
    double best = -1;
    for (const double turn : {0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 1.0}) {
      const double a = turn * kPi, ca = std::cos(a), sa = std::sin(a);
      const Pt u{ca * away.x - sa * away.y, sa * away.x + ca * away.y};
      const Pt at = c + (r + 14) * u;
      double free = 1e9;
      for (const Pt& o : crowded_)
        if (norm(o - c) > 1) free = std::min(free, norm(at - o));
      if (free > best + 6) best = free, best_u = u;  // a clear gain, not a tie, moves it
    }
    label_beside(w_, c, best_u, r + 8, text, fs_, "normal", kMotion.color, lo_, hi_);
    w_.close();
  }
}

void ScenePicture::draw_contacts() {
  for (std::size_t i = 0; i < scene_.contacts.size(); ++i) {
    const Contact& ct = scene_.contacts[i];
    const std::string kind = ct.normals.size() == 1       ? "single"
                             : ct.combine == Combine::all ? "all"
                                                          : "any";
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
      arrow(w_, p, p + kNormalLen * d, kind == "any" ? kNormalAny : kNormal, false, 9);
      w_.close();
    }
    if (kind == "single") {
      w_.leaf("circle", {{"class", "contact-marker"},
                         {"cx", num(p.x)},
                         {"cy", num(p.y)},
                         {"r", "5.5"},
                         {"fill", "#000"}});
    } else if (kind == "all") {
      w_.leaf("rect", {{"class", "contact-marker"},
                       {"x", num(p.x - 6)},
                       {"y", num(p.y - 6)},
                       {"width", "12"},
                       {"height", "12"},
                       {"fill", "#000"}});
    } else {
      w_.leaf("circle", {{"class", "contact-marker"},
                         {"cx", num(p.x)},
                         {"cy", num(p.y)},
                         {"r", "7"},
                         {"fill", "#fff"},
                         {"stroke", "#000"},
                         {"stroke-width", "2.2"}});
    }
    w_.leaf("circle", {{"class", "contact-point"},
                       {"cx", num(p.x, 3)},
                       {"cy", num(p.y, 3)},
                       {"r", "2.2"},
                       {"fill", "#000"}});
    // The name goes on the side away from the normals (past the friction cone if any).
    Pt u = unit(-1.0 * mean);
    if (norm(u) == 0) u = {-0.7, 0.7};
    const bool friction = ct.friction && sgn(*ct.friction) > 0;
    label_beside(w_, p, u, friction ? 44 : 14, name, fs_, "bold", "#000", lo_, hi_);
    w_.close();
  }
}

void ScenePicture::draw() {
  collect();
  // The side panel grows with the analysis: measure it (with every legend entry it may
  // need) and make the picture tall enough to hold it.
  {
    std::ostringstream scratch;
    Writer dry(scratch);
    PanelInput in{scene_, a_, moves_, move_lines_, twists_};
    in.part_drawn = in.wedge_drawn = in.line_of_action_drawn = true;
    in.environment_drawn = !environment_.empty();
    in.x = width_ - kSideW + 4;
    in.width = kSideW - 20;
    in.top = 76;
    in.font_size = fs_;
    height_ = std::max(height_, std::ceil(draw_scene_panel(dry, in) + 2 * fs_));
  }
  fit();
  if (w_.placer()) w_.placer()->set_page(width_, height_);
  open_svg(w_, width_, height_);
  const std::string title = !title_.empty()        ? title_
                            : !scene_.name.empty() ? scene_.name
                                                   : "planar scene";
  w_.text("title", {}, title);
  w_.text("desc", {},
          "polycone analyze: the part, its contacts, its admissible displacements "
          "and the forces the contacts balance");
  w_.open("defs");
  hatch_pattern(w_, "force-hatch", "#c98c80", 45);
  if (!environment_.empty()) {  // scenes with geometry only
    hatch_pattern(w_, "environment-hatch", "#8a8a8a", -45);
    w_.open("clipPath", {{"id", "scene-clip"}});
    w_.leaf("rect", {{"x", num(lo_.x)},
                     {"y", num(lo_.y)},
                     {"width", num(hi_.x - lo_.x)},
                     {"height", num(hi_.y - lo_.y)}});
    w_.close();
  }
  w_.close();
  w_.leaf("rect", {{"width", num(width_)}, {"height", num(height_)}, {"fill", "#fff"}});
  label(w_, {16, 34}, title, 1.4 * fs_, "start", "bold", "#000", {{"class", "title"}});
  w_.leaf("rect", {{"class", "frame"},
                   {"x", num(lo_.x)},
                   {"y", num(lo_.y)},
                   {"width", num(hi_.x - lo_.x)},
                   {"height", num(hi_.y - lo_.y)},
                   {"fill", "none"},
                   {"stroke", "#bbb"},
                   {"stroke-width", "1"}});
  const std::string m =
      "matrix(" + num(s_, 6) + " 0 0 " + num(-s_, 6) + " " + num(tx_, 6) + " " + num(ty_, 6) + ")";
  w_.open("g", {{"class", "scene"},
                {"data-transform", m},
                {"data-scale", num(s_, 6)},
                {"data-tx", num(tx_, 6)},
                {"data-ty", num(ty_, 6)}});
  draw_environment();
  draw_part();
  draw_friction();
  draw_forces();
  draw_translations();
  draw_twists();
  draw_contacts();
  const Pt c = px(centroid_);
  w_.open("g", {{"class", "centroid"},
                {"data-x", centroid_[0].get_str()},
                {"data-y", centroid_[1].get_str()}});
  w_.leaf("circle", {{"cx", num(c.x)}, {"cy", num(c.y)}, {"r", "3.5"}, {"fill", "#444"}});
  w_.close();
  double ny = hi_.y - 10 - 1.3 * fs_ * static_cast<double>(notes_.size());
  for (const std::string& note : notes_) label(w_, {lo_.x + 8, ny += 1.3 * fs_}, note, fs_);
  w_.close();
  PanelInput in{scene_, a_, moves_, move_lines_, twists_};
  in.part_drawn = part_.size() >= 2;
  in.environment_drawn = !environment_.empty();
  in.part_is_hull = part_source_ == "hull";
  in.wedge_drawn = drew_wedge_;
  in.line_of_action_drawn = drew_line_of_action_;
  in.x = width_ - kSideW + 4;
  in.width = kSideW - 20;
  in.top = 76;
  in.font_size = fs_;
  draw_scene_panel(w_, in);
  w_.finish();
}

}  // namespace

}  // namespace polycone::picture::svg

namespace polycone::picture {

namespace {

// A spatial scene: the orthographic view of its bodies and contacts, the verdicts and the
// translations in the panel.
void spatial_scene_svg(std::ostream& out, const Scene& scene, const Analysis& a,
                       const SvgOptions& options, const geometry::Geometry* geometry) {
  if (a.dof != 6)
    throw InputError("SVG picture: the analysis is not of a spatial scene (dof " +
                     std::to_string(a.dof) + ")");
  validate(scene);
  SpatialPicture p;
  p.title = !options.title.empty() ? options.title
            : !scene.name.empty()  ? scene.name
                                   : "spatial scene";
  if (geometry) {
    if (geometry->object)
      if (const auto* m = std::get_if<geometry::Polyhedron>(&geometry->object->body))
        p.bodies.push_back({m, geometry->object->name, "part"});
    for (const geometry::Shape& e : geometry->environment)
      if (const auto* m = std::get_if<geometry::Polyhedron>(&e.body))
        p.bodies.push_back({m, e.name, "fixed"});
  }
  p.contacts = scene.contacts;
  const std::vector<std::string> dq = io::displacement_axes(Space::spatial);
  const std::vector<std::string> txyz = {"dx", "dy", "dz"};
  const FormClosure& fc = a.form_closure;
  p.panel.push_back("# Verdicts");
  p.panel.push_back(
      std::string("form closure: ") + (fc.closed ? "yes" : "no") +
      (fc.closed || fc.escape.empty() ? "" : " (escape " + io::linear_form(fc.escape, dq) + ")"));
  p.panel.push_back(std::string("accessible, detachable: ") + (a.accessible ? "yes" : "no"));
  p.panel.push_back(std::string("force closure: ") + (a.force_closure.closed ? "yes" : "no") +
                    (a.has_friction ? " (friction)" : " (frictionless)"));
  p.panel.push_back("# Translations");
  std::size_t n = 0;
  // The translational directions, drawn from the part's middle too.
  std::vector<Rational> middle = {0, 0, 0};
  if (!scene.contacts.empty()) {
    for (const Contact& c : scene.contacts)
      for (std::size_t k = 0; k < 3 && k < c.point.size(); ++k) middle[k] += c.point[k];
    for (Rational& x : middle) x /= static_cast<long>(scene.contacts.size());
  }
  for (const Cone& piece : a.translational.pieces()) {
    for (const Vector& r : piece.span().rays) {
      if (++n > 8) continue;
      const std::string t = "+(" + io::linear_form(r, txyz) + ")";
      p.panel.push_back(t);
      const std::vector<double> d = svg::direction(r);
      p.arrows.push_back({middle, {d[0], d[1], d[2]}, t});
    }
    for (const Vector& l : piece.span().lines) {
      if (++n > 8) continue;
      p.panel.push_back("±(" + io::linear_form(l, txyz) + ")");
    }
  }
  if (n == 0) p.panel.push_back("none");
  if (n > 8) p.panel.push_back("... " + std::to_string(n) + " in all");
  p.panel.push_back("# Admissible displacements A");
  const std::size_t pieces = a.displacement_set.pieces.size();
  p.panel.push_back(pieces == 0   ? "A = {0}: nothing moves"
                    : pieces == 1 ? "one piece (the report lists it)"
                                  : std::to_string(pieces) + " pieces (the report lists them)");
  p.panel.push_back("# Legend");
  p.panel.push_back("black dot and arrow: a contact and its normal");
  if (!p.arrows.empty()) p.panel.push_back("blue arrow: a translation from the contacts' middle");
  p.panel.push_back(p.bodies.empty() ? "orthographic view"
                                     : "orthographic view; hidden edges dashed");
  write_spatial_svg(out, p, options);
}

void scene_svg(std::ostream& out, const Scene& scene, const Outline& outline,
               const Analysis& analysis, const SvgOptions& options,
               const std::vector<geometry::Shape>& environment,
               const geometry::Geometry* geometry = nullptr) {
  if (scene.space != Space::planar)
    return spatial_scene_svg(out, scene, analysis, options, geometry);
  if (analysis.dof != 3 || analysis.force_set.ambient_dim() != 3)
    throw InputError("SVG picture: the analysis is not of a planar scene (dof " +
                     std::to_string(analysis.dof) + ")");
  validate(scene);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  // Twice: the first pass notes the ink and the labels asked for, the second writes the
  // labels where the placer put them.
  svg::Placer placer;
  {
    std::ostringstream scratch;
    svg::ScenePicture(scratch, scene, outline, analysis, options, environment, &placer).draw();
  }
  placer.place();
  svg::ScenePicture(out, scene, outline, analysis, options, environment, &placer).draw();
}

}  // namespace

void write_scene_svg(std::ostream& out, const Scene& scene, const Analysis& analysis,
                     const SvgOptions& options) {
  scene_svg(out, scene, {}, analysis, options, {});
}

void write_scene_svg(std::ostream& out, const Scene& scene, const Outline& outline,
                     const Analysis& analysis, const SvgOptions& options) {
  scene_svg(out, scene, outline, analysis, options, {});
}

void write_scene_svg(std::ostream& out, const io::SceneFile& file, const Scene& scene,
                     const Analysis& analysis, const SvgOptions& options) {
  static const std::vector<geometry::Shape> none;
  scene_svg(out, scene, io::scene_outline(file), analysis, options,
            file.geometry.space == Space::planar ? file.geometry.environment : none,
            &file.geometry);
}

}  // namespace polycone::picture
