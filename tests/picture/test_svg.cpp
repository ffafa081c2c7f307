// The SVG writers of polycone/picture/svg.hpp: contracts (what throws), structure, and the
// degenerate inputs that must still give a finite picture (no NaN or inf in any number).
// Well-formedness, counts against the analysis and rendering are checked on the CLI's
// output by check_svg.py.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "polycone/core/errors.hpp"
#include "polycone/picture/svg.hpp"

namespace polycone {
namespace {

std::vector<Rational> q(std::initializer_list<Rational> xs) { return xs; }

Contact contact(std::vector<Rational> x, std::vector<std::vector<Rational>> normals,
                Combine combine = Combine::all) {
  Contact c;
  c.point = std::move(x);
  c.normals = std::move(normals);
  c.combine = combine;
  return c;
}

Scene fig5() {
  Scene s;
  s.name = "Fig. 5";
  s.contacts = {contact(q({1, 1}), {q({0, 1})}),
                contact(q({-2, 0}), {q({-1, 1}), q({-1, -1})}, Combine::any),
                contact(q({0, -1}), {q({0, -1})}), contact(q({2, -1}), {q({0, -1})})};
  return s;
}

std::string scene_svg(const Scene& s, const picture::SvgOptions& o = {}) {
  std::ostringstream out;
  picture::write_scene_svg(out, s, analyze(s), o);
  return out.str();
}

std::string cone_svg(const Cone& c) {
  std::ostringstream out;
  picture::write_cone_svg(out, c, "test");
  return out.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every number is finite: num() would write a non-finite one as 0, but the picture would
// then be wrong, so the degenerate cases are handled before and nothing of the kind shows.
void expect_finite(const std::string& svg) {
  EXPECT_EQ(count(svg, "nan"), 0u);
  EXPECT_EQ(count(svg, "inf"), 0u);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(SceneSvg, Fig5HasOneGroupPerContactAndOneTranslation) {
  const std::string svg = scene_svg(fig5());
  expect_finite(svg);
  EXPECT_EQ(count(svg, "class=\"contact\""), 4u);
  EXPECT_NE(svg.find("id=\"contact-1\" data-name=\"C2\" data-kind=\"any\""), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"displacement-ray\""), 1u);
  EXPECT_NE(svg.find("data-kind=\"translation\" data-dq=\"1 0 0\""), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"displacement-line\""), 0u);
  EXPECT_NE(svg.find("data-test=\"form-closure\" data-value=\"no\""), std::string::npos);
  // F = {fx <= 0}: every couple is balanced, so no line of action is drawn, only the wedge
  // at the centroid and the couple.
  EXPECT_EQ(count(svg, "class=\"force-wedge\""), 1u);
  EXPECT_EQ(count(svg, "class=\"force-couple\" data-sense=\"both\""), 1u);
  EXPECT_EQ(count(svg, "class=\"force-ray\""), 0u);
}

TEST(SceneSvg, SpatialSceneIsAnOrthographicView) {
  // One contact on the floor z = 0 pushing up: the body may lift (+dz) and slide; not closed.
  Scene s;
  s.space = Space::spatial;
  s.contacts = {contact(q({0, 0, 0}), {q({0, 0, 1})})};
  std::ostringstream out;
  picture::write_scene_svg(out, s, analyze(s));
  const std::string svg = out.str();
  EXPECT_EQ(count(svg, "data-projection=\"orthographic\""), 1u);
  EXPECT_EQ(count(svg, "class=\"contact\""), 1u);
  EXPECT_EQ(count(svg, "class=\"contact-point\""), 1u);
  EXPECT_NE(svg.find("form closure: no"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  // A planar analysis of a spatial scene is still refused.
  Scene planar;
  std::ostringstream other;
  EXPECT_THROW(picture::write_scene_svg(other, s, analyze(planar)), InputError);
}

TEST(SceneSvg, AnalysisOfAnotherSizeThrows) {
  Scene spatial;
  spatial.space = Space::spatial;
  std::ostringstream out;
  EXPECT_THROW(picture::write_scene_svg(out, fig5(), analyze(spatial)), InputError);
}

TEST(SceneSvg, DegenerateScenesGiveFinitePictures) {
  Scene empty;  // no contacts, no outline: A = R^3, F = {0}
  Scene one_point;
  one_point.contacts = {contact(q({1, 1}), {q({0, 1})}), contact(q({1, 1}), {q({1, 0})})};
  Scene collinear;
  collinear.contacts = {contact(q({0, 0}), {q({0, -1})}), contact(q({1, 0}), {q({0, -1})}),
                        contact(q({3, 0}), {q({0, -1})})};
  Scene huge;
  huge.contacts = {contact(q({Rational(1000000000), 0}), {q({1, 0})}),
                   contact(q({-1000000000, 0}), {q({-1, 0})})};
  Scene tiny;
  tiny.contacts = {contact(q({Rational(1, 1000000000), 0}), {q({1, 0})}),
                   contact(q({0, Rational(1, 1000000000)}), {q({0, 1})})};
  for (const Scene* s : {&empty, &one_point, &collinear, &huge, &tiny}) {
    const std::string svg = scene_svg(*s);
    expect_finite(svg);
    EXPECT_EQ(count(svg, "class=\"contact\""), s->contacts.size());
  }
  // an outline of zero area: the centroid is the vertex mean
  const Scene flat = fig5();
  std::ostringstream out;
  picture::write_scene_svg(out, flat, {q({0, 0}), q({1, 0}), q({2, 0})}, analyze(flat));
  expect_finite(out.str());
  EXPECT_EQ(count(out.str(), "class=\"contact\""), flat.contacts.size());
  EXPECT_EQ(count(out.str(), "data-source=\"outline\""), 1u);
}

TEST(SceneSvg, FormClosedSceneHasNoDisplacementArrows) {
  Scene s;  // the pinwheel: four points on the sides of a square
  s.contacts = {contact(q({1, Rational(1, 2)}), {q({1, 0})}),
                contact(q({Rational(1, 2), 1}), {q({0, 1})}),
                contact(q({-1, Rational(-1, 2)}), {q({-1, 0})}),
                contact(q({Rational(-1, 2), -1}), {q({0, -1})})};
  const std::string svg = scene_svg(s);
  expect_finite(svg);
  EXPECT_EQ(count(svg, "class=\"displacement-ray\""), 0u);
  EXPECT_EQ(count(svg, "class=\"displacement-line\""), 0u);
  EXPECT_NE(svg.find("data-test=\"form-closure\" data-value=\"yes\""), std::string::npos);
  EXPECT_NE(svg.find("data-source=\"hull\""), std::string::npos);
}

TEST(SceneSvg, SmallFontsAreRaisedTo12) {
  picture::SvgOptions o;
  o.font_size = 8;
  const std::string svg = scene_svg(fig5(), o);
  EXPECT_EQ(count(svg, "font-size=\"8\""), 0u);
  EXPECT_GT(count(svg, "font-size=\"12\""), 0u);
}

TEST(SceneSvg, TextIsEscaped) {
  Scene s = fig5();
  s.name = "a <b> & \"c\"";
  const std::string svg = scene_svg(s);
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
}

Cone span(std::size_t dim, Matrix rays, Matrix lines = {}) {
  return Cone::from_span(SpanForm{dim, std::move(rays), std::move(lines)});
}

TEST(ConeSvg, WrongDimensionThrows) {
  std::ostringstream out;
  EXPECT_THROW(picture::write_cone_svg(out, Cone::zero(4)), InputError);
  EXPECT_THROW(picture::write_cone_svg(out, Cone::whole_space(1)), InputError);
}

TEST(ConeSvg, EveryKindOfPlaneConeIsDrawn) {
  const std::vector<Cone> cones = {
      Cone::zero(2),         Cone::whole_space(2),        span(2, {{1, 2}}),
      span(2, {}, {{1, 1}}), span(2, {{0, 1}}, {{1, 0}}), span(2, {{2, 1}, {1, 3}})};
  for (const Cone& c : cones) {
    const std::string svg = cone_svg(c);
    expect_finite(svg);
    EXPECT_EQ(count(svg, "class=\"panel\""), 2u);
  }
  const std::string wedge = cone_svg(cones.back());
  EXPECT_EQ(count(wedge, "class=\"ray\""), 2u);   // u1, u2
  EXPECT_EQ(count(wedge, "class=\"face\""), 2u);  // a1, a2: the rays of the polar
}

TEST(ConeSvg, EveryKindOfSpaceConeIsDrawn) {
  const std::vector<Cone> cones = {Cone::zero(3),
                                   Cone::whole_space(3),
                                   span(3, {{1, 0, 0}}),
                                   span(3, {}, {{1, 2, 3}}),
                                   span(3, {}, {{1, 0, 0}, {0, 1, 0}}),
                                   span(3, {{0, 0, -1}}, {{1, 0, 0}, {0, 1, 0}}),
                                   span(3, {{1, 0, 0}, {0, 1, 0}}),
                                   span(3, {{1, 0, 1}, {0, 1, 1}}, {{1, -1, 0}}),
                                   span(3, {{2, 0, 3}, {0, 1, 3}, {-1, 0, 3}, {0, -1, 3}})};
  for (const Cone& c : cones) {
    const std::string svg = cone_svg(c);
    expect_finite(svg);
    EXPECT_EQ(count(svg, "class=\"panel\""), 2u);
  }
  // The pointed pyramid: in both panels, a vertex per ray and an edge per face.
  const std::string pyramid = cone_svg(cones.back());
  EXPECT_EQ(count(pyramid, "class=\"ray\""), 8u);
  EXPECT_EQ(count(pyramid, "class=\"face\""), 8u);
}

}  // namespace
}  // namespace polycone
