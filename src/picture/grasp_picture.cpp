// The picture of grasp synthesis (`polycone synth grasp ... --svg OUT`): planar, one frame
// per grasp of the best N, ranked, with epsilon and every candidate point; spatial, an
// orthographic view of the best grasp with the ranked list beside it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "polycone/contact/friction.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/picture/svg.hpp"
#include "svg_writer.hpp"

namespace polycone::picture {
namespace {

using svg::Pt;

constexpr double kFrameW = 330;
constexpr double kFrameH = 300;
constexpr double kMargin = 40;
constexpr double kTitleH = 40;

std::string eps_text(const GraspQuality& q) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", q.epsilon);
  return std::string("ε = ") + buf + (q.exact ? "" : " (~)");
}

// The fingers' colours (a finger and its contact region), by its place in the grasp.
constexpr const char* kFingerColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e",
                                          "#9467bd", "#8c564b", "#e377c2", "#17becf"};
constexpr std::size_t kFingerColourCount = sizeof kFingerColours / sizeof kFingerColours[0];

const char* finger_colour(std::size_t k) { return kFingerColours[k % kFingerColourCount]; }

const char* regions_word(const synthesis::GraspRegions& r) {
  return r.exact ? "maximal" : "guaranteed";
}

// The exact coordinates of a region's vertices, "x1 y1 x2 y2 ..".
std::string exact_vertices(const synthesis::FingerRegion& f) {
  std::string out;
  for (const auto& v : f.vertices)
    for (const auto& x : v) out.append(out.empty() ? "" : " ").append(x.get_str());
  return out;
}

std::string finger_list(const std::vector<std::size_t>& c) {
  std::string s;
  for (std::size_t i : c) s.append(s.empty() ? "" : ", ").append("c" + std::to_string(i));
  return s;
}

std::vector<Pt> outline_of(const io::SynthesisScene& s) {
  std::vector<Pt> out;
  for (const auto& v : s.outline)
    if (v.size() == 2) out.push_back({v[0].get_d(), v[1].get_d()});
  if (out.empty())
    if (const auto* poly = std::get_if<geometry::Polygon>(&s.object.body))
      for (const auto& v : poly->vertices) out.push_back({v[0].get_d(), v[1].get_d()});
  return out;
}

void grasp_frame(svg::Writer& w, double x0, double y0, const io::SynthesisScene& s,
                 const synthesis::Grasp& grasp, std::size_t rank, double font,
                 const synthesis::GraspRegions* regions) {
  const std::vector<Pt> body = outline_of(s);
  svg::Box box;
  for (Pt p : body) box.add(p);
  for (const auto& p : s.candidates.points) box.add({p[0].get_d(), p[1].get_d()});
  // Room for the normals (30 pixels) and the names around the object.
  const svg::Fit map = svg::fit_box(box.lo, box.hi, x0 + kMargin, y0 + kTitleH + 24,
                                    kFrameW - 2 * kMargin, kFrameH - kTitleH - 24 - kMargin);
  svg::Attrs group = {
      {"class", "grasp"},
      {"data-rank", std::to_string(rank + 1)},
      {"data-epsilon", svg::num(grasp.quality.epsilon, 6)},
      {"data-candidates", finger_list(grasp.candidates)},
      {"data-map", svg::num(map.scale, 9) + " " + svg::num(map.tx, 9) + " " + svg::num(map.ty, 9)}};
  if (regions) group.emplace_back("data-regions", regions_word(*regions));
  w.open("g", group);
  svg::frame_box(w, x0, y0, kFrameW, kFrameH,
                 "rank " + std::to_string(rank + 1) + ": " + eps_text(grasp.quality), font);
  if (regions)
    svg::label(w, {x0 + 12, y0 + kFrameH - 12}, std::string("regions ") + regions_word(*regions),
               font, "start", "normal", "#333", {{"class", "regions-label"}});
  std::vector<Pt> q;
  q.reserve(body.size());
  for (Pt p : body) q.push_back(map(p));
  if (q.size() >= 3)
    w.leaf("path", {{"class", "part"},
                    {"d", svg::polyline_path(q, true)},
                    {"fill", "#e4e4e4"},
                    {"stroke", "#222"},
                    {"stroke-width", "1.5"}});
  for (const auto& p : s.candidates.points) {
    const Pt c = map({p[0].get_d(), p[1].get_d()});
    w.leaf("circle", {{"class", "candidate"},
                      {"cx", svg::num(c.x)},
                      {"cy", svg::num(c.y)},
                      {"r", "2.4"},
                      {"fill", "#888"}});
  }
  // Each finger's contact region (--regions): a thick segment along its edge, in the finger's
  // colour, under the fingers; a region of one vertex (a corner) draws nothing more.
  if (regions)
    for (std::size_t k = 0; k < regions->fingers.size(); ++k) {
      const synthesis::FingerRegion& f = regions->fingers[k];
      if (f.vertices.size() != 2) continue;
      std::vector<Pt> ends;
      for (const auto& v : f.vertices) ends.push_back(map({v[0].get_d(), v[1].get_d()}));
      w.leaf("path", {{"class", "region"},
                      {"data-candidate", std::to_string(f.candidate)},
                      {"data-vertices", exact_vertices(f)},
                      {"d", svg::polyline_path(ends, false)},
                      {"fill", "none"},
                      {"stroke", finger_colour(k)},
                      {"stroke-width", "7"},
                      {"stroke-opacity", "0.8"},
                      {"stroke-linecap", "butt"}});
    }
  const Scene g = synthesis::grasp_scene(s.base, s.candidates, grasp.candidates);
  const Pt lo{x0 + 6, y0 + kTitleH - 8}, hi{x0 + kFrameW - 6, y0 + kFrameH - 6};
  for (std::size_t k = 0; k < g.contacts.size(); ++k) {
    const Contact& c = g.contacts[k];
    const Pt p = map({c.point[0].get_d(), c.point[1].get_d()});
    w.open(
        "g",
        {{"class", "finger"}, {"data-x", c.point[0].get_str()}, {"data-y", c.point[1].get_str()}});
    Pt mean{0, 0};
    for (const auto& n : c.normals) {
      const Pt d = svg::unit({n[0].get_d(), -n[1].get_d()});
      mean = mean + d;
      if (c.friction && sgn(*c.friction) > 0) {
        std::vector<Pt> edges;  // the forces on the body: -(n +- mu t), y up
        for (const auto& e : friction_edges(Space::planar, n, *c.friction, 2))
          edges.push_back({-e[0].get_d(), -e[1].get_d()});
        svg::cone_sector(w, p, 26, edges, {}, {{"fill", "#eeeeee"}}, {"#666", 1.1, "2 3"});
      }
      svg::arrow(w, p, p + 30.0 * d, {"#000", 1.6, ""}, false, 8);
    }
    w.leaf("circle", {{"cx", svg::num(p.x)},
                      {"cy", svg::num(p.y)},
                      {"r", "5"},
                      {"fill", regions ? finger_colour(k) : "#000"}});
    Pt u = svg::unit(-1.0 * mean);
    if (svg::norm(u) == 0) u = {-0.7, 0.7};
    const std::size_t index = k < grasp.candidates.size() ? grasp.candidates[k] : k;
    svg::label_beside(w, p, u, 14, "c" + std::to_string(index), font, "bold", "#000", lo, hi);
    w.close();
  }
  w.close();
}

