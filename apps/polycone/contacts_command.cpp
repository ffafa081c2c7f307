// `polycone contacts SCENE [--json] [-o OUT]`: the contacts derived from a scene's geometry
// (CONVENTIONS.md 5), as a plain scene that reads back to the same analysis.
#include <memory>
#include <sstream>
#include <string>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "pictures.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone::cli {
namespace {

struct ContactsArgs {
  std::string file;
  std::string output;
  std::string html;
  bool json = false;  // the only format; accepted so that scripts can say what they expect
};

int run_contacts(const ContactsArgs& args) {
  std::vector<OutputPath> outputs = {{"-o", args.output}};
  if (!args.html.empty()) outputs.push_back({"--html", args.html});
  check_outputs(outputs);
  const io::SceneFile file = read_scene_input(args.file);
  const Scene scene = io::scene_with_contacts(file);
  Pictures pictures;  // before the report (pictures.hpp)
  pictures.write_page(args.html, "contacts", &file, scene, [](std::ostream&) {});
  std::ostringstream text;
  io::write_scene_json(text, scene, io::quality_frame(file), io::scene_outline(file));
  write_output(args.output, text.str());
  pictures.finish();
  return kExitOk;
}

}  // namespace

Command add_contacts_command(CLI::App& parent) {
  auto args = std::make_shared<ContactsArgs>();
  CLI::App* app = parent.add_subcommand(
      "contacts",
      "The contacts of a scene, derived from its geometry (object, fingers, environment), "
      "written as a plain scene file (JSON) with each contact's kind and what it touches; "
      "hand-written contacts are kept as they are.");
  app->add_option("SCENE", args->file,
                  "Scene file (JSON, \"polycone\": 1); - reads the standard input")
      ->required();
  app->add_flag("--json", args->json, "Write JSON (the default and only format: a scene file)");
  app->add_option("-o,--output", args->output, "Write to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_option("--html", args->html,
                  "Also write an interactive 3-D view to OUT (one HTML file, works offline)")
      ->option_text("OUT");
  return {app, [args] { return run_contacts(*args); }};
}

}  // namespace polycone::cli
