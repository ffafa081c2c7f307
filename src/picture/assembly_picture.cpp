// The picture of a planar disassembly (`polycone assembly FILE --svg OUT`): one frame for the
// assembly, then one per step.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <utility>
#include <variant>

#include "polycone/core/errors.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/picture/svg.hpp"
#include "svg_writer.hpp"

namespace polycone::picture {

using assembly::Assembly;
using assembly::AssemblyPlan;
using assembly::PartSet;

namespace {

using svg::Pt;

constexpr double kFrameW = 440;
constexpr double kFrameH = 340;
constexpr double kMargin = 28;
constexpr double kTitleH = 44;

// The outlines of a part's polygons, moved by `shift`.
std::vector<std::vector<Pt>> outline(const Assembly& a, std::size_t i, Pt shift) {
  std::vector<std::vector<Pt>> out;
  for (const geometry::Shape& s : a.parts[i].shapes) {
    std::vector<Pt> pts;
    for (const auto& v : std::get<geometry::Polygon>(s.body).vertices)
      pts.push_back({v[0].get_d() + shift.x, v[1].get_d() + shift.y});
    out.push_back(std::move(pts));
  }
  return out;
}

// Where a part's name goes: the centroid of the largest triangle of its polygons'
// triangulations, inside the part however concave it is (scene coordinates).
Pt label_point(const Assembly& a, std::size_t i) {
  Pt best{0, 0};
  double best_area = -1;
  for (const geometry::Shape& s : a.parts[i].shapes) {
    const auto& v = std::get<geometry::Polygon>(s.body).vertices;
    for (const auto& t : geometry::triangulate(std::get<geometry::Polygon>(s.body))) {
      const Pt p0{v[t[0]][0].get_d(), v[t[0]][1].get_d()};
      const Pt p1{v[t[1]][0].get_d(), v[t[1]][1].get_d()};
      const Pt p2{v[t[2]][0].get_d(), v[t[2]][1].get_d()};
      const double area = cross2(p1 - p0, p2 - p0);
      if (area > best_area) {
        best_area = area;
        best = (1.0 / 3.0) * (p0 + p1 + p2);
      }
    }
  }
  return best;
}

// The parts of a step's `from` that its removed parts touch (a pair with contacts).
PartSet touched_by(const AssemblyPlan& plan, const assembly::Step& st) {
  PartSet out;
  auto in = [](const PartSet& s, std::size_t i) {
    return std::find(s.begin(), s.end(), i) != s.end();
  };
  for (const auto& p : plan.relations.pairs) {
    if (p.contacts.empty()) continue;
    if (in(st.remove, p.a) && in(st.from, p.b) && !in(out, p.b)) out.push_back(p.b);
    if (in(st.remove, p.b) && in(st.from, p.a) && !in(out, p.a)) out.push_back(p.a);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Drawn {
  std::size_t part;
  std::vector<std::vector<Pt>> pts;  ///< polygons, scene coordinates
  const char* role;                  ///< "from", "fixed", "remove", "ghost"
  Pt at;                             ///< where its name goes, scene coordinates
};

// The bounding box of the drawn parts, scene coordinates.
svg::Box bounds(const std::vector<Drawn>& parts) {
  svg::Box box;
  for (const Drawn& d : parts)
    for (const auto& poly : d.pts)
      for (Pt p : poly) box.add(p);
  return box;
}

// One frame at (x0, y0): the drawn parts fitted into it, and the arrow of the step.
void frame(svg::Writer& w, double x0, double y0, const Assembly& a, const std::vector<Drawn>& parts,
           const std::string& title, const Vector* direction, std::size_t step, double font) {
  const svg::Box box = bounds(parts);
  const svg::Fit map = svg::fit_box(box.lo, box.hi, x0 + kMargin, y0 + kTitleH,
                                    kFrameW - 2 * kMargin, kFrameH - kTitleH - kMargin);
  svg::Attrs attrs{{"class", "frame"}, {"data-step", std::to_string(step)}};
  if (direction) {
    std::string d;
    for (const Integer& x : *direction) d += (d.empty() ? "" : " ") + x.get_str();
    attrs.push_back({"data-direction", d});
  }
  w.open("g", attrs);
  svg::frame_box(w, x0, y0, kFrameW, kFrameH, title, font);
  struct Name {
    Pt at;
    std::string text;
    bool dark;  // on the moved part's dark fill
  };
  std::vector<Name> names;  // written after the arrow, placed clear of it
  Pt ghost_c{0, 0}, moved_c{0, 0};
  std::size_t ghosts = 0, moved = 0;
  for (const Drawn& d : parts) {
    std::string path;
    for (const auto& poly : d.pts) {
      std::vector<Pt> q;
      q.reserve(poly.size());
      for (Pt p : poly) q.push_back(map(p));
      path += (path.empty() ? "" : " ") + svg::polyline_path(q, true);
    }
    const Pt c = map(d.at);
    const std::string role = d.role;
    std::string fill = "#d9d9d9", stroke = "#333", dash;
    if (role == "fixed") fill = "url(#fixed-hatch)";
    if (role == "touch") fill = "#f7d9a8";  // touched by the parts the step removes
    if (role == "fixed-touch") fill = "url(#touch-hatch)";
    if (role == "remove") fill = "#8c8c8c";
    if (role == "ghost") fill = "none", stroke = "#666", dash = "5 4";
    const bool touch = role == "touch" || role == "fixed-touch";
    const std::string base = role == "touch" ? "from" : role == "fixed-touch" ? "fixed" : role;
    svg::Attrs pa{{"class", "part"},      {"data-name", a.parts[d.part].name},
                  {"data-role", base},    {"d", path},
                  {"fill", fill},         {"stroke", stroke},
                  {"stroke-width", "1.5"}};
    if (touch) pa.push_back({"data-touch", "true"});  // touched by the removed parts
    if (!dash.empty()) pa.push_back({"stroke-dasharray", dash});
    w.leaf("path", pa);
    if (role != "ghost") names.push_back({c, a.parts[d.part].name, role == "remove"});
    if (role == "ghost") ghost_c = ghost_c + c, ++ghosts;
    if (role == "remove") moved_c = moved_c + c, ++moved;
  }
  if (direction && ghosts > 0 && moved > 0) {
    const Pt from = (1.0 / static_cast<double>(ghosts)) * ghost_c;
    Pt to = (1.0 / static_cast<double>(moved)) * moved_c;
    // The head stops short of the moved part's name, which sits where the arrow ends.
    const Pt u = svg::unit(to - from);
    double half_w = 0;
    for (const Name& n : names)
      if (n.dark && svg::norm(n.at - to) < 1e-6)
        half_w = std::max(half_w, svg::text_width(n.text, 0.9 * font) / 2);
    if (half_w > 0) {
      const double half_h = 0.6 * font;
      const double exit = std::min(std::abs(u.x) > 1e-9 ? half_w / std::abs(u.x) : 1e9,
                                   std::abs(u.y) > 1e-9 ? half_h / std::abs(u.y) : 1e9);
      if (svg::norm(to - from) > exit + 30) to = to - (exit + 6) * u;
    }
    w.open("g", {{"class", "direction-arrow"}});
    svg::arrow(w, from, to, svg::Stroke{"#000", 2.2, ""});
    w.close();
  }
  // Inside the frame, under its title, on a light box (readable on the moved part's dark
  // fill too).
  const Pt lo{x0 + 4, y0 + 34}, hi{x0 + kFrameW - 4, y0 + kFrameH - 4};
  for (const Name& n : names)
    svg::label_near(w, n.at, n.text, 0.9 * font, "normal", "#000", lo, hi);
  w.close();
}

void draw_assembly(std::ostream& out, const Assembly& a, const AssemblyPlan& plan,
                   const SvgOptions& options, svg::Placer* placer, double width, double height,
                   double font) {
  const auto& steps = plan.sequence.steps;
  const std::size_t cols = std::min<std::size_t>(steps.size() + 1, 3);
  svg::Writer w(out, placer);
  svg::open_svg(w, width, height);
  const std::string title = !options.title.empty() ? options.title
                            : !a.name.empty()      ? a.name
                                                   : "planar assembly";
  w.text("title", {}, title);
  w.text("desc", {}, "polycone assembly: the parts, then each step of the disassembly");
  w.open("defs");
  svg::hatch_pattern(w, "fixed-hatch", "#8a8a8a", -45);
  svg::hatch_pattern(w, "touch-hatch", "#d08a2a", -45);
  w.close();
  w.leaf("rect", {{"width", svg::num(width)}, {"height", svg::num(height)}, {"fill", "#fff"}});
  const std::string verdict = plan.sequence.disassemblable
                                  ? "disassemblable in " + std::to_string(steps.size()) + " steps"
                              : plan.sequence.decided ? "not disassemblable by translations"
                                                      : "no sequence found (undetermined)";
  const std::string legend = steps.empty() ? "" : " (orange: touched)";
  svg::label(w, {16, 36}, title + ": " + verdict + legend, 1.3 * font, "start", "bold", "#000",
             {{"class", "verdict"},
              {"data-disassemblable", plan.sequence.disassemblable ? "true" : "false"}});
  // Frame 0: the whole assembly.
  std::vector<Drawn> all;
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    all.push_back(
        {i, outline(a, i, {0, 0}), a.parts[i].fixed ? "fixed" : "from", label_point(a, i)});
  frame(w, 0, 60, a, all, "the assembly", nullptr, 0, font);
  // The size of a step's move: the assembly's diagonal, so the moved set clears the rest.
  const auto [lo, hi] = bounds(all);
  const double reach = 0.6 * svg::norm(hi - lo);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto& st = steps[k];
    const std::vector<double> d = svg::direction(st.direction);
    const Pt u = svg::unit({d[0], d[1]});
    const PartSet touched = touched_by(plan, st);
    std::vector<Drawn> parts;
    for (std::size_t i : st.from) {
      const bool touch = std::find(touched.begin(), touched.end(), i) != touched.end();
      parts.push_back(
          {i, outline(a, i, {0, 0}),
           a.parts[i].fixed ? (touch ? "fixed-touch" : "fixed") : (touch ? "touch" : "from"),
           label_point(a, i)});
    }
    for (std::size_t i : st.remove)
      parts.push_back({i, outline(a, i, {0, 0}), "ghost", label_point(a, i)});
    for (std::size_t i : st.remove)
      parts.push_back({i, outline(a, i, reach * u), "remove", label_point(a, i) + reach * u});
    std::string dir;
    for (const Integer& x : st.direction) dir += (dir.empty() ? "" : ", ") + x.get_str();
    const std::string t = "step " + std::to_string(k + 1) + ": " +
                          assembly::set_text(a, st.remove) + " along (" + dir + ")";
    const std::size_t f = k + 1;
    const std::size_t row = f / cols;  // whole rows of frames above this one
    frame(w, static_cast<double>(f % cols) * kFrameW, 60 + static_cast<double>(row) * kFrameH, a,
          parts, t, &st.direction, k + 1, font);
  }
  w.finish();
}

}  // namespace

namespace {

// A spatial assembly: one orthographic view of every part, an arrow per step from the
// middle of what it removes along its direction, and the steps in the panel.
void spatial_assembly_svg(std::ostream& out, const Assembly& a, const AssemblyPlan& plan,
                          const SvgOptions& options) {
  SpatialPicture p;
  const std::string name = !options.title.empty() ? options.title
                           : !a.name.empty()      ? a.name
                                                  : "spatial assembly";
  const auto& seq = plan.sequence;
  p.title = name;
  for (const assembly::Part& part : a.parts)
    for (const geometry::Shape& s : part.shapes)
      if (const auto* m = std::get_if<geometry::Polyhedron>(&s.body))
        p.bodies.push_back(
            {m, &s == &part.shapes.front() ? part.name : "", part.fixed ? "fixed" : "part"});
  p.panel.push_back("# Verdict");
  p.panel.push_back(seq.disassemblable
                        ? "disassemblable in " + std::to_string(seq.steps.size()) + " steps"
                    : seq.decided ? "not disassemblable by translations"
                                  : "no sequence found (undetermined)");
  if (!seq.steps.empty()) p.panel.push_back("# Steps (blue arrows)");
  for (std::size_t k = 0; k < seq.steps.size(); ++k) {
    const auto& st = seq.steps[k];
    std::string dir;
    for (const Integer& x : st.direction) dir += (dir.empty() ? "" : ", ") + x.get_str();
    const PartSet touched = touched_by(plan, st);
    p.panel.push_back(std::to_string(k + 1) + ": " + assembly::set_text(a, st.remove) + " along (" +
                      dir + ")" +
                      (touched.empty() ? "" : ", touching " + assembly::set_text(a, touched)));
    std::vector<Rational> mid = {0, 0, 0};
    long n = 0;
    for (std::size_t i : st.remove)
      for (const geometry::Shape& s : a.parts[i].shapes)
        if (const auto* m = std::get_if<geometry::Polyhedron>(&s.body))
          for (const auto& v : m->vertices) {
            for (std::size_t c = 0; c < 3; ++c) mid[c] += v[c];
            ++n;
          }
    if (n > 0)
      for (Rational& x : mid) x /= n;
    const std::vector<double> d = svg::direction(st.direction);
    p.arrows.push_back({mid, {d[0], d[1], d[2]}, std::to_string(k + 1)});
  }
  p.panel.push_back("# Legend");
  p.panel.push_back("fixed parts light and see-through; orthographic view, hidden edges dashed");
  write_spatial_svg(out, p, options);
}

}  // namespace

void write_assembly_svg(std::ostream& out, const Assembly& a, const AssemblyPlan& plan,
                        const SvgOptions& options) {
  if (a.space != Space::planar) return spatial_assembly_svg(out, a, plan, options);
  const double font = std::max(12.0, options.font_size);
  const std::size_t frames = plan.sequence.steps.size() + 1;
  const std::size_t cols = std::min<std::size_t>(frames, 3);
  const std::size_t rows = (frames + cols - 1) / cols;
  const double width = static_cast<double>(cols) * kFrameW;
  const double height = static_cast<double>(rows) * kFrameH + 60;
  // Twice: the first pass notes the ink and the names asked for, the second writes them
  // where the placer put them.
  svg::Placer placer;
  placer.set_page(width, height);
  {
    std::ostringstream scratch;
    draw_assembly(scratch, a, plan, options, &placer, width, height, font);
  }
  placer.place();
  draw_assembly(out, a, plan, options, &placer, width, height, font);
}

}  // namespace polycone::picture
