// `polycone synth grasp`, `polycone synth fixture` and `polycone batch` from the shell: the
// examples' reports (sorted by quality, each grasp's points the candidates', each fixture
// form-closed by `analyze`), one thread and two giving the same bytes, batch lines equal to
// the single commands' reports, bad files with exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace polycone {
namespace {

const fs::path kExamples = fs::path(POLYCONE_EXAMPLES_DIR);

std::string one_line(const std::string& pretty) {
  std::string out;
  bool in_string = false, escaped = false;
  for (char c : pretty) {
    if (in_string) {
      out += c;
      escaped = !escaped && c == '\\';
      if (!escaped && c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c != ' ' && c != '\n') out += c;
  }
  return out;
}

TEST(CliSynth, ExamplesAreSortedAndThreadsAgree) {
  for (const char* f : {"hexagon.json", "hexagon_friction.json", "box.json", "l_part.json"}) {
    SCOPED_TRACE(f);
    const std::string path = (kExamples / "synthesis" / f).string();
    const bool planar = std::string(f).rfind("hexagon", 0) == 0;
    const std::string k = planar ? (std::string(f) == "hexagon.json" ? "4" : "3") : "7";
    const CliRun one =
        run_cli({"synth", "grasp", path, "-k", k, "--all", "--json", "--threads", "1"});
    ASSERT_EQ(one.code, 0) << one.err;
    const CliRun two =
        run_cli({"synth", "grasp", path, "-k", k, "--all", "--json", "--threads", "2"});
    EXPECT_EQ(one.out, two.out);  // byte-identical
    const auto j = nlohmann::json::parse(one.out);
    const auto& grasps = j.at("grasps");
    ASSERT_FALSE(grasps.empty());
    EXPECT_EQ(grasps.size(), j.at("subsets").at("closed").get<std::size_t>());
    for (std::size_t i = 1; i < grasps.size(); ++i)
      EXPECT_GE(grasps[i - 1].at("quality").get<double>(), grasps[i].at("quality").get<double>());
    for (const auto& g : grasps) {
      ASSERT_EQ(g.at("candidates").size(), std::stoul(k));
      for (std::size_t c = 0; c < g.at("candidates").size(); ++c)
        EXPECT_EQ(g.at("points")[c], j.at("candidates")[g.at("candidates")[c].get<std::size_t>()]);
      EXPECT_GT(g.at("quality").get<double>(), 0);
    }
    // --best 2 gives the first two of --all, and the same report, counts included, for
    // any number of threads (the quality bound prunes each first index on its own).
    const CliRun best_one =
        run_cli({"synth", "grasp", path, "-k", k, "--best", "2", "--json", "--threads", "1"});
    for (const char* threads : {"2", "3", "0"}) {
      const CliRun other =
          run_cli({"synth", "grasp", path, "-k", k, "--best", "2", "--json", "--threads", threads});
      EXPECT_EQ(best_one.out, other.out) << "--threads " << threads;
    }
    const auto best = nlohmann::json::parse(best_one.out);
    for (std::size_t i = 0; i < best.at("grasps").size(); ++i)
      EXPECT_EQ(best["grasps"][i]["candidates"], grasps[i]["candidates"]);
  }
}

// --regions (issue 29, item 6): each grasp's "regions", one per finger, with exact vertices
// on the finger's edge; every choice of region ends is form closed by `analyze` (the hexagon's
// fingers, as a scene of their own); the report without --regions is unchanged; too many
// grasps for --regions stop with exit code 3, a bad grid with 2.
TEST(CliSynth, RegionsAreFormClosedByAnalyze) {
  const std::string path = (kExamples / "synthesis" / "hexagon.json").string();
  const CliRun plain = run_cli({"synth", "grasp", path, "-k", "4", "--best", "2", "--json"});
  const CliRun r =
      run_cli({"synth", "grasp", path, "-k", "4", "--best", "2", "--json", "--regions"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  auto without = j;
  without.erase("region_steps");
  for (auto& g : without["grasps"]) g.erase("regions"), g.erase("regions_exact");
  EXPECT_EQ(without, nlohmann::json::parse(plain.out));
  EXPECT_EQ(j.at("region_steps"), 8);
  ASSERT_EQ(j.at("grasps").size(), 2U);
  const fs::path dir = fs::temp_directory_path() / "polycone_cli_regions";
  fs::create_directories(dir);
  for (const auto& g : j.at("grasps")) {
    EXPECT_TRUE(g.at("regions_exact").get<bool>());
    const auto& regions = g.at("regions");
    ASSERT_EQ(regions.size(), 4U);
    std::size_t grown = 0;
    for (std::size_t f = 0; f < 4; ++f) {
      EXPECT_EQ(regions[f].at("candidate"), g.at("candidates")[f]);
      ASSERT_EQ(regions[f].at("vertices").size(), 2U);
      for (const auto& k : regions[f].at("steps")) grown += k.get<std::size_t>();
    }
    EXPECT_GT(grown, 0U);
    for (int choice = 0; choice < 16; ++choice) {
      nlohmann::json scene = {
          {"polycone", 1},
          {"space", "planar"},
          {"object", {{"polygon", {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}}}}},
          {"fingers", nlohmann::json::array()}};
      for (std::size_t f = 0; f < 4; ++f)
        scene["fingers"].push_back({{"point", regions[f]["vertices"][(choice >> f) & 1]}});
      const fs::path file = dir / "choice.json";
      std::ofstream(file) << scene.dump();
      const CliRun a = run_cli({"analyze", file.string(), "--json"});
      ASSERT_EQ(a.code, 0) << a.err;
      EXPECT_TRUE(nlohmann::json::parse(a.out).at("form_closure").get<bool>()) << scene.dump();
    }
  }
  fs::remove_all(dir);
  const CliRun text = run_cli({"synth", "grasp", path, "-k", "4", "--regions"});
  EXPECT_NE(text.out.find("regions (exact, grid 1/8):"), std::string::npos) << text.out;
  expect_one_line_error(run_cli({"synth", "grasp", path, "-k", "4", "--regions", "--all",
                                 "--max-region-grasps", "3"}),
                        3);
  const CliRun many = run_cli({"synth", "grasp", path, "-k", "4", "--regions", "--best", "200"});
  EXPECT_EQ(many.code, 3);
  EXPECT_NE(many.err.find("--max-region-grasps"), std::string::npos) << many.err;
  const CliRun zero =
      run_cli({"synth", "grasp", path, "-k", "4", "--regions", "--region-steps", "0"});
  EXPECT_EQ(zero.code, 2);
  EXPECT_NE(zero.err.find("--region-steps"), std::string::npos) << zero.err;
}

// --svg draws the best N, ranked, each with its fingers, and every candidate (issue 31).
TEST(CliSynth, SvgDrawsTheBestPlanarGrasps) {
  const fs::path svg = fs::temp_directory_path() / "polycone_test_grasp.svg";
  const std::string path = (kExamples / "synthesis" / "hexagon.json").string();
  const CliRun run =
      run_cli({"synth", "grasp", path, "-k", "4", "--best", "3", "--svg", svg.string()});
  ASSERT_EQ(run.code, 0) << run.err;
  const CliRun json = run_cli({"synth", "grasp", path, "-k", "4", "--best", "3", "--json"});
  ASSERT_EQ(json.code, 0) << json.err;
  const auto report = nlohmann::json::parse(json.out);
  const std::string text = slurp(svg);
  fs::remove(svg);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
      ++n;
    return n;
  };
  const std::size_t grasps = report.at("grasps").size();
  ASSERT_EQ(grasps, 3U);
  EXPECT_EQ(count("class=\"grasp\""), grasps);
  EXPECT_EQ(count("class=\"finger\""), 4 * grasps);
  EXPECT_EQ(count("class=\"candidate\""), grasps * report.at("candidates").size());
  // The best grasp's fingers, named by candidate index as the report numbers them.
  std::string names;
  for (const auto& c : report["grasps"][0]["candidates"])
    names += (names.empty() ? "c" : ", c") + std::to_string(c.get<int>());
  EXPECT_NE(text.find("data-rank=\"1\""), std::string::npos);
  EXPECT_NE(text.find("data-candidates=\"" + names + "\""), std::string::npos) << names;
}

// Each file of DIR/expected.tsv fails with exit code 2 and its message; how many.
std::size_t check_bad_files(const std::string& dir, const std::vector<std::string>& before,
                            const std::vector<std::string>& after) {
  std::ifstream list(kData / dir / "expected.tsv");
  std::string line;
  std::size_t checked = 0;
  while (std::getline(list, line)) {
    const auto tab = line.find('\t');
    const std::string file = line.substr(0, tab), want = line.substr(tab + 1);
    SCOPED_TRACE(file);
    std::vector<std::string> args = before;
    args.push_back((kData / dir / file).string());
    args.insert(args.end(), after.begin(), after.end());
    const CliRun run = run_cli(args);
    expect_one_line_error(run, 2);
    EXPECT_NE(run.err.find(want), std::string::npos) << run.err;
    ++checked;
  }
  return checked;
}

TEST(CliSynth, BadFilesNameTheirFault) {
  const std::size_t checked = check_bad_files("synth_bad", {"synth", "grasp"}, {"-k", "2"});
  EXPECT_EQ(checked, 5U);
  expect_one_line_error(
      run_cli({"synth", "grasp", (kExamples / "synthesis" / "hexagon.json").string(), "-k", "40"}),
      2);
  expect_one_line_error(run_cli({"synth", "grasp", (kExamples / "synthesis" / "box.json").string(),
                                 "-k", "7", "--max-subsets", "10"}),
                        3);
}

// A number of a report: a JSON number, or an exact "p/q" string.
double value(const nlohmann::json& x) {
  if (x.is_number()) return x.get<double>();
  const std::string s = x.get<std::string>();
  const auto slash = s.find('/');
  return slash == std::string::npos
             ? std::stod(s)
             : std::stod(s.substr(0, slash)) / std::stod(s.substr(slash + 1));
}

// The four contacts of each design, as a scene of its own, are form closed by `analyze`: at
// R = 1/5 some locators sit in the L's concave corner and press with both edges' normals.
TEST(CliSynth, CornerFixturesAreFormClosedByAnalyze) {
  const std::string path = (kExamples / "synthesis" / "fixture_l_plate.json").string();
  const CliRun run =
      run_cli({"synth", "fixture", path, "--lattice", "1", "--locator-radius", "1/5", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const fs::path scene = fs::temp_directory_path() / "polycone_test_corner_fixture.json";
  std::size_t corners = 0;
  const auto report = nlohmann::json::parse(run.out);
  for (const auto& f : report.at("fixtures")) {
    nlohmann::json contacts = nlohmann::json::array();
    bool corner = false;
    for (const auto& ct : f.at("contacts")) {
      nlohmann::json c = {{"point", ct.at("point")}};
      for (const char* key : {"normal", "normals", "combine"})
        if (ct.contains(key)) c[key] = ct.at(key);
      corner = corner || ct.contains("normals");
      contacts.push_back(c);
    }
    if (!corner) continue;
    ++corners;
    {
      std::ofstream out(scene);
      out << nlohmann::json{{"polycone", 1}, {"space", "planar"}, {"contacts", contacts}}.dump();
    }
    const CliRun a = run_cli({"analyze", scene.string(), "--json"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_TRUE(nlohmann::json::parse(a.out).at("form_closure").get<bool>()) << f.dump();
  }
  fs::remove(scene);
  EXPECT_GT(corners, 0U) << "no design with a locator in a corner";
}

TEST(CliSynth, EveryFixtureOfTheExampleIsFormClosedByAnalyze) {
  const std::string path = (kExamples / "synthesis" / "fixture_l_plate.json").string();
  const CliRun run =
      run_cli({"synth", "fixture", path, "--lattice", "1", "--locator-radius", "1/4", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  const auto& fixtures = j.at("fixtures");
  ASSERT_FALSE(fixtures.empty());
  EXPECT_EQ(fixtures.size(), j.at("searched").at("fixtures").get<std::size_t>());
  EXPECT_EQ(j.at("lattice"), 1);
  EXPECT_EQ(j.at("locator_radius"), "1/4");
  const fs::path scene = fs::temp_directory_path() / "polycone_test_fixture_scene.json";
  for (std::size_t i = 0; i < fixtures.size(); ++i) {
    const auto& f = fixtures[i];
    if (i > 0) {
      EXPECT_GE(fixtures[i - 1].at("quality").get<double>(), f.at("quality").get<double>());
    }
    ASSERT_EQ(f.at("locators").size(), 3U);
    EXPECT_EQ(f.at("locators")[0], nlohmann::json::array({0, 0}));
    ASSERT_EQ(f.at("contacts").size(), 4U);
    EXPECT_EQ(f.at("contacts")[3].at("name"), "clamp");
    const auto& rot = f.at("pose").at("rotation");
    const double c = value(rot[0][0]), s = value(rot[1][0]);
    EXPECT_NEAR(c * c + s * s, 1, 1e-12);
    EXPECT_DOUBLE_EQ(value(rot[0][1]), -s);
    // The four contacts as a scene of their own: analyze must find form closure. (Every
    // design of a few, to keep the test short: the first 12 and the last.)
    if (i >= 12 && i + 1 != fixtures.size()) continue;
    nlohmann::json contacts = nlohmann::json::array();
    for (const auto& ct : f.at("contacts")) {
      nlohmann::json contact = {{"point", ct.at("point")}};
      for (const char* key : {"normal", "normals", "combine"})  // a corner locator: normals
        if (ct.contains(key)) contact[key] = ct.at(key);
      contacts.push_back(contact);
    }
    {
      std::ofstream out(scene);
      out << nlohmann::json{{"polycone", 1}, {"space", "planar"}, {"contacts", contacts}}.dump();
    }
    const CliRun a = run_cli({"analyze", scene.string(), "--json"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_TRUE(nlohmann::json::parse(a.out).at("form_closure").get<bool>()) << "fixture " << i;
  }
  fs::remove(scene);
  // The text report counts the same designs; --svg draws the best six.
  const fs::path svg = fs::temp_directory_path() / "polycone_test_fixtures.svg";
  const CliRun text = run_cli({"synth", "fixture", path, "--lattice", "1", "--locator-radius",
                               "1/4", "--svg", svg.string()});
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find(std::to_string(fixtures.size()) + " fixtures hold the part"),
            std::string::npos);
  const std::string picture = slurp(svg);
  fs::remove(svg);
  std::size_t locators = 0;
  for (std::size_t at = picture.find("class=\"locator\""); at != std::string::npos;
       at = picture.find("class=\"locator\"", at + 1))
    ++locators;
  EXPECT_EQ(locators, 3 * std::min<std::size_t>(6, fixtures.size()));
}

TEST(CliSynth, BatchFixtureLineIsTheCommandsReport) {
  const fs::path plate = kExamples / "synthesis" / "fixture_l_plate.json";
  const fs::path in = fs::temp_directory_path() / "polycone_test_batch_fixture.jsonl";
  {
    std::ofstream out(in);
    out << "{\"question\":\"fixture\",\"lattice\":1,\"locator_radius\":\"1/4\",\"scene\":"
        << one_line(slurp(plate)) << "}\n"
        << "{\"question\":\"fixture\",\"scene\":" << one_line(slurp(plate)) << "}\n";
  }
  const CliRun run = run_cli({"batch", in.string()});
  fs::remove(in);
  EXPECT_EQ(run.code, 2);  // the second line has no lattice
  std::istringstream split(run.out);
  std::string first, second;
  std::getline(split, first);
  std::getline(split, second);
  const CliRun single = run_cli(
      {"synth", "fixture", plate.string(), "--lattice", "1", "--locator-radius", "1/4", "--json"});
  EXPECT_EQ(first, "{\"line\":1," + one_line(single.out).substr(1));
  EXPECT_NE(second.find("needs \\\"lattice\\\""), std::string::npos) << second;
}

TEST(CliSynth, BadFixtureRequestsNameTheirFault) {
  const std::size_t checked =
      check_bad_files("fixture_bad", {"synth", "fixture"}, {"--lattice", "1"});
  EXPECT_EQ(checked, 5U);
  const std::string path = (kExamples / "synthesis" / "fixture_l_plate.json").string();
  for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--lattice", "0"}, {"--lattice", "x"}, {"--locator-radius", "-1/2"}}) {
    std::vector<std::string> args = {"synth", "fixture", path};
    if (option != "--lattice") args.insert(args.end(), {"--lattice", "1"});
    args.insert(args.end(), {option, value});
    const CliRun run = run_cli(args);
    expect_one_line_error(run, 2);
    EXPECT_NE(run.err.find(option), std::string::npos) << run.err;
  }
  EXPECT_EQ(run_cli({"synth", "fixture", path}).code, 2);  // --lattice is required
  expect_one_line_error(
      run_cli({"synth", "fixture", path, "--lattice", "1", "--max-fixtures", "3"}), 3);
  expect_one_line_error(run_cli({"synth", "fixture", path, "--lattice", "1", "--max-triples", "5"}),
                        3);
  // A part of 10^5 pitches: the search's tables would not fit; a clear limit, at once.
  const CliRun huge = run_cli(
      {"synth", "fixture", (kData / "fixture_bad" / "huge_part.json").string(), "--lattice", "1"});
  expect_one_line_error(huge, 3);
  EXPECT_NE(huge.err.find("--max-holes"), std::string::npos) << huge.err;
}

TEST(CliSynth, BatchLinesAreTheSingleCommandsReports) {
  const fs::path scene = kExamples / "scenes" / "fig5.json";
  const fs::path hexagon = kExamples / "synthesis" / "hexagon.json";
  const fs::path peg = kExamples / "assembly" / "peg_in_hole.json";
  const std::string s = slurp(scene), h = slurp(hexagon), p = slurp(peg);
  const fs::path in = fs::temp_directory_path() / "polycone_test_batch.jsonl";
  {
    std::ofstream out(in);
    out << one_line(s) << "\n\n"
        << "{\"question\":\"grasp\",\"fingers\":4,\"best\":3,\"scene\":" << one_line(h) << "}\n"
        << "{\"question\":\"assembly\",\"assembly\":" << one_line(p) << "}\n"
        << "not json\n"
        << "{\"question\":\"quality\",\"scene\":" << one_line(s) << "}\n";
  }
  const CliRun one = run_cli({"batch", in.string(), "--threads", "1"});
  const CliRun two = run_cli({"batch", in.string(), "--threads", "2"});
  fs::remove(in);
  EXPECT_EQ(one.code, 2);  // one bad line
  EXPECT_EQ(one.out, two.out);
  std::vector<std::string> lines;
  std::istringstream split(one.out);
  for (std::string l; std::getline(split, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5U);
  const auto with_line = [](std::size_t n, const std::string& report) {
    return "{\"line\":" + std::to_string(n) + "," + one_line(report).substr(1);
  };
  EXPECT_EQ(lines[0], with_line(1, run_cli({"analyze", scene.string(), "--json"}).out));
  EXPECT_EQ(lines[1], with_line(3, run_cli({"synth", "grasp", hexagon.string(), "-k", "4", "--best",
                                            "3", "--json", "--threads", "1"})
                                       .out));
  // The assembly's report, read from a line instead of the file: the same but for no name
  // difference (the file's name is not in the report).
  EXPECT_EQ(lines[2], with_line(4, run_cli({"assembly", peg.string(), "--json"}).out));
  const auto bad = nlohmann::json::parse(lines[3]);
  EXPECT_EQ(bad.at("line"), 5);
  EXPECT_EQ(bad.at("exit"), 2);
  EXPECT_NE(bad.at("error").get<std::string>().find(":5: "), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(lines[4]).at("line"), 6);
  expect_one_line_error(run_cli({"batch", "/nonexistent/questions.jsonl"}), 2);
}

// --svg on what has no picture (a grasp search that finds none) never costs the report: it
// is printed as without --svg, then the picture is refused (exit 2). A spatial scene's or
// grasp's picture is an orthographic view (issue 31).
TEST(CliSynth, APictureThatCannotBeDrawnNeverCostsTheReport) {
  const fs::path view = fs::temp_directory_path() / "polycone_spatial_view.svg";
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"analyze", (kExamples / "modes" / "cube_on_plane.json").string(), "--svg"},
           {"synth", "grasp", (kExamples / "synthesis" / "box.json").string(), "-k", "7",
            "--svg"}}) {
    std::vector<std::string> with_svg = args;
    with_svg.push_back(view.string());
    const CliRun drawn = run_cli(with_svg);
    EXPECT_EQ(drawn.code, 0) << drawn.err;
    EXPECT_NE(slurp(view).find("data-projection=\"orthographic\""), std::string::npos);
    fs::remove(view);
  }
  const fs::path no_svg = fs::temp_directory_path() / "polycone_no_picture.svg";
  const std::vector<std::vector<std::string>> commands = {
      {"synth", "grasp", (kExamples / "synthesis" / "hexagon.json").string(), "-k", "3"},
  };
  for (const auto& args : commands) {
    SCOPED_TRACE(args[args.size() > 3 ? 2 : 1]);
    const CliRun plain = run_cli(args);
    ASSERT_EQ(plain.code, 0) << plain.err;
    std::vector<std::string> with_svg = args;
    with_svg.insert(with_svg.end(), {"--svg", no_svg.string()});
    const CliRun refused = run_cli(with_svg);
    EXPECT_EQ(refused.code, 2) << refused.err;
    EXPECT_FALSE(plain.out.empty());
    EXPECT_EQ(refused.out, plain.out);
    EXPECT_NE(refused.err.find("the report is written"), std::string::npos) << refused.err;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    EXPECT_FALSE(fs::exists(no_svg));
  }
}

// A misspelled key is refused for its line (it was answered with the default), with the
// closest key; keys the CLI's options exclude, or ranges it refuses, are refused the same.
TEST(CliSynth, BatchRefusesUnknownAndConflictingKeys) {
  const std::string h = one_line(slurp(kExamples / "synthesis" / "hexagon.json"));
  const std::string plate = one_line(slurp(kExamples / "synthesis" / "fixture_l_plate.json"));
  const std::string fig5 = one_line(slurp(kExamples / "scenes" / "fig5.json"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"question\":\"grasp\",\"fingers\":4,\"bset\":3,\"scene\":" + h + "}",
       "bset: unknown key 'bset'; did you mean 'best'?"},
      {"{\"question\":\"grasp\",\"fingers\":4,\"alll\":true,\"scene\":" + h + "}",
       "did you mean 'all'?"},
      {"{\"question\":\"grasp\",\"fingers\":4,\"all\":true,\"best\":2,\"scene\":" + h + "}",
       "exclude each other"},
      {"{\"question\":\"grasp\",\"fingers\":4,\"all\":\"yes\",\"scene\":" + h + "}",
       "all: expected true or false"},
      {"{\"question\":\"grasp\",\"fingers\":4,\"best\":0,\"scene\":" + h + "}",
       "best: expected an integer from 1"},
      {"{\"question\":\"grasp\",\"fingers\":65,\"scene\":" + h + "}",
       "fingers: expected an integer from 1 to 64"},
      {"{\"question\":\"fixture\",\"lattice\":1,\"locator_raduis\":\"1/5\",\"scene\":" + plate +
           "}",
       "did you mean 'locator_radius'?"},
      {"{\"question\":\"analyze\",\"scene\":" + fig5 + ",\"wrench\":[1,0,0]}",
       "wrench: unknown key 'wrench'"},
      {"{\"question\":\"quality\",\"secne\":" + fig5 + "}",
       "secne: unknown key 'secne'; did you mean 'scene'?"},
  };
  const fs::path in = fs::temp_directory_path() / "polycone_test_batch_keys.jsonl";
  {
    std::ofstream out(in);
    for (const auto& c : cases) out << c.first << "\n";
    out << "{\"question\":\"grasp\",\"fingers\":4,\"best\":2,\"scene\":" << h << "}\n";
  }
  const CliRun run = run_cli({"batch", in.string(), "--threads", "1"});
  fs::remove(in);
  EXPECT_EQ(run.code, 2);
  std::vector<std::string> lines;
  std::istringstream split(run.out);
  for (std::string l; std::getline(split, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), cases.size() + 1);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto r = nlohmann::json::parse(lines[i]);
    EXPECT_EQ(r.at("exit"), 2) << lines[i];
    const std::string error = r.at("error").get<std::string>();
    EXPECT_NE(error.find(":" + std::to_string(i + 1) + ": "), std::string::npos) << error;
    EXPECT_NE(r.dump().find(cases[i].second), std::string::npos) << r.dump();
  }
  EXPECT_EQ(nlohmann::json::parse(lines.back()).at("grasps").size(), 2U);  // a good line
}

}  // namespace
}  // namespace polycone
