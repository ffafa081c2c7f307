#include "svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>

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
  indent();
  out_ << '<' << tag;
  write_attrs(out_, attrs);
  out_ << "/>\n";
}

void Writer::text(const std::string& tag, const Attrs& attrs, const std::string& content) {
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

void label_beside(Writer& w, Pt p, Pt u, double gap, const std::string& s, double size,
                  const std::string& weight, const std::string& color, Pt lo, Pt hi) {
  u = unit(u);
  const double tw = text_width(s, size);
  auto place = [&](Pt v, std::string& anchor, double& left) {
    anchor = v.x > 0.35 ? "start" : v.x < -0.35 ? "end" : "middle";
    // The baseline: below p the text hangs from its top, above p it stands on it.
    const double dy = v.y > 0.35 ? 0.8 * size : v.y < -0.35 ? -0.1 * size : 0.35 * size;
    const Pt at = p + gap * v + Pt{0, dy};
    left = anchor == "start" ? at.x : anchor == "end" ? at.x - tw : at.x - tw / 2;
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

std::vector<std::string> wrap(const std::string& s, double max_w, double size) {
  std::vector<std::string> pieces;  // split after ", " and, for long pieces, at spaces
  std::size_t start = 0;
  while (start < s.size()) {
    std::size_t end = s.find(", ", start);
    end = end == std::string::npos ? s.size() : end + 2;
    const std::string piece = s.substr(start, end - start);
    if (text_width(piece, size) <= max_w) {
      pieces.push_back(piece);
    } else {
      for (std::size_t a = 0; a < piece.size();) {
        std::size_t b = piece.find(' ', a);
        b = b == std::string::npos ? piece.size() : b + 1;
        pieces.push_back(piece.substr(a, b - a));
        a = b;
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

double text_width(const std::string& s, double font_size) {
  // Count code points, not bytes, so that a UTF-8 "≤" counts once.
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return 0.6 * font_size * static_cast<double>(n);
}

}  // namespace polycone::picture::svg
