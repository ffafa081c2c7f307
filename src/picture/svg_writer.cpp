#include "svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <ostream>
#include <string_view>

namespace polycone::picture::svg {

double norm(Pt a) { return std::hypot(a.x, a.y); }

Pt unit(Pt a) {
  const double n = norm(a);
  if (!(n > 1e-300) || !std::isfinite(n)) return {0, 0};
  return {a.x / n, a.y / n};
}

std::string num(double x, int digits) {
  if (!std::isfinite(x)) x = 0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

void Writer::indent() {
  for (std::size_t i = 0; i < stack_.size(); ++i) out_ << "  ";
}

namespace {
void write_attrs(std::ostream& out, const Attrs& attrs) {
  for (const auto& [k, v] : attrs) out << ' ' << k << "=\"" << escape(v) << '"';
}

std::string attr(const Attrs& attrs, const std::string& key, const std::string& otherwise = "") {
  for (const auto& [k, v] : attrs)
    if (k == key) return v;
  return otherwise;
}

double attr_num(const Attrs& attrs, const std::string& key) {
  const std::string v = attr(attrs, key, "0");
  return std::strtod(v.c_str(), nullptr);
}

// Notes what a leaf draws as ink for the labels to keep off.
void record_ink(Placer& placer, const std::string& tag, const Attrs& attrs) {
  if (tag == "path") {
    const std::string fill = attr(attrs, "fill", "#000");
    placer.ink_path(attr(attrs, "d"), fill != "none" && fill.rfind("url(", 0) != 0,
                    attr(attrs, "stroke", "none") != "none");
  } else if (tag == "circle") {
    placer.ink_circle({attr_num(attrs, "cx"), attr_num(attrs, "cy")}, attr_num(attrs, "r"));
  }
}
}  // namespace

void Writer::open(const std::string& tag, const Attrs& attrs) {
  indent();
  out_ << '<' << tag;
  write_attrs(out_, attrs);
  out_ << ">\n";
  stack_.push_back(tag);
}

void Writer::close() {
  if (stack_.empty()) return;
  const std::string tag = stack_.back();
  stack_.pop_back();
  indent();
  out_ << "</" << tag << ">\n";
}

void Writer::leaf(const std::string& tag, const Attrs& attrs) {
  if (placer_ && placer_->recording()) record_ink(*placer_, tag, attrs);
  indent();
  out_ << '<' << tag;
  write_attrs(out_, attrs);
  out_ << "/>\n";
}

void Writer::text(const std::string& tag, const Attrs& attrs, const std::string& content) {
  if (placer_ && placer_->recording() && tag == "text")
    placer_->ink_text(text_rect({attr_num(attrs, "x"), attr_num(attrs, "y")}, content,
                                attr_num(attrs, "font-size"), attr(attrs, "text-anchor", "start"),
                                attr(attrs, "font-weight") == "bold"));
  indent();
  out_ << '<' << tag;
  write_attrs(out_, attrs);
  out_ << '>' << escape(content) << "</" << tag << ">\n";
}

void Writer::finish() {
  while (!stack_.empty()) close();
}

void open_svg(Writer& w, double width, double height) {
  w.open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
                 {"version", "1.1"},
                 {"width", num(width)},
                 {"height", num(height)},
                 {"viewBox", "0 0 " + num(width) + " " + num(height)}});
}

void Box::add(Pt p) {
  lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
  hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
}

Fit fit_box(Pt lo, Pt hi, double x, double y, double width, double height) {
  Fit f;
  f.scale = std::min(width / std::max(hi.x - lo.x, 1e-12), height / std::max(hi.y - lo.y, 1e-12));
  f.tx = x + (width - f.scale * (hi.x - lo.x)) / 2 - f.scale * lo.x;
  f.ty = y + (height - f.scale * (hi.y - lo.y)) / 2 + f.scale * hi.y;
  return f;
}

