// Library errors carry option keys (errors.hpp): what() spells them the C++ way (the options
// field), the CLI as flags (apps/polycone/option_spelling.hpp), Python as keyword arguments
// (python/src/module.cpp; python/tests check its spelling). Each library error that names
// an option is raised here and its key checked, with both spellings.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "apps/polycone/option_spelling.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/synthesis/fixture.hpp"
#include "polycone/synthesis/grasp.hpp"
#include "support/families.hpp"

namespace polycone {
namespace {

std::string python_like(std::string_view key, std::string_view argument) {
  return std::string(key) + "=" + std::string(argument);
}

TEST(OptionKeys, AMarkedMessageIsSpeltByEachFrontEnd) {
  const LimitError e("more than 9 modes; raise the limit (" + option_key("max_modes") +
                     ") to go on; and " + option_key("fingers", "5"));
  EXPECT_EQ(e.option_keys(), (std::vector<std::string>{"max_modes", "fingers"}));
  EXPECT_STREQ(e.what(), "more than 9 modes; raise the limit (max_modes) to go on; and fingers=5");
  EXPECT_EQ(cli::cli_message(e),
            "more than 9 modes; raise the limit (--max-modes) to go on; and --fingers 5");
  EXPECT_EQ(e.spelt(python_like),
            "more than 9 modes; raise the limit (max_modes=) to go on; and fingers=5");
}

TEST(OptionKeys, AMessageWithoutKeysIsUnchanged) {
  const InputError e("rows[2][1]: not a number");
  EXPECT_TRUE(e.option_keys().empty());
  EXPECT_STREQ(e.what(), "rows[2][1]: not a number");
  EXPECT_EQ(cli::cli_message(e), "rows[2][1]: not a number");
  const std::runtime_error other("plain");
  EXPECT_EQ(cli::cli_message(other), "plain");
}

TEST(OptionKeys, AParseErrorKeepsItsKeys) {
  const ParseError e("a.ine", 3, "the answer (" + option_key("max_rays") + ")");
  EXPECT_STREQ(e.what(), "a.ine:3: the answer (max_rays)");
  EXPECT_EQ(e.fault(), "the answer (max_rays)");
  EXPECT_EQ(cli::cli_message(e), "a.ine:3: the answer (--max-rays)");
}

TEST(OptionKeys, TheCliSpellsTheFixturesLengthsAsItsFlags) {
  EXPECT_EQ(cli::cli_spelling("pitch", ""), "--lattice");
  EXPECT_EQ(cli::cli_spelling("radius", ""), "--locator-radius");
  EXPECT_EQ(cli::cli_spelling("max_fixtures", ""), "--max-fixtures");
  EXPECT_EQ(cli::cli_spelling("time_limit", "SECONDS"), "--time-limit SECONDS");
}

// What `run` threw, with its keys and its two spellings.
struct Caught {
  std::vector<std::string> keys;
  std::string cpp, cli;
};

template <class Error>
Caught caught(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& e) {
    return {e.option_keys(), e.what(), cli::cli_message(e)};
  }
  ADD_FAILURE() << "nothing thrown";
  return {};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(OptionKeys, TheConversionsLimitCarriesMaxRays) {
  ConversionOptions o;
  o.max_rays = 4;
  o.method = ConversionMethod::double_description;
  const FaceForm cube = families::homogenized_face(families::cube_h(6));
  const Caught c = caught<LimitError>([&] { to_span_form(cube, o); });
  EXPECT_EQ(c.keys, std::vector<std::string>{"max_rays"});
  EXPECT_TRUE(has(c.cpp, "(max_rays)")) << c.cpp;
  EXPECT_TRUE(has(c.cli, "(--max-rays)")) << c.cli;
  o.method = ConversionMethod::reverse_search;
  const Caught r = caught<LimitError>([&] { to_span_form(cube, o); });
  EXPECT_EQ(r.keys, std::vector<std::string>{"max_rays"});
  EXPECT_TRUE(has(r.cli, "(--max-rays)")) << r.cli;
}

TEST(OptionKeys, GraspSynthesisCarriesFingersAndMaxSubsets) {
  synthesis::Candidates cand;
  synthesis::GraspOptions o;
  o.fingers = 0;
  Caught c = caught<InputError>([&] { synthesis::synthesize_grasps(Scene{}, {}, cand, o); });
  EXPECT_EQ(c.keys, std::vector<std::string>{"fingers"});
  EXPECT_EQ(c.cpp, "fingers: expected at least 1 finger");
  EXPECT_EQ(c.cli, "--fingers: expected at least 1 finger");
  o.fingers = 2;
  c = caught<InputError>([&] { synthesis::synthesize_grasps(Scene{}, {}, cand, o); });
  EXPECT_EQ(c.cpp, "fingers=2: only 0 candidates");
  EXPECT_EQ(c.cli, "--fingers 2: only 0 candidates");
  cand.points.resize(30);
  cand.contacts.resize(30);
  o.fingers = 3;
  o.max_subsets = 10;
  c = caught<LimitError>([&] { synthesis::synthesize_grasps(Scene{}, {}, cand, o); });
  EXPECT_EQ(c.keys, std::vector<std::string>{"max_subsets"});
  EXPECT_TRUE(has(c.cpp, "= 4060 subsets, more than 10 (max_subsets); raise it")) << c.cpp;
  EXPECT_TRUE(has(c.cli, "(--max-subsets)")) << c.cli;
  // a budget's limit by key overrides the options field
  Budget b;
  b.set_limit("max_subsets", 20);
  const BudgetScope scope(b);
  c = caught<LimitError>([&] { synthesis::synthesize_grasps(Scene{}, {}, cand, o); });
  EXPECT_TRUE(has(c.cpp, "more than 20 (max_subsets)")) << c.cpp;
}

TEST(OptionKeys, FixtureSynthesisCarriesThePitchAndTheRadius) {
  synthesis::FixtureOptions o;
  o.pitch = 0;
  Caught c = caught<InputError>([&] { synthesis::synthesize_fixtures({}, o); });
  EXPECT_EQ(c.keys, std::vector<std::string>{"pitch"});
  EXPECT_EQ(c.cpp, "pitch: the pitch must be > 0");
  EXPECT_EQ(c.cli, "--lattice: the pitch must be > 0");
  o.pitch = 1;
  o.radius = -1;
  c = caught<InputError>([&] { synthesis::synthesize_fixtures({}, o); });
  EXPECT_EQ(c.keys, std::vector<std::string>{"radius"});
  EXPECT_EQ(c.cli, "--locator-radius: the radius must be >= 0");
}

TEST(OptionKeys, TheTimeLimitCarriesItsKey) {
  Caught c = caught<InputError>([] { Budget().set_time_limit(-1); });
  EXPECT_EQ(c.keys, std::vector<std::string>{"time_limit"});
  EXPECT_EQ(c.cli, "--time-limit: expected a positive number of seconds (at most 1e9)");
  Budget b;
  b.set_time_limit(1e-9);
  c = caught<LimitError>([&] { b.check("the conversion"); });
  EXPECT_EQ(c.keys, std::vector<std::string>{"time_limit"});
  EXPECT_EQ(c.cli,
            "the conversion ran past the time limit of 1e-09 s; raise it (--time-limit SECONDS) "
            "to go on");
}

}  // namespace
}  // namespace polycone
