// batch's questions (io/questions.hpp) answer as the commands do: on the examples, each
// question's one-line report is the command's report (the writer `polycone analyze --json`,
// `quality --json`, `test resists --json`, `synth grasp --json`, `synth fixture --json` and
// `assembly --json` print) with its layout's whitespace removed. The two texts are compared
// byte for byte after nlohmann, an independent reader, has read the command's report and
// written it compactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "polycone/analysis/analyze.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/assembly/plan.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/io/assembly_file.hpp"
#include "polycone/io/assembly_report.hpp"
#include "polycone/io/fixtures_report.hpp"
#include "polycone/io/grasps_report.hpp"
#include "polycone/io/quality_report.hpp"
#include "polycone/io/questions.hpp"
#include "polycone/io/resists_report.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone {
namespace {

namespace fs = std::filesystem;
const fs::path kExamples = POLYCONE_EXAMPLES_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A report as the command prints it, laid out on one line by nlohmann.
std::string compact(const std::string& report) {
  return nlohmann::ordered_json::parse(report).dump();
}

std::vector<fs::path> scenes() {
  std::vector<fs::path> out;
  for (const char* dir : {"scenes", "quality", "modes"})
    for (const auto& e : fs::directory_iterator(kExamples / dir))
      if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Questions, ScenesAnswerAsTheCommands) {
  std::size_t answered = 0;
  for (const fs::path& path : scenes()) {
    SCOPED_TRACE(path.string());
    const std::string text = read(path);
    const std::string where = "q.jsonl:1";
    const io::SceneFile file = io::parse_scene(text, where);
    const Scene s = io::scene_with_contacts(file);
    std::ostringstream analysis;
    io::write_analysis_json(analysis, s, analyze(s));
    EXPECT_EQ(io::answer_question(text, where), compact(analysis.str()));  // a bare scene
    const std::string q = "{\"question\":\"%\",\"scene\":" + text + "}";
    const auto ask = [&](const std::string& kind, const std::string& more = "") {
      std::string line = q;
      line.replace(line.find('%'), 1, kind);
      line.insert(line.size() - 1, more);
      return io::answer_question(line, where);
    };
    EXPECT_EQ(ask("analyze"), compact(analysis.str()));
    EXPECT_EQ(ask("form_closure"),
              std::string("{\"form_closure\":") + (is_form_closed(s) ? "true" : "false") + "}");
    std::ostringstream quality;
    io::write_quality_json(quality, s, io::measure_quality(s, io::quality_frame(file)));
    EXPECT_EQ(ask("quality"), compact(quality.str()));
    std::vector<Rational> w(dof(s.space), Rational(0));
    w[1] = -1;
    std::ostringstream resists_report;
    io::write_resists_json(resists_report, resists(s, w), w, where);
    const std::string wrench = s.space == Space::planar ? "[0,-1,0]" : "[0,\"-1\",0,0,0,0.0]";
    EXPECT_EQ(ask("resists", ",\"wrench\":" + wrench), compact(resists_report.str()));
    ++answered;
  }
  EXPECT_GE(answered, 15u);
}

TEST(Questions, SynthesisAndAssemblyAnswerAsTheCommands) {
  const std::string where = "q.jsonl:2";
  {
    const std::string text = read(kExamples / "synthesis" / "hexagon.json");
    const io::SynthesisScene s = io::parse_synthesis_scene(text, where + ": scene");
    synthesis::GraspOptions g;
    g.fingers = 3;
    g.best = 2;
    g.threads = 1;
    std::ostringstream report;
    io::write_grasps_json(report, s,
                          synthesis::synthesize_grasps(s.base, s.frame, s.candidates, g));
    EXPECT_EQ(
        io::answer_question(
            "{\"question\":\"grasp\",\"fingers\":3,\"best\":2,\"scene\":" + text + "}", where),
        compact(report.str()));
  }
  {
    const std::string text = read(kExamples / "synthesis" / "fixture_l_plate.json");
    const io::FixtureScene s = io::parse_fixture_scene(text, where + ": scene");
    synthesis::FixtureOptions f;
    f.pitch = 1;
    f.radius = Rational(1, 4);
    std::ostringstream report;
    io::write_fixtures_json(report, s, synthesis::synthesize_fixtures(s.part, f));
    EXPECT_EQ(io::answer_question("{\"question\":\"fixture\",\"lattice\":1,\"locator_radius\":"
                                  "\"1/4\",\"scene\":" +
                                      text + "}",
                                  where),
              compact(report.str()));
  }
  {
    const std::string text = read(kExamples / "assembly" / "stack.json");
    const assembly::Assembly a = io::parse_assembly(text, where + ": assembly");
    std::ostringstream report;
    io::write_assembly_json(report, a, assembly::plan_assembly(a));
    EXPECT_EQ(io::answer_question("{\"question\":\"assembly\",\"assembly\":" + text + "}", where),
              compact(report.str()));
  }
}

TEST(Questions, BatchLinesCarryTheLineOrTheError) {
  const std::string scene =
      R"({"polycone":1,"space":"planar","contacts":[{"point":[0,0],"normal":[0,1]}]})";
  const io::BatchLine ok = io::answer_batch_line(4, scene, "in.jsonl");
  EXPECT_EQ(ok.exit, 0);
  EXPECT_EQ(ok.text.rfind("{\"line\":4,\"polycone\":1,", 0), 0u) << ok.text;
  EXPECT_EQ(ok.text.find('\n'), std::string::npos);

  const io::BatchLine bad = io::answer_batch_line(7, "{\"polycone\": 1,", "in.jsonl");
  EXPECT_EQ(bad.exit, 2);
  EXPECT_EQ(bad.text, R"({"line":7,"error":"in.jsonl:7: not a JSON object on one line","exit":2})");

  const io::BatchLine typo =
      io::answer_batch_line(1, R"({"question":"grasp","scene":{},"fingers":2,"bset":3})", "-");
  EXPECT_EQ(typo.exit, 2);
  EXPECT_NE(typo.text.find("did you mean 'best'?"), std::string::npos) << typo.text;

  // a duplicate key is refused where the line has it, as a scene file's is
  const io::BatchLine twice =
      io::answer_batch_line(2, R"({"polycone":1,"polycone":1})", "in.jsonl");
  EXPECT_EQ(twice.exit, 2);
  EXPECT_NE(twice.text.find("in.jsonl:2: line 1, column"), std::string::npos) << twice.text;
  EXPECT_NE(twice.text.find("duplicate key"), std::string::npos) << twice.text;

  // an exact number past a double's range is a number like any other
  const io::BatchLine exact = io::answer_batch_line(
      3, R"({"polycone":1,"space":"planar","contacts":[{"point":[1e400,0],"normal":[0,1]}]})",
      "in.jsonl");
  EXPECT_EQ(exact.exit, 0) << exact.text;
}

TEST(Questions, OptionValuesAreCheckedOnceForEveryFrontEnd) {
  EXPECT_EQ(io::length_value("1/4", "--locator-radius", true), Rational(1, 4));
  EXPECT_EQ(io::length_value("0", "--locator-radius", true), 0);
  EXPECT_EQ(io::length_value("0.5", "lattice", false), Rational(1, 2));
  const auto message = [](const std::string& text, bool zero_ok) {
    try {
      io::length_value(text, "--lattice", zero_ok);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("0", false), "--lattice: must be > 0, got 0");
  EXPECT_EQ(message("-1/2", true), "--lattice: must be >= 0, got -1/2");
  EXPECT_EQ(message("x", false), "--lattice: expected a number (such as 1, 0.5 or 1/4), got \"x\"");
  // batch words a bad lattice as the CLI does, after the line
  const std::string line = R"({"question":"fixture","lattice":0,"scene":)" +
                           read(kExamples / "synthesis" / "fixture_l_plate.json") + "}";
  try {
    io::answer_question(line, "in.jsonl:5");
    ADD_FAILURE() << "a lattice of 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "in.jsonl:5: lattice: must be > 0, got 0");
  }
}

}  // namespace
}  // namespace polycone
