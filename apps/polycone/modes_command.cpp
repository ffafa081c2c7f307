// `polycone modes SCENE [--friction] [--json]`: the scene's contact modes, each with an exact
// witness twist (CONVENTIONS.md 8).
#include <memory>
#include <sstream>
#include <string>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "pictures.hpp"
#include "polycone/analysis/modes.hpp"
#include "polycone/io/modes_report.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone::cli {
namespace {

struct ModesArgs {
  std::string file;
  std::string output;  // empty: stdout
  std::string html;
  bool json = false;
  bool friction = false;
  std::size_t max_modes = ModesOptions{}.max_modes;
  std::size_t max_pieces = AnalysisOptions{}.max_pieces;
};

int run_modes(const ModesArgs& args) {
  std::vector<OutputPath> outputs = {{"-o", args.output}};
  if (!args.html.empty()) outputs.push_back({"--html", args.html});
  check_outputs(outputs);
  const io::SceneFile file = read_scene_input(args.file);
  const Scene scene = io::scene_with_contacts(file);
  ModesOptions options;
  options.friction = args.friction;
  options.max_modes = args.max_modes;
  options.analysis.max_pieces = args.max_pieces;
  const ContactModes modes = contact_modes(scene, options);
  Pictures pictures;  // before the report (pictures.hpp)
  pictures.write_page(args.html, "modes", &file, scene,
                      [&](std::ostream& out) { io::write_modes_json(out, scene, modes); });
  std::ostringstream report;
  if (args.json)
    io::write_modes_json(report, scene, modes);
  else
    io::write_modes_text(report, scene, modes);
  write_output(args.output, report.str());
  pictures.finish();
  return kExitOk;
}

}  // namespace

Command add_modes_command(CLI::App& parent) {
  auto args = std::make_shared<ModesArgs>();
  CLI::App* app = parent.add_subcommand(
      "modes",
      "The contact modes of a scene (JSON): which contacts stay in contact and which separate "
      "(the faces of the admissible displacement cone), and with --friction which stick or "
      "slide; each with an exact witness displacement.");
  app->add_option("SCENE", args->file,
                  "Scene file (JSON, \"polycone\": 1); - reads the standard input")
      ->required();
  app->add_flag("--friction", args->friction,
                "Split each contacting mode into sticking/sliding modes (planar: left or right; "
                "spatial: the signs along two tangent axes)");
  app->add_flag("--json", args->json, "Write the JSON report instead of the text one");
  app->add_option("-o,--output", args->output,
                  "Write the report to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_option("--html", args->html,
                  "Also write an interactive 3-D view to OUT (one HTML file, works offline)")
      ->option_text("OUT");
  app->add_option("--max-modes", args->max_modes,
                  "Largest number of modes reported (with --friction: sticking/sliding modes), "
                  "of faces of one piece and of cells of one contacting mode; past it, stop "
                  "with exit code 3")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
  add_max_pieces_option(app, args->max_pieces,
                        "Largest number of partial pieces examined for the \"any\" contacts; past "
                        "it, stop with exit code 3");
  return {app, [args] { return run_modes(*args); }};
}

}  // namespace polycone::cli
