// `polycone quality SCENE [--json] [-o OUT]`: the Ferrari-Canny epsilon of the scene's grasp
// (CONVENTIONS.md 6, analysis/quality.hpp), beside the exact force-closure verdict it must
// agree with. A report, not a yes/no test: exit code 0 whether or not the grasp closes.
#include <memory>
#include <sstream>
#include <string>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "pictures.hpp"
#include "polycone/io/quality_report.hpp"

namespace polycone::cli {
namespace {

struct QualityArgs {
  std::string file;
  std::string output;
  std::string html;
  bool json = false;
  std::string friction_model = "coulomb";
  AnalysisOptions options;
};

int run_quality(QualityArgs& args) {
  std::vector<OutputPath> outputs = {{"-o", args.output}};
  if (!args.html.empty()) outputs.push_back({"--html", args.html});
  check_outputs(outputs);
  const io::SceneFile file = read_scene_input(args.file);
  const Scene scene = io::scene_with_contacts(file);
  args.options.friction_model = args.friction_model == "pyramid"
                                    ? AnalysisOptions::FrictionModel::pyramid
                                    : AnalysisOptions::FrictionModel::coulomb;
  const io::QualityReport r = io::measure_quality(scene, io::quality_frame(file), args.options);
  Pictures pictures;  // before the report (pictures.hpp)
  pictures.write_page(args.html, "quality", &file, scene,
                      [&](std::ostream& json) { io::write_quality_json(json, scene, r); });
  std::ostringstream out;
  if (args.json)
    io::write_quality_json(out, scene, r);
  else
    io::write_quality_text(out, r);
  write_output(args.output, out.str());
  pictures.finish();
  return kExitOk;
}

}  // namespace

Command add_quality_command(CLI::App& parent) {
  auto args = std::make_shared<QualityArgs>();
  CLI::App* app = parent.add_subcommand(
      "quality",
      "The Ferrari-Canny epsilon of a scene's grasp: the radius of the largest ball about the "
      "origin inside the convex hull of the contacts' unit wrenches (moments about the "
      "centroid divided by the torque scale), from the exact hull; 0 when not force-closed.");
  app->add_option("SCENE", args->file,
                  "Scene file (JSON, \"polycone\": 1); - reads the standard input")
      ->required();
  app->add_flag("--json", args->json, "Write a JSON report instead of the text one");
  app->add_option("-o,--output", args->output, "Write to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_option("--html", args->html,
                  "Also write an interactive 3-D view to OUT (one HTML file, works offline)")
      ->option_text("OUT");
  app->add_option("--friction-model", args->friction_model,
                  "Spatial friction: coulomb (the pyramids refined until force closure is "
                  "decided for the true cones) or pyramid (the scene's inscribed pyramids)")
      ->capture_default_str()
      ->check(CLI::IsMember({"coulomb", "pyramid"}));
  app->add_option("--max-friction-edges", args->options.max_friction_edges,
                  "Coulomb model: the most pyramid edges per contact the refinement may use")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(3), std::size_t(1) << 16));
  add_max_pieces_option(app, args->options.max_pieces,
                        "Largest number of choices of the \"any\" contacts' normals (one hull "
                        "each); past it, stop with exit code 3");
  return {app, [args] { return run_quality(*args); }};
}

}  // namespace polycone::cli
