// `polycone assembly` as a user runs it: the examples' JSON reports (the keys of
// CONVENTIONS.md 7, the sequence agreeing with the text report), the SVG frames, stdin, and
// bad files with their exit code 2 and a message naming the JSON path.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace polycone {
namespace {

const fs::path kExamples = fs::path(POLYCONE_EXAMPLES_DIR) / "assembly";

TEST(CliAssembly, ExamplesGiveTheConventionsKeys) {
  for (const char* f :
       {"stack.json", "peg_in_hole.json", "puzzle.json", "sliding_lid.json", "tower.json"}) {
    SCOPED_TRACE(f);
    const CliRun run = run_cli({"assembly", (kExamples / f).string(), "--json"});
    ASSERT_EQ(run.code, 0) << run.err;
    const auto j = nlohmann::json::parse(run.out);
    ASSERT_TRUE(j.at("disassemblable").get<bool>());
    const auto& seq = j.at("sequence");
    ASSERT_FALSE(seq.empty());
    const auto& parts = j.at("parts");
    std::size_t movable = 0;
    bool any_fixed = false;
    for (const auto& p : parts) {
      movable += p.at("fixed").get<bool>() ? 0 : 1;
      any_fixed = any_fixed || p.at("fixed").get<bool>();
    }
    // A complete sequence has one step per group it makes: one per movable part, less one
    // when no part is fixed.
    EXPECT_EQ(seq.size(), movable - (any_fixed ? 0 : 1));
    for (const auto& s : seq) {
      EXPECT_FALSE(s.at("remove").empty());
      EXPECT_FALSE(s.at("from").empty());
      EXPECT_EQ(s.at("direction").size(), j.at("space") == "planar" ? 2U : 3U);
    }
    EXPECT_TRUE(j.at("blocked").empty());
    // The assembly sequence is the disassembly reversed, directions negated.
    const auto& back = j.at("assembly_sequence");
    ASSERT_EQ(back.size(), seq.size());
    for (std::size_t k = 0; k < seq.size(); ++k) {
      const auto& s = seq[seq.size() - 1 - k];
      EXPECT_EQ(back[k].at("insert"), s.at("remove"));
      for (std::size_t c = 0; c < s.at("direction").size(); ++c)
        EXPECT_EQ(back[k].at("direction")[c].get<long>(), -s.at("direction")[c].get<long>());
    }
    EXPECT_FALSE(j.at("ndbg").at("extended").at("cells").empty());
    EXPECT_FALSE(j.at("ndbg").at("infinitesimal").at("cells").empty());
    // The text report lists the same steps.
    const CliRun text = run_cli({"assembly", (kExamples / f).string()});
    ASSERT_EQ(text.code, 0);
    for (const auto& s : seq) {
      std::string dir = "(";
      for (std::size_t c = 0; c < s.at("direction").size(); ++c)
        dir += (c ? ", " : "") + std::to_string(s.at("direction")[c].get<long>());
      dir += ")";
      EXPECT_NE(text.out.find("along " + dir), std::string::npos) << dir;
    }
  }
}

TEST(CliAssembly, ArcsOnlyWhenAsked) {
  const std::string f = (kExamples / "peg_in_hole.json").string();
  const auto plain = nlohmann::json::parse(run_cli({"assembly", f, "--json"}).out);
  EXPECT_FALSE(plain["ndbg"]["extended"]["cells"][0].contains("arcs"));
  const auto full = nlohmann::json::parse(run_cli({"assembly", f, "--json", "--arcs"}).out);
  // The peg is blocked by the base in every cell but (0, 1), and the base by the peg in
  // every cell but (0, -1) (moving the base down is moving the peg up).
  for (const auto& c : full["ndbg"]["extended"]["cells"]) {
    const auto& d = c["direction"];
    const bool up = d[0] == 0 && d[1] == 1;
    bool base_blocks_peg = false;
    for (const auto& arc : c["arcs"])
      base_blocks_peg = base_blocks_peg || arc == nlohmann::json{0, 1};
    EXPECT_EQ(base_blocks_peg, !up) << d;
  }
}

TEST(CliAssembly, SvgHasAFramePerStepAndStdinWorks) {
  const fs::path svg = fs::temp_directory_path() / "polycone_test_assembly.svg";
  const CliRun run =
      run_cli({"assembly", (kExamples / "puzzle.json").string(), "--svg", svg.string(), "-o", "-"});
  ASSERT_EQ(run.code, 0) << run.err;
  const std::string text = slurp(svg);
  fs::remove(svg);
  std::size_t frames = 0;
  for (std::size_t at = text.find("class=\"frame\""); at != std::string::npos;
       at = text.find("class=\"frame\"", at + 1))
    ++frames;
  EXPECT_EQ(frames, 3U);  // the assembly and 2 steps
  EXPECT_NE(text.find("data-direction=\"0 1\""), std::string::npos);
  EXPECT_NE(text.find("data-role=\"ghost\""), std::string::npos);
  const CliRun in =
      run_cli({"assembly", "-", "--json"}, kData / "good", "", kExamples / "stack.json");
  ASSERT_EQ(in.code, 0) << in.err;
  EXPECT_TRUE(nlohmann::json::parse(in.out).at("disassemblable").get<bool>());
  // A spatial assembly's picture is an orthographic view (issue 31), and the report is the
  // same as without --svg.
  const fs::path view = fs::temp_directory_path() / "polycone_spatial_view.svg";
  for (const bool json : {true, false}) {
    std::vector<std::string> args = {"assembly", (kExamples / "tower.json").string()};
    if (json) args.emplace_back("--json");
    const CliRun plain = run_cli(args);
    args.insert(args.end(), {"--svg", view.string()});
    const CliRun spatial = run_cli(args);
    EXPECT_EQ(spatial.code, 0) << spatial.err;
    EXPECT_EQ(plain.code, 0) << plain.err;
    EXPECT_FALSE(plain.out.empty());
    EXPECT_EQ(spatial.out, plain.out);
    EXPECT_NE(slurp(view).find("data-projection=\"orthographic\""), std::string::npos);
    fs::remove(view);
  }
}

TEST(CliAssembly, BadFilesNameTheirFault) {
  std::ifstream list(kData / "assembly_bad" / "expected.tsv");
  std::string line;
  std::size_t checked = 0;
  while (std::getline(list, line)) {
    const auto tab = line.find('\t');
    const std::string file = line.substr(0, tab), want = line.substr(tab + 1);
    const CliRun run = run_cli({"assembly", (kData / "assembly_bad" / file).string()});
    SCOPED_TRACE(file);
    expect_one_line_error(run, 2);
    EXPECT_NE(run.err.find(file), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(want), std::string::npos) << run.err;
    ++checked;
  }
  EXPECT_EQ(checked, 9U);
}

TEST(CliAssembly, CellLimitStopsWithExit3) {
  const CliRun run =
      run_cli({"assembly", (kExamples / "sliding_lid.json").string(), "--max-cells", "10"});
  expect_one_line_error(run, 3);
  EXPECT_NE(run.err.find("--max-cells"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace polycone
