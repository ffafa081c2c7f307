// `polycone cwc SCENE`: the contact wrench cone of a scene, span -> face (the H-form used
// for multi-contact balance), written as a cdd H file.
#include <memory>
#include <string>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "pictures.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/picture/html.hpp"

namespace polycone::cli {
namespace {

struct CwcArgs {
  std::string file;
  std::string output;
  std::string html;
  bool span = false;
  bool circumscribed = false;
  std::size_t max_pieces = AnalysisOptions{}.max_pieces;
  std::size_t max_rays = ConversionOptions{}.max_rays;
};

int run_cwc(const CwcArgs& args) {
  std::vector<OutputPath> outputs = {{"-o", args.output}};
  if (!args.html.empty()) outputs.push_back({"--html", args.html});
  check_outputs(outputs);
  const io::SceneFile file = read_scene_input(args.file);
  const Scene scene = io::scene_with_contacts(file);
  AnalysisOptions options;
  options.max_pieces = args.max_pieces;
  Cone cwc = contact_wrench_cone(
      scene, options,
      args.circumscribed ? FrictionPyramid::circumscribed : FrictionPyramid::inscribed);
  ConversionOptions conversion;
  conversion.max_rays = args.max_rays;
  cwc.set_conversion_options(conversion);
  Pictures pictures;  // before the report (pictures.hpp)
  if (!args.html.empty()) {
    picture::HtmlView view;
    view.kind = "cwc";
    view.title = scene.name;
    view.file = &file;
    view.scene = &scene;
    view.extra.emplace_back("cwc", picture::cone_json(cwc));
    pictures.write(args.html, [&](std::ostream& out) {
      // the cone drawn beside the scene: whole in the plane, projected in space
      view.extra.emplace_back("cwc_views", picture::wrench_cone_views_json(cwc, scene.space));
      picture::write_html(out, view);
    });
  }
  if (args.span)  // the generating wrenches as given, or the minimal span of an intersection
    write_cone_form(cwc.stored_span() ? *cwc.stored_span() : cwc.span(), args.output);
  else
    write_cone_form(cwc.face(), args.output);
  pictures.finish();
  return kExitOk;
}

}  // namespace

Command add_cwc_command(CLI::App& parent) {
  auto args = std::make_shared<CwcArgs>();
  CLI::App* app = parent.add_subcommand(
      "cwc",
      "The contact wrench cone of a scene: the wrenches [f; x cross f] of every contact's "
      "friction-cone edges, converted to face form (H-representation, minimal).");
  app->add_option("SCENE", args->file,
                  "Scene file (JSON, \"polycone\": 1); - reads the standard input")
      ->required();
  app->add_option("-o,--output", args->output, "Write to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_option("--html", args->html,
                  "Also write an interactive 3-D view to OUT (one HTML file, works offline)")
      ->option_text("OUT");
  app->add_flag("--span", args->span,
                "Write the generating wrenches (V-representation) instead of the face form");
  app->add_flag(
      "--circumscribed", args->circumscribed,
      "Spatial friction: circumscribed pyramids (every face tangent to or outside the "
      "Coulomb cone: a cone that holds the true CWC) instead of inscribed ones (inside it)");
  add_max_pieces_option(app, args->max_pieces,
                        "Largest number of nodes of the tree over the \"any\" contacts' choices; "
                        "past it, stop with exit code 3");
  app->add_option("--max-rays", args->max_rays,
                  "Largest number of rays held at any step of the conversion to face form; "
                  "past it, stop with exit code 3")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
  return {app, [args] { return run_cwc(*args); }};
}

}  // namespace polycone::cli