void frame_box(Writer& w, double x0, double y0, double width, double height,
               const std::string& title, double font) {
  w.leaf("rect", {{"x", num(x0 + 4)},
                  {"y", num(y0 + 4)},
                  {"width", num(width - 8)},
                  {"height", num(height - 8)},
                  {"fill", "none"},
                  {"stroke", "#bbb"}});
  label(w, {x0 + 14, y0 + 26}, title, font, "start", "bold", "#000", {{"class", "title"}});
}

Attrs stroke_attrs(const Stroke& s) {
  Attrs a = {{"fill", "none"}, {"stroke", s.color}, {"stroke-width", num(s.width)}};
  if (*s.dash) a.emplace_back("stroke-dasharray", s.dash);
  return a;
}

namespace {

// A filled triangle with its tip at `tip`, pointing along the unit vector d.
void head_at(Writer& w, Pt tip, Pt d, const Stroke& s, double size) {
  const Pt n = {-d.y, d.x};
  const Pt base = tip - size * d;
  const std::vector<Pt> tri = {tip, base + (0.45 * size) * n, base - (0.45 * size) * n};
  w.leaf("path", {{"d", polyline_path(tri, true)}, {"fill", s.color}, {"stroke", "none"}});
}

Pt on_circle(Pt c, double r, double a) { return {c.x + r * std::cos(a), c.y - r * std::sin(a)}; }

std::vector<Pt> arc_points(Pt c, double r, double a0, double a1) {
  const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) / 0.08)));
  std::vector<Pt> pts;
  for (int i = 0; i <= steps; ++i) pts.push_back(on_circle(c, r, a0 + (a1 - a0) * i / steps));
  return pts;
}

}  // namespace

void arrow(Writer& w, Pt from, Pt to, const Stroke& s, bool both, double head) {
  const Pt d = unit(to - from);
  const double len = norm(to - from);
  if (d.x == 0 && d.y == 0) return;
  head = std::min(head, (both ? 0.45 : 0.9) * len);
  // The shaft stops inside the head so that a wide or dashed stroke does not blunt the tip.
  const Pt a = both ? from + (0.8 * head) * d : from;
  const Pt b = to - (0.8 * head) * d;
  Attrs attrs = {{"d", polyline_path({a, b}, false)}};
  for (auto& kv : stroke_attrs(s)) attrs.push_back(kv);
  w.leaf("path", attrs);
  head_at(w, to, d, s, head);
  if (both) head_at(w, from, -1.0 * d, s, head);
}

void arc_arrow(Writer& w, Pt c, double r, double a0, double a1, const Stroke& s, bool both,
               double head) {
  if (!(r > 0) || a0 == a1) return;
  // Leave room for the heads: the arc stops short of its ends by the head's length.
  const double trim = std::min(head / r, 0.3 * std::abs(a1 - a0));
  const double sense = a1 > a0 ? 1.0 : -1.0;
  const double b0 = both ? a0 + sense * trim : a0;
  const double b1 = a1 - sense * trim;
  Attrs attrs = {{"d", polyline_path(arc_points(c, r, b0, b1), false)}};
  for (auto& kv : stroke_attrs(s)) attrs.push_back(kv);
  w.leaf("path", attrs);
  // The head points along the tangent in the direction of travel (y down in pixels).
  auto tangent = [&](double a, double sgn) { return Pt{-std::sin(a) * sgn, -std::cos(a) * sgn}; };
  head_at(w, on_circle(c, r, a1), tangent(a1 - sense * trim * 0.5, sense), s, head);
  if (both) head_at(w, on_circle(c, r, a0), tangent(a0 + sense * trim * 0.5, -sense), s, head);
}

std::string sector_path(Pt c, double r, double a0, double a1) {
  if (a1 - a0 >= 2 * std::numbers::pi - 1e-9)
    return polyline_path(arc_points(c, r, 0, 2 * std::numbers::pi), true);
  std::vector<Pt> pts = {c};
  for (const Pt& p : arc_points(c, r, a0, a1)) pts.push_back(p);
  return polyline_path(pts, true);
}