// The header's lines under the title: the counts, then the legend, wrapped to the width.
std::vector<std::string> header_lines(const io::SynthesisScene& s,
                                      const synthesis::GraspSynthesis& g, std::size_t n,
                                      double width, double font, bool regions) {
  std::ostringstream counts;
  counts << (g.complete ? "" : "so far ") << g.closed << " of " << g.subsets.get_str() << " "
         << g.fingers << "-finger subsets hold";
  if (n == 1) counts << "; the best drawn, with its Ferrari-Canny ε";
  if (n > 1) counts << "; the best " << n << " drawn, ranked by the Ferrari-Canny ε";
  std::vector<std::string> lines = svg::wrap(counts.str(), width - 32, font);
  for (const std::string& l :
       svg::wrap("grey dots: the " + std::to_string(s.candidates.points.size()) +
                     " candidates c0, c1, .. (numbered as the report does); black: the fingers "
                     "with their normals" +
                     (g.friction ? ", and their friction cones" : ""),
                 width - 32, font))
    lines.push_back(l);
  if (regions)
    for (const std::string& l :
         svg::wrap("coloured bars: each finger's independent contact region (every choice of "
                   "one point in each still closes; \"maximal\": no region can grow a step on "
                   "the grid, \"guaranteed\": maybe not the largest); fingers coloured alike",
                   width - 32, font))
      lines.push_back(l);
  return lines;
}

double planar_width(std::size_t n) {
  const std::size_t cols = std::max<std::size_t>(1, std::min<std::size_t>(n, 3));
  return std::max(static_cast<double>(cols) * kFrameW, 660.0);
}

double header_height(std::size_t lines, double font) {
  return 44 + 1.3 * font * static_cast<double>(lines);
}

