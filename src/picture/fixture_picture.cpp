// The picture of a part's fixtures (`polycone synth fixture ... --svg OUT`): one frame per
// design, best first.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "polycone/picture/svg.hpp"
#include "svg_writer.hpp"

namespace polycone::picture {

namespace {

using svg::Pt;

constexpr double kFrameW = 380;
constexpr double kFrameH = 340;
constexpr double kMargin = 26;
constexpr double kTitleH = 40;

Pt at(const synthesis::FixturePoint& p) { return {p[0].value, p[1].value}; }

void frame(svg::Writer& w, double x0, double y0, const geometry::Polygon& part,
           const synthesis::FixtureSynthesis& f, std::size_t rank, double font) {
  const synthesis::Fixture& x = f.fixtures[rank];
  const double c = x.cos.value, s = x.sin.value;
  const Pt t = at(x.translation);
  std::vector<Pt> poly;
  for (const auto& v : part.vertices) {
    const double px = v[0].get_d(), py = v[1].get_d();
    poly.push_back(Pt{c * px - s * py, s * px + c * py} + t);
  }
  const double pitch = f.pitch.get_d(), radius = f.radius.get_d();
  std::vector<Pt> locators;
  for (const auto& l : x.locators) locators.push_back({l[0].get_d() * pitch, l[1].get_d() * pitch});
  // The box: the part and the locators, with a pitch around them.
  svg::Box box;
  for (const auto& list : {poly, locators})
    for (Pt p : list) box.add(p);
  const Pt lo = box.lo - Pt{pitch, pitch}, hi = box.hi + Pt{pitch, pitch};
  const svg::Fit map = svg::fit_box(lo, hi, x0 + kMargin, y0 + kTitleH, kFrameW - 2 * kMargin,
                                    kFrameH - kTitleH - kMargin);
  const double sc = map.scale;
  w.open("g", {{"class", "fixture"},
               {"data-rank", std::to_string(rank + 1)},
               {"data-quality", svg::num(x.quality.epsilon, 6)}});
  std::ostringstream title;
  title.precision(4);
  title << rank + 1 << ". epsilon " << x.quality.epsilon << ", clamp on edge " << x.edges[3];
  svg::frame_box(w, x0, y0, kFrameW, kFrameH, title.str(), font);
  // The lattice's holes.
  w.open("g", {{"class", "lattice"}});
  for (long i = static_cast<long>(std::ceil(lo.x / pitch)); i * pitch <= hi.x; ++i)
    for (long j = static_cast<long>(std::ceil(lo.y / pitch)); j * pitch <= hi.y; ++j) {
      const Pt p = map({double(i) * pitch, double(j) * pitch});
      w.leaf("circle",
             {{"cx", svg::num(p.x)}, {"cy", svg::num(p.y)}, {"r", "1.6"}, {"fill", "#aaa"}});
    }
  w.close();
  std::vector<Pt> q;
  q.reserve(poly.size());
  for (Pt p : poly) q.push_back(map(p));
  w.leaf("path", {{"class", "part"},
                  {"d", svg::polyline_path(q, true)},
                  {"fill", "#d9d9d9"},
                  {"stroke", "#333"},
                  {"stroke-width", "1.5"}});
  for (std::size_t k = 0; k < 3; ++k) {
    const Pt p = map(locators[k]);
    w.leaf("circle", {{"class", "locator"},
                      {"data-i", x.locators[k][0].get_str()},
                      {"data-j", x.locators[k][1].get_str()},
                      {"cx", svg::num(p.x)},
                      {"cy", svg::num(p.y)},
                      {"r", svg::num(std::max(sc * radius, 4.0))},
                      {"fill", "#333"}});
  }
  const Pt s0 = map(at(x.clamp_segment[0])), s1 = map(at(x.clamp_segment[1]));
  w.leaf("path", {{"class", "clamp-segment"},
                  {"d", svg::polyline_path({s0, s1}, false)},
                  {"stroke", "#000"},
                  {"stroke-width", "5"},
                  {"stroke-opacity", "0.35"},
                  {"fill", "none"}});
  const Pt cp = map(at(x.contacts[3].point));
  const Pt n = svg::unit({x.contacts[3].normal[0].value, -x.contacts[3].normal[1].value});
  w.open("g", {{"class", "clamp"}});
  svg::arrow(w, cp + 40.0 * n, cp, svg::Stroke{"#000", 2.5, ""});
  w.close();
  w.close();
}

}  // namespace

void write_fixtures_svg(std::ostream& out, const geometry::Polygon& part,
                        const synthesis::FixtureSynthesis& f, const std::string& title,
                        std::size_t frames) {
  const std::size_t n = std::min(frames, f.fixtures.size());
  const std::size_t cols = std::max<std::size_t>(1, std::min<std::size_t>(n, 3));
  const std::size_t rows = std::max<std::size_t>(1, (n + cols - 1) / cols);
  const double width = static_cast<double>(cols) * kFrameW;
  const double height = static_cast<double>(rows) * kFrameH + 56;
  const double font = 13;
  svg::Writer w(out);
  svg::open_svg(w, width, height);
  w.text("title", {}, title);
  w.text("desc", {}, "polycone synth fixture: the best fixtures, three locators and a clamp");
  w.leaf("rect", {{"width", svg::num(width)}, {"height", svg::num(height)}, {"fill", "#fff"}});
  std::ostringstream head;
  head << title << ": " << f.fixtures.size() << " fixtures (lattice pitch " << f.pitch.get_str()
       << ", locator radius " << f.radius.get_str() << ")"
       << (n < f.fixtures.size() ? ", the best " + std::to_string(n) + " drawn" : "");
  svg::label(w, {16, 34}, head.str(), 1.25 * font, "start", "bold", "#000", {{"class", "verdict"}});
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t row = k / cols, col = k % cols;
    frame(w, static_cast<double>(col) * kFrameW, 56 + static_cast<double>(row) * kFrameH, part, f,
          k, font);
  }
  w.finish();
}

}  // namespace polycone::picture