std::string polyline_path(const std::vector<Pt>& pts, bool closed) {
  std::string d;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    d += (i == 0 ? "M" : " L");
    d.append(num(pts[i].x)).append(" ").append(num(pts[i].y));
  }
  if (closed && !pts.empty()) d += " Z";
  return d;
}

bool clip_line(Pt p, Pt d, Pt lo, Pt hi, Pt& a, Pt& b) {
  if (norm(d) == 0 || !std::isfinite(norm(d))) return false;
  const double xl = std::min(lo.x, hi.x), xh = std::max(lo.x, hi.x);
  const double yl = std::min(lo.y, hi.y), yh = std::max(lo.y, hi.y);
  double t0 = -1e300, t1 = 1e300;
  // Liang-Barsky: each slab bounds the parameter t of p + t d.
  auto slab = [&](double p0, double dd, double l, double h) {
    if (dd == 0) return p0 >= l && p0 <= h;
    double ta = (l - p0) / dd, tb = (h - p0) / dd;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    return t0 <= t1;
  };
  if (!slab(p.x, d.x, xl, xh) || !slab(p.y, d.y, yl, yh)) return false;
  a = p + t0 * d;
  b = p + t1 * d;
  return norm(b - a) > 1e-9;
}

void hatch_pattern(Writer& w, const std::string& id, const std::string& color, double angle) {
  w.open("pattern", {{"id", id},
                     {"patternUnits", "userSpaceOnUse"},
                     {"width", "8"},
                     {"height", "8"},
                     {"patternTransform", "rotate(" + num(angle) + ")"}});
  w.leaf("line", {{"x1", "0"},
                  {"y1", "0"},
                  {"x2", "0"},
                  {"y2", "8"},
                  {"stroke", color},
                  {"stroke-width", "2.5"}});
  w.close();
}

std::vector<double> direction(const Vector& v) {
  Integer big = 0;
  for (const Integer& x : v) big = std::max(big, Integer(abs(x)));
  std::vector<double> out(v.size(), 0.0);
  if (big == 0) return out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    Rational q(v[i], big);
    q.canonicalize();
    out[i] = q.get_d();
  }
  return out;
}

bool cone_sector(Writer& w, Pt c, double r, const std::vector<Pt>& rays,
                 const std::vector<Pt>& lines, const Attrs& fill, const Stroke& edge) {
  auto angle = [](Pt d) { return std::atan2(d.y, d.x); };
  auto tip = [&](Pt d) { return Pt{c.x + r * unit(d).x, c.y - r * unit(d).y}; };
  auto segment = [&](Pt a, Pt b) {
    Attrs attrs = {{"d", polyline_path({a, b}, false)}};
    for (auto& kv : stroke_attrs(edge)) attrs.push_back(kv);
    w.leaf("path", attrs);
  };
  double a0 = 0, sweep = 0;
  if (lines.size() >= 2) {
    sweep = 2 * std::numbers::pi;
  } else if (lines.size() == 1 && !rays.empty()) {
    // The half disc on the side of the ray: start from the sense of the line that has the
    // ray counterclockwise of it.
    a0 = angle(cross2(lines[0], rays[0]) > 0 ? lines[0] : -1.0 * lines[0]);
    sweep = std::numbers::pi;
  } else if (lines.size() == 1) {
    segment(tip(-1.0 * lines[0]), tip(lines[0]));
    return true;
  } else if (rays.size() >= 2) {
    const bool ccw = cross2(rays[0], rays[1]) > 0;
    const Pt first = ccw ? rays[0] : rays[1], second = ccw ? rays[1] : rays[0];
    a0 = angle(first);
    sweep = std::atan2(cross2(first, second), dot(first, second));
  } else if (rays.size() == 1) {
    segment(c, tip(rays[0]));
    return true;
  } else {
    return false;
  }
  Attrs attrs = {{"d", sector_path(c, r, a0, a0 + sweep)}};
  for (const auto& kv : fill) attrs.push_back(kv);
  attrs.emplace_back("stroke", edge.color);
  attrs.emplace_back("stroke-width", num(edge.width));
  if (*edge.dash) attrs.emplace_back("stroke-dasharray", edge.dash);
  w.leaf("path", attrs);
  return true;
}

