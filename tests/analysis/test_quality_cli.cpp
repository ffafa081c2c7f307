// `polycone quality` and `polycone test resists` through the shell: the reports' keys and
// exit codes, the certificates in the JSON checked exactly, and bad input (exit 2, one line
// naming the option or the JSON path).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../cli/run_cli.hpp"

namespace polycone {
namespace {

using Json = nlohmann::json;
using Q = std::vector<Rational>;

Rational number_of(const Json& j) {
  Rational r;
  const std::string text = j.is_string() ? j.get<std::string>() : j.dump();
  EXPECT_TRUE(parse_rational(text, r)) << text;
  return r;
}

Q vector_of(const Json& j) {
  Q v;
  for (const auto& x : j) v.push_back(number_of(x));
  return v;
}

TEST(QualityCli, ReportsTheHandComputedEpsilon) {
  const CliRun run = run_cli({"quality", "square2.json", "--json"}, kData);
  ASSERT_EQ(run.code, 0) << run.err;
  const Json j = Json::parse(run.out);
  EXPECT_EQ(j["force_closure"], true);
  EXPECT_EQ(number_of(j["quality"]["epsilon_squared"]), Rational(1, 4));
  EXPECT_DOUBLE_EQ(j["quality"]["epsilon"].get<double>(), 0.5);
  EXPECT_EQ(j["quality"]["exact"], true);
  EXPECT_EQ(vector_of(j["quality"]["centroid"]), (Q{Rational(1, 2), Rational(1, 2)}));
  const CliRun text = run_cli({"quality", "square2.json"}, kData);
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("epsilon            0.5   (epsilon^2 = 1/4, exact)"), std::string::npos)
      << text.out;
}

TEST(QualityCli, SoftAndHardPairs) {
  const Json soft = Json::parse(run_cli({"quality", "soft_box.json", "--json"}, kData).out);
  const Json hard = Json::parse(run_cli({"quality", "hard_box.json", "--json"}, kData).out);
  EXPECT_EQ(soft["force_closure"], true);
  EXPECT_GT(soft["quality"]["epsilon"].get<double>(), 0);
  EXPECT_EQ(hard["force_closure"], false);
  EXPECT_EQ(hard["quality"]["epsilon"].get<double>(), 0);
}

TEST(ResistsCli, YesWithMultipliersThatSumToTheWrench) {
  const Q w{0, 0, 0, 1, 0, Rational(1, 3)};
  const CliRun run =
      run_cli({"test", "resists", "soft_box.json", "--wrench", "0 0 0 1 0 1/3", "--json"}, kData);
  ASSERT_EQ(run.code, 0) << run.err;
  const Json j = Json::parse(run.out);
  EXPECT_EQ(j["test"], "resists");
  EXPECT_EQ(j["answer"], "yes");
  EXPECT_EQ(vector_of(j["wrench"]), w);
  ASSERT_EQ(j["certificate"]["balances"].size(), 1u);
  Q sum(6, Rational(0));
  for (const auto& f : j["certificate"]["balances"][0]["forces"]) {
    const Rational m = number_of(f["multiplier"]);
    EXPECT_GT(m, 0);
    const Q d = vector_of(f["wrench"]);
    for (std::size_t i = 0; i < 6; ++i) sum[i] += m * d[i];
  }
  EXPECT_EQ(sum, w);
}

TEST(ResistsCli, NoWithASeparatingTwist) {
  const CliRun run =
      run_cli({"test", "resists", "hard_box.json", "--wrench", "0 0 0 1 0 0", "--json"}, kData);
  ASSERT_EQ(run.code, 1) << run.err;
  const Json j = Json::parse(run.out);
  EXPECT_EQ(j["answer"], "no");
  EXPECT_EQ(j["resists"], false);
  const Q dq = vector_of(j["certificate"]["twist"]);
  ASSERT_EQ(dq.size(), 6u);
  EXPECT_GT(dq[3], 0);  // w . dq > 0 for w = the torque about x
  EXPECT_EQ(number_of(j["certificate"]["work"]), dq[3]);
  EXPECT_EQ(j["certificate"]["coulomb"], true);
  const CliRun text =
      run_cli({"test", "resists", "hard_box.json", "--wrench", "0 0 0 1 0 0"}, kData);
  EXPECT_EQ(text.code, 1);
  EXPECT_EQ(text.out.rfind("no\n", 0), 0u) << text.out;
}

TEST(ResistsCli, BadInputExitsTwoWithAMessage) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"test", "resists", "square2.json", "--wrench", "1 2"},
       "--wrench has 2 numbers but square2.json is a planar scene: expected 3 (fx fy m)"},
      {{"test", "resists", "soft_box.json", "--wrench", "1 2 3"},
       "--wrench has 3 numbers but soft_box.json is a spatial scene: expected 6"},
      {{"test", "resists", "square2.json", "--wrench", "1 x 3"}, "--wrench: 'x' is not a number"},
      {{"test", "resists", "square2.json", "--wrench", "1 1/0 3"}, "'1/0' is not a number"},
      {{"test", "resists", "soft_yes.json", "--wrench", "0 0 0 0 0 0"},
       "soft_yes.json: contacts[0].soft: expected true or false, got the string \"yes\""},
      {{"quality", "soft_planar.json"},
       "soft_planar.json: contacts[0].soft: soft-finger contacts are spatial only"},
      {{"quality", "negative_torsion.json"},
       "negative_torsion.json: contacts[0].torsion: must be >= 0, got \"-1/2\""},
      {{"quality", "bad_torque_scale.json"}, "bad_torque_scale.json: torque_scale: must be > 0"},
  };
  for (const Case& c : cases) {
    const CliRun run = run_cli(c.args, kData);
    expect_one_line_error(run, 2);
    EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
  }
  // a usage error (CLI11's, with its hint to --help)
  const CliRun missing = run_cli({"test", "resists", "square2.json"}, kData);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("--wrench is required"), std::string::npos) << missing.err;
}

// The examples in examples/quality give the verdicts their README states, and the README's
// quoted `polycone quality` report is what polycone prints.
TEST(QualityCli, ExamplesAndTheReadmeQuote) {
  const fs::path examples = fs::path(POLYCONE_SOURCE_DIR) / "examples" / "quality";
  const Json square =
      Json::parse(run_cli({"quality", "square_two_fingers.json", "--json"}, examples).out);
  EXPECT_EQ(number_of(square["quality"]["epsilon_squared"]), Rational(1, 4));
  const Json pentagon =
      Json::parse(run_cli({"quality", "pentagon_four_fingers.json", "--json"}, examples).out);
  EXPECT_EQ(pentagon["force_closure"], true);
  EXPECT_GT(number_of(pentagon["quality"]["epsilon_squared"]), 0);
  EXPECT_EQ(
      run_cli({"test", "resists", "box_soft_fingers.json", "--wrench", "0 0 0 1 0 0"}, examples)
          .code,
      0);
  EXPECT_EQ(
      run_cli({"test", "resists", "box_hard_fingers.json", "--wrench", "0 0 0 1 0 0"}, examples)
          .code,
      1);

  const std::string readme = slurp(fs::path(POLYCONE_SOURCE_DIR) / "README.md");
  const std::string intro = "with mu = 1 prints\n\n```\n";
  const std::size_t start = readme.find(intro);
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = readme.find("```", start + intro.size());
  const std::string quoted = readme.substr(start + intro.size(), end - start - intro.size());
  const CliRun run = run_cli({"quality", "square_two_fingers.json"}, examples);
  EXPECT_EQ(run.out, quoted);
}

}  // namespace
}  // namespace polycone