void draw_planar(std::ostream& out, const io::SynthesisScene& s, const synthesis::GraspSynthesis& g,
                 std::size_t n, const std::string& title, double font, svg::Placer* placer,
                 const std::vector<synthesis::GraspRegions>& regions) {
  const std::size_t cols = std::max<std::size_t>(1, std::min<std::size_t>(n, 3));
  const std::size_t rows = std::max<std::size_t>(1, (n + cols - 1) / cols);
  const double width = planar_width(n);
  const std::vector<std::string> lines = header_lines(s, g, n, width, font, !regions.empty());
  const std::vector<std::string> titles = svg::wrap(title, width - 32, 1.25 * font);
  const double top = header_height(lines.size(), font) +
                     1.3 * 1.25 * font * static_cast<double>(titles.size() - 1);
  const double height = static_cast<double>(rows) * kFrameH + top;
  if (placer) placer->set_page(width, height);
  svg::Writer w(out, placer);
  svg::open_svg(w, width, height);
  w.text("title", {}, title);
  w.text("desc", {},
         "polycone synth grasp: the best grasps, ranked by epsilon, and the candidates");
  w.leaf("rect", {{"width", svg::num(width)}, {"height", svg::num(height)}, {"fill", "#fff"}});
  double y = 30;
  for (const std::string& t : titles) {
    svg::label(w, {16, y}, t, 1.25 * font, "start", "bold", "#000", {{"class", "title"}});
    y += 1.3 * 1.25 * font;
  }
  for (const std::string& l : lines) {
    svg::label(w, {16, y}, l, font, "start", "normal", "#333", {{"class", "verdict"}});
    y += 1.3 * font;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t row = k / cols, col = k % cols;
    grasp_frame(w, static_cast<double>(col) * kFrameW, top + static_cast<double>(row) * kFrameH, s,
                g.grasps[k], k, font, k < regions.size() ? &regions[k] : nullptr);
  }
  w.finish();
}

void spatial_grasps(std::ostream& out, const io::SynthesisScene& s,
                    const synthesis::GraspSynthesis& g, const std::string& title,
                    const SvgOptions& options,
                    const std::vector<synthesis::GraspRegions>& regions) {
  SpatialPicture p;
  p.title = title;
  if (const auto* m = std::get_if<geometry::Polyhedron>(&s.object.body))
    p.bodies.push_back({m, s.object.name, "part"});
  p.points = s.candidates.points;
  if (!g.grasps.empty()) {
    p.contacts = synthesis::grasp_scene(s.base, s.candidates, g.grasps[0].candidates).contacts;
    for (std::size_t k = 0; k < p.contacts.size(); ++k)
      p.contacts[k].name = "c" + std::to_string(g.grasps[0].candidates[k]);
  }
  p.panel.push_back("# Grasps");
  p.panel.push_back(std::to_string(g.closed) + " of " + g.subsets.get_str() + " " +
                    std::to_string(g.fingers) + "-finger subsets hold" +
                    (g.complete ? "" : " (so far)"));
  if (!regions.empty()) {
    std::size_t drawn = 0;
    for (std::size_t k = 0; k < regions[0].fingers.size(); ++k) {
      const synthesis::FingerRegion& f = regions[0].fingers[k];
      if (f.vertices.size() < 3) continue;
      p.regions.push_back({f.candidate, f.vertices, finger_colour(k)});
      ++drawn;
    }
    p.panel.push_back(std::string("# Contact regions: ") + regions_word(regions[0]));
    p.panel.push_back(
        std::to_string(drawn) + " of " + std::to_string(regions[0].fingers.size()) +
        " fingers' independent regions, coloured triangles (every choice of one point in each "
        "still closes; grid 1/" +
        std::to_string(regions[0].steps) + "; " +
        (regions[0].exact ? "maximal: none can grow a step" : "guaranteed: maybe not the largest") +
        ")");
  }
  if (!g.grasps.empty()) p.panel.push_back("# Ranked (the best drawn)");
  for (std::size_t k = 0; k < g.grasps.size() && k < 12; ++k)
    p.panel.push_back(std::to_string(k + 1) + ". " + eps_text(g.grasps[k].quality) + ": " +
                      finger_list(g.grasps[k].candidates));
  if (g.grasps.size() > 12) p.panel.push_back("... " + std::to_string(g.grasps.size()) + " in all");
  p.panel.push_back("# Legend");
  p.panel.push_back("grey dots: the " + std::to_string(s.candidates.points.size()) +
                    " candidates; black: the best grasp's fingers and normals");
  write_spatial_svg(out, p, options);
}

}  // namespace

void write_grasps_svg(std::ostream& out, const io::SynthesisScene& s,
                      const synthesis::GraspSynthesis& g, std::size_t frames,
                      const SvgOptions& options,
                      const std::vector<synthesis::GraspRegions>& regions) {
  const std::string title = !options.title.empty() ? options.title
                            : !s.base.name.empty() ? s.base.name
                                                   : "grasps";
  if (s.base.space != Space::planar) return spatial_grasps(out, s, g, title, options, regions);
  const double font = std::max(12.0, options.font_size);
  const std::size_t n = std::min(frames, g.grasps.size());
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg::Placer placer;
  {
    std::ostringstream scratch;
    draw_planar(scratch, s, g, n, title, font, &placer, regions);
  }
  placer.place();
  draw_planar(out, s, g, n, title, font, &placer, regions);
}

}  // namespace polycone::picture
