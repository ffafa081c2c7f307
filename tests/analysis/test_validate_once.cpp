// Each analysis validates its scene once, where the scene enters the library, not in each
// step (analyze() walks the displacements and decides force closure; force closure refines
// its pyramids in rounds; each used to validate again). Counted on this thread by
// detail::scene_validations() (src/contact/validation_count.hpp).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "contact/validation_count.hpp"
#include "polycone/analysis/analyze.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/analysis/modes.hpp"
#include "polycone/analysis/quality.hpp"
#include "polycone/analysis/resists.hpp"
#include "polycone/core/errors.hpp"

namespace polycone {
namespace {

Contact contact(std::vector<Rational> x, std::vector<std::vector<Rational>> normals,
                Combine combine = Combine::all) {
  Contact c;
  c.point = std::move(x);
  c.normals = std::move(normals);
  c.combine = combine;
  return c;
}

// A planar square held at four sides, one contact a convex corner ("any" of two normals).
Scene planar_square(bool friction) {
  Scene s;
  s.space = Space::planar;
  s.contacts = {contact({0, 1}, {{0, -1}}), contact({1, 0}, {{-1, 0}}),
                contact({2, 1}, {{0, 1}, {1, 0}}, Combine::any), contact({1, 2}, {{0, 1}})};
  if (friction)
    for (auto& c : s.contacts) c.friction = Rational(1, 2);
  return s;
}

// Two spatial contacts with friction squeezing a body (force closure refines its pyramids
// over several rounds before it decides).
Scene spatial_pinch() {
  Scene s;
  s.space = Space::spatial;
  s.contacts = {contact({0, 0, 1}, {{0, 0, 1}}), contact({0, 0, -1}, {{0, 0, -1}}),
                contact({1, 0, 0}, {{1, 0, 0}, {0, 1, 0}}, Combine::any)};
  for (auto& c : s.contacts) c.friction = Rational(1, 3);
  return s;
}

std::size_t validations_of(const std::function<void()>& run) {
  const std::size_t before = detail::scene_validations();
  run();
  return detail::scene_validations() - before;
}

TEST(ValidateOnce, EveryEntryPointValidatesOnce) {
  for (const Scene& s : {planar_square(false), planar_square(true), spatial_pinch()}) {
    SCOPED_TRACE(s.space == Space::planar ? "planar" : "spatial");
    EXPECT_EQ(validations_of([&] { (void)analyze(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)force_closure(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)form_closure(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)admissible_displacements(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)contact_wrench_cone(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)contact_wrench_tree(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)contact_wrenches(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)is_form_closed(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)epsilon_quality(s); }), 1u);
    EXPECT_EQ(validations_of([&] { (void)resists(s, std::vector<Rational>(dof(s.space), 0)); }),
              1u);
    if (s.space == Space::planar) {
      EXPECT_EQ(validations_of([&] { (void)contact_modes(s); }), 1u);
    }
  }
}

TEST(ValidateOnce, ForceClosureRefinesWithoutValidatingAgain) {
  // The pinch needs rounds of refinement (or is undetermined): still one validation.
  AnalysisOptions o;
  o.max_friction_edges = 64;
  const Scene s = spatial_pinch();
  std::size_t rounds = 0;
  EXPECT_EQ(validations_of([&] { rounds = force_closure(s, o).rounds; }), 1u);
  EXPECT_GE(rounds, 1u);
}

TEST(ValidateOnce, InvalidScenesFailWithTheSameMessages) {
  const auto message = [](const Scene& s, const std::function<void(const Scene&)>& run) {
    try {
      run(s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Scene zero = planar_square(true);
  zero.contacts[2].normals[1] = {0, 0};
  Scene size = spatial_pinch();
  size.contacts[1].point = {1, 2};
  Scene mu = spatial_pinch();
  mu.contacts[0].friction = Rational(-1);
  const std::vector<std::pair<Scene, std::string>> cases = {
      {zero, "contacts[2].normals[1]: the normal is zero"},
      {size, "contacts[1].point: expected 3 numbers for a spatial scene, got 2"},
      {mu, "contacts[0].friction: must be >= 0, got -1"}};
  for (const auto& [s, expected] : cases) {
    EXPECT_EQ(message(s, [](const Scene& x) { (void)analyze(x); }), expected);
    EXPECT_EQ(message(s, [](const Scene& x) { (void)force_closure(x); }), expected);
    EXPECT_EQ(message(s, [](const Scene& x) { (void)form_closure(x); }), expected);
    EXPECT_EQ(message(s, [](const Scene& x) { (void)contact_wrench_cone(x); }), expected);
  }
}

}  // namespace
}  // namespace polycone