void label(Writer& w, Pt at, const std::string& s, double size, const std::string& anchor,
           const std::string& weight, const std::string& color, const Attrs& extra) {
  Attrs attrs = extra;
  for (auto kv : Attrs{{"x", num(at.x)},
                       {"y", num(at.y)},
                       {"font-size", num(size)},
                       {"font-family", kFont},
                       {"font-weight", weight},
                       {"text-anchor", anchor},
                       {"fill", color}})
    attrs.push_back(std::move(kv));
  w.text("text", attrs, s);
}

namespace {

// Where a label of width tw goes at distance gap from p in the direction v: its anchor and
// baseline (below p the text hangs from its top, above p it stands on it).
Pt beside(Pt p, Pt v, double gap, double size, std::string& anchor) {
  anchor = v.x > 0.35 ? "start" : v.x < -0.35 ? "end" : "middle";
  const double dy = v.y > 0.35 ? 0.8 * size : v.y < -0.35 ? -0.1 * size : 0.35 * size;
  return p + gap * v + Pt{0, dy};
}

double left_of(Pt at, const std::string& anchor, double tw) {
  return anchor == "start" ? at.x : anchor == "end" ? at.x - tw : at.x - tw / 2;
}

bool seg_meets_rect(Pt a, Pt b, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double ps[4] = {-dx, dx, -dy, dy};
  const double qs[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (ps[i] == 0) {
      if (qs[i] < 0) return false;
      continue;
    }
    const double t = qs[i] / ps[i];
    if (ps[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// The nearest point of r to p.
Pt nearest(const Rect& r, Pt p) {
  return {std::clamp(p.x, r.x0, r.x1), std::clamp(p.y, r.y0, r.y1)};
}

void write_label(Writer& w, const Placer::Result& r, const std::string& s, double size,
                 const std::string& weight, const std::string& color) {
  if (r.leader) {
    w.leaf("path", {{"class", "leader"},
                    {"d", polyline_path({r.from, r.to}, false)},
                    {"fill", "none"},
                    {"stroke", "#888"},
                    {"stroke-width", "0.8"}});
    w.leaf("circle", {{"class", "leader"},
                      {"cx", num(r.from.x)},
                      {"cy", num(r.from.y)},
                      {"r", "1.2"},
                      {"fill", "#888"}});
  }
  // A light box behind it keeps it readable over hatching, dark fills and thin strokes.
  const Rect box = text_rect(r.at, s, size, r.anchor, weight == "bold");
  w.leaf("rect", {{"class", "label-back"},
                  {"x", num(box.x0 - 2)},
                  {"y", num(box.y0 - 1)},
                  {"width", num(box.x1 - box.x0 + 4)},
                  {"height", num(box.y1 - box.y0 + 2)},
                  {"rx", "2"},
                  {"fill", "#fff"},
                  {"fill-opacity", "0.82"}});
  label(w, r.at, s, size, r.anchor, weight, color);
}

}  // namespace

Rect text_rect(Pt at, const std::string& s, double size, const std::string& anchor, bool bold) {
  const double tw = text_width(s, size, bold);
  const double left = left_of(at, anchor, tw);
  return {left, at.y - 0.76 * size, left + tw, at.y + 0.24 * size};
}

void Placer::ink_path(const std::string& d, bool filled, bool stroked) {
  std::vector<Pt> pts;
  bool closed = false;
  std::vector<Pt> run;
  auto flush = [&] {
    if (closed && run.size() >= 2) run.push_back(run.front());
    if (stroked)
      for (std::size_t i = 0; i + 1 < run.size(); ++i) segs_.push_back({run[i], run[i + 1]});
    run.clear();
    closed = false;
  };
  const char* c = d.c_str();
  std::size_t moves = 0;
  while (*c) {
    if (*c == 'M') {
      flush();
      ++moves;
      ++c;
    } else if (*c == 'L' || *c == ' ') {
      ++c;
    } else if (*c == 'Z') {
      closed = true;
      ++c;
    } else {
      char* end = nullptr;
      const double x = std::strtod(c, &end);
      if (end == c) {
        ++c;
        continue;
      }
      c = end;
      const double y = std::strtod(c, &end);
      if (end == c) break;
      c = end;
      run.push_back({x, y});
      pts.push_back({x, y});
    }
  }
  const bool was_closed = closed;
  flush();
  // An arrowhead: a small filled triangle.
  if (filled && was_closed && moves == 1 && pts.size() == 3) {
    double size = 0;
    for (const Pt& a : pts)
      for (const Pt& b : pts) size = std::max(size, norm(a - b));
    if (size <= 40) heads_.push_back(pts);
  }
}

void Placer::ink_circle(Pt c, double r) {
  if (r > 0 && r <= 12) marks_.push_back({c.x - r, c.y - r, c.x + r, c.y + r});
}

double Placer::cost(const Rect& box, const Rect& bounds,
                    const std::vector<std::size_t>& near) const {
  double c = 0;
  if (box.x0 < bounds.x0 || box.x1 > bounds.x1 || box.y0 < bounds.y0 || box.y1 > bounds.y1)
    c += 1e7;
  const Rect pad{box.x0 - 2, box.y0 - 2, box.x1 + 2, box.y1 + 2};
  for (const Rect& t : fixed_)
    if (pad.meets(t)) c += 1e5;
  for (const Rect& m : marks_)
    if (pad.meets(m)) c += 2e4;
  for (const auto& h : heads_) {
    Rect hb{1e300, 1e300, -1e300, -1e300};
    for (const Pt& q : h)
      hb = {std::min(hb.x0, q.x), std::min(hb.y0, q.y), std::max(hb.x1, q.x), std::max(hb.y1, q.y)};
    if (pad.meets(hb)) c += 3e4;
  }
  for (std::size_t i : near)
    if (seg_meets_rect(segs_[i].a, segs_[i].b, pad)) c += 400;
  return c;
}

Placer::Result Placer::request(const Request& r) {
  if (recording_) {
    requests_.push_back(r);
    return {};
  }
  if (next_ < results_.size()) return results_[next_++];
  return {};
}

void Placer::place() {
  recording_ = false;
  next_ = 0;
  results_.clear();
  constexpr double kPi = 3.14159265358979323846;
  for (const Request& r : requests_) {
    const Rect bounds = r.lo.x < r.hi.x && r.lo.y < r.hi.y
                            ? Rect{r.lo.x + 3, r.lo.y + 3, r.hi.x - 3, r.hi.y - 3}
                            : Rect{page_.x0 + 2, page_.y0 + 2, page_.x1 - 2, page_.y1 - 2};
    const Pt u = unit(r.u);
    const bool centred = u.x == 0 && u.y == 0;
    // The strokes within reach of every candidate (a large mesh holds many far away).
    const double reach = r.gap + 200 + text_width(r.text, r.size, r.bold);
    const Rect zone{r.p.x - reach, r.p.y - reach, r.p.x + reach, r.p.y + reach};
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < segs_.size(); ++i) {
      const Seg& s = segs_[i];
      const Rect sb{std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y), std::max(s.a.x, s.b.x),
                    std::max(s.a.y, s.b.y)};
      if (sb.x1 >= zone.x0 && sb.x0 <= zone.x1 && sb.y1 >= zone.y0 && sb.y0 <= zone.y1)
        near.push_back(i);
    }
    Result best;
    Rect best_box;
    double best_cost = 1e300;
    auto consider = [&](Pt v, double gap, double penalty) {
      Result res;
      if (centred && gap == 0) {
        res.anchor = "middle";
        res.at = r.p + Pt{0, 0.35 * r.size};
      } else {
        res.at = beside(r.p, v, gap, r.size, res.anchor);
      }
      const Rect box = text_rect(res.at, r.text, r.size, res.anchor, r.bold);
      const double c = cost(box, bounds, near) + penalty;
      if (c < best_cost) best_cost = c, best = res, best_box = box;
    };
    const double gap0 = centred ? 0 : r.gap;
    const Pt u0 = centred ? Pt{0, -1} : u;
    consider(u0, gap0, 0);
    for (const double extra : {0.0, 8.0, 18.0, 30.0, 46.0, 66.0, 90.0, 120.0, 160.0}) {
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * kPi * k / 24;
        const Pt v{std::cos(a) * u0.x - std::sin(a) * u0.y,
                   std::sin(a) * u0.x + std::cos(a) * u0.y};
        const double gap = std::max(gap0, centred ? 0.6 * r.size : 6.0) + extra;
        // Nearer and closer to the wished direction is better; a tie keeps the wish.
        consider(v, gap, 3 * extra + 25 * (1 - (v.x * u0.x + v.y * u0.y)) + 1);
      }
      if (best_cost < 1) break;
    }
    // A leader when the label ended up away from its point.
    const Pt q = nearest(best_box, r.p);
    if (norm(q - r.p) > std::max(gap0, 6.0) + 16) {
      best.leader = true;
      best.from = r.p + 5.0 * unit(q - r.p);
      best.to = q;
      segs_.push_back({best.from, best.to});
    }
    fixed_.push_back(best_box);
    results_.push_back(best);
  }
}

void label_beside(Writer& w, Pt p, Pt u, double gap, const std::string& s, double size,
                  const std::string& weight, const std::string& color, Pt lo, Pt hi) {
  if (Placer* placer = w.placer()) {
    const Placer::Result r = placer->request({p, unit(u), gap, size, weight == "bold", s, lo, hi});
    if (!placer->recording()) write_label(w, r, s, size, weight, color);
    return;
  }
  u = unit(u);
  const double tw = text_width(s, size, weight == "bold");
  auto place = [&](Pt v, std::string& anchor, double& left) {
    const Pt at = beside(p, v, gap, size, anchor);
    left = left_of(at, anchor, tw);
    return at;
  };
  auto fits = [&](double left) {
    return !(lo.x < hi.x) || (left >= lo.x + 4 && left + tw <= hi.x - 4);
  };
  std::string anchor;
  double left = 0;
  Pt at = place(u, anchor, left);
  if (!fits(left)) {
    // Mirrored to the other side first; shifted inside the bounds if that fails too.
    std::string anchor2;
    double left2 = 0;
    const Pt at2 = place({-u.x, u.y}, anchor2, left2);
    if (fits(left2)) {
      at = at2, anchor = anchor2;
    } else if (left + tw > hi.x - 4) {
      at.x -= left + tw - (hi.x - 4);
    } else {
      at.x += lo.x + 4 - left;
    }
  }
  if (lo.y < hi.y) at.y = std::clamp(at.y, lo.y + size, hi.y - 4);
  label(w, at, s, size, anchor, weight, color);
}

void label_near(Writer& w, Pt p, const std::string& s, double size, const std::string& weight,
                const std::string& color, Pt lo, Pt hi) {
  if (Placer* placer = w.placer()) {
    const Placer::Result r = placer->request({p, {0, 0}, 0, size, weight == "bold", s, lo, hi});
    if (!placer->recording()) write_label(w, r, s, size, weight, color);
    return;
  }
  label(w, p + Pt{0, 0.35 * size}, s, size, "middle", weight, color);
}

std::vector<std::string> wrap(const std::string& s, double max_w, double size) {
  std::vector<std::string> pieces;  // split after ", " and, for long pieces, at spaces
  std::size_t start = 0;
  // The next ", " outside brackets: a coordinate pair stays on one line.
  auto next_comma = [&](std::size_t from) {
    int depth = 0;
    for (std::size_t i = from; i + 1 < s.size(); ++i) {
      if (s[i] == '(' || s[i] == '[' || s[i] == '{') ++depth;
      if (s[i] == ')' || s[i] == ']' || s[i] == '}') --depth;
      if (depth <= 0 && s[i] == ',' && s[i + 1] == ' ') return i;
    }
    return std::string::npos;
  };
  while (start < s.size()) {
    std::size_t end = next_comma(start);
    end = end == std::string::npos ? s.size() : end + 2;
    const std::string piece = s.substr(start, end - start);
    if (text_width(piece, size) <= max_w) {
      pieces.push_back(piece);
    } else {
      // At spaces outside brackets; a bracketed word too wide alone at its own spaces.
      auto words = [](const std::string& t, bool outside) {
        std::vector<std::string> out;
        int depth = 0;
        std::size_t a = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
          if (t[i] == '(' || t[i] == '[' || t[i] == '{') ++depth;
          if (t[i] == ')' || t[i] == ']' || t[i] == '}') --depth;
          if (t[i] == ' ' && (!outside || depth <= 0)) {
            out.push_back(t.substr(a, i + 1 - a));
            a = i + 1;
          }
        }
        if (a < t.size()) out.push_back(t.substr(a));
        return out;
      };
      for (const std::string& word : words(piece, true)) {
        if (text_width(word, size) <= max_w) {
          pieces.push_back(word);
        } else {
          for (const std::string& part : words(word, false)) pieces.push_back(part);
        }
      }
    }
    start = end;
  }
  std::vector<std::string> lines;
  std::string line;
  bool content = false;  // the line holds more than its indentation
  for (const std::string& piece : pieces) {
    if (content && text_width(line + piece, size) > max_w) {
      while (!line.empty() && line.back() == ' ') line.pop_back();
      lines.push_back(line);
      line = "    ";
    }
    line += piece;
    content = true;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

double text_width(const std::string& s, double font_size, bool bold) {
  // Advance widths of DejaVu Sans in em, by code point (UTF-8 decoded, so "≤" counts once).
  auto advance = [](char32_t c) {
    if (c < 128) {
      static constexpr std::string_view kNarrow = "il.,:;'|!", kJ = "jI", kThin = "ftr ()[]{}/\\";
      static constexpr std::string_view k53 = "s*\"", k56 = "czJ", k60 = "kvxyL-";
      static constexpr std::string_view k64 = "abdeghnopqu0123456789?$_#FTYPS", k70 = "EZBKXV";
      static constexpr std::string_view k71 = "ACR", k77 = "UHND", k79 = "GOQ", k84 = "+=<>~^";
      const char ch = static_cast<char>(c);
      auto in = [ch](std::string_view set) { return set.find(ch) != std::string_view::npos; };
      if (in(kNarrow)) return 0.28;
      if (in(kJ)) return 0.30;
      if (in(kThin)) return 0.40;
      if (in(k53)) return 0.53;
      if (in(k56)) return 0.56;
      if (in(k60)) return 0.60;
      if (in(k64)) return 0.64;
      if (in(k70)) return 0.70;
      if (in(k71)) return 0.71;
      if (in(k77)) return 0.77;
      if (in(k79)) return 0.79;
      if (in(k84)) return 0.84;
      if (ch == 'w') return 0.82;
      if (ch == 'M') return 0.87;
      if (ch == 'm') return 0.98;
      if (ch == 'W') return 0.99;
      if (ch == '%') return 0.95;
      if (ch == '&') return 0.78;
      if (ch == '@') return 1.0;
      return 0.66;
    }
    switch (c) {
      case U'·':
        return 0.40;
      case U'θ':
        return 0.64;
      case U'ε':
        return 0.56;
      case U'…':
        return 1.0;
      default:
        return 0.84;  // ≤ ≥ ± − ≈ × → and the rest
    }
  };
  double em = 0;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const std::size_t n = b < 0x80 ? 1 : b < 0xE0 ? 2 : b < 0xF0 ? 3 : 4;
    char32_t c = n == 1 ? b : b & (0x7F >> n);
    for (std::size_t k = 1; k < n && i + k < s.size(); ++k)
      c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    em += advance(c);
    i += n;
  }
  return em * font_size * (bold ? 1.1 : 1.0);
}

}  // namespace polycone::picture::svg
