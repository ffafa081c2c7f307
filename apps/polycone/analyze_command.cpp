// `polycone analyze SCENE [--json]`: the paper's analyses of a scene file (CONVENTIONS.md 3-4).
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "pictures.hpp"
#include "polycone/analysis/analyze.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/picture/html.hpp"
#include "polycone/picture/svg.hpp"

namespace polycone::cli {
namespace {

struct AnalyzeArgs {
  std::string file;
  std::string output;  // empty: stdout
  std::string svg;     // empty: no picture
  std::string html;    // empty: no 3-D view
  bool json = false;
  bool exact = false;
  std::string friction_model = "coulomb";
  std::size_t max_friction_edges = AnalysisOptions{}.max_friction_edges;
  std::size_t max_pieces = AnalysisOptions{}.max_pieces;
};

int run_analyze(const AnalyzeArgs& args) {
  std::vector<OutputPath> outputs = {{"-o", args.output}};
  if (!args.svg.empty()) outputs.push_back({"--svg", args.svg});
  if (!args.html.empty()) outputs.push_back({"--html", args.html});
  check_outputs(outputs);
  const io::SceneFile file = read_scene_input(args.file);
  const Scene scene = io::scene_with_contacts(file);
  AnalysisOptions options;
  options.max_pieces = args.max_pieces;
  options.friction_model = args.friction_model == "pyramid"
                               ? AnalysisOptions::FrictionModel::pyramid
                               : AnalysisOptions::FrictionModel::coulomb;
  options.max_friction_edges = args.max_friction_edges;
  const Analysis a = analyze(scene, options);
  // the pictures first: a closed pipe on the report never loses them (pictures.hpp)
  Pictures pictures;
  // planar: the scene picture; spatial: an orthographic view (polycone/picture/svg.hpp)
  pictures.write(args.svg,
                 [&](std::ostream& out) { picture::write_scene_svg(out, file, scene, a); });
  pictures.write(args.html,
                 [&](std::ostream& out) { picture::write_scene_html(out, file, scene, a); });
  std::ostringstream report;
  if (args.json)
    io::write_analysis_json(report, scene, a);
  else
    io::write_analysis_text(report, scene, a, io::TextReportOptions{args.exact});
  write_output(args.output, report.str());
  pictures.finish();  // a picture that cannot be drawn never costs the report (FORMATS.md 6)
  return kExitOk;
}

}  // namespace

Command add_analyze_command(CLI::App& parent) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* app = parent.add_subcommand(
      "analyze",
      "Analyze a scene file (JSON): form closure, accessibility, the admissible displacement "
      "and force sets, hybrid control spaces and force closure.");
  app->add_option("SCENE", args->file,
                  "Scene file (JSON, \"polycone\": 1); - reads the standard input")
      ->required();
  app->add_flag("--json", args->json, "Write the JSON report instead of the text one");
  app->add_option("--friction-model", args->friction_model,
                  "Spatial friction in force closure: coulomb (the true cones, certified by "
                  "inscribed and circumscribed pyramids) or pyramid (the inscribed pyramids alone)")
      ->capture_default_str()
      ->check(CLI::IsMember({"coulomb", "pyramid"}));
  app->add_option("--max-friction-edges", args->max_friction_edges,
                  "Coulomb model: the most pyramid edges per contact the refinement may use; "
                  "past it the verdict is undetermined")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(3), std::size_t(1) << 16));
  app->add_flag("--exact", args->exact,
                "Text report: show every vector as exact integers (by default a vector with an "
                "integer of more than 12 digits is shown as scaled decimals, ~[...])");
  app->add_option("-o,--output", args->output,
                  "Write the report to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_option("--svg", args->svg,
                  "Also draw the scene and its analysis to OUT (SVG; an orthographic view of a "
                  "spatial scene)")
      ->option_text("OUT");
  app->add_option("--html", args->html,
                  "Also write an interactive 3-D view of the scene and its analysis to OUT (one "
                  "HTML file, works offline)")
      ->option_text("OUT");
  add_max_pieces_option(app, args->max_pieces,
                        "Largest number of partial pieces examined for the union of cones; past "
                        "it, stop with exit code 3");
  return {app, [args] { return run_analyze(*args); }};
}

}  // namespace polycone::cli
