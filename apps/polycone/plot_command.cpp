// `polycone plot FILE --svg OUT`: a picture of a cone of R^2 or R^3 and its polar, as the
// paper's Fig. 4 draws "a PCC and its polar".
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/picture/svg.hpp"

namespace polycone::cli {
namespace {

struct PlotArgs {
  std::string file;
  std::string svg;
  std::string title;
};

int run_plot(const PlotArgs& args) {
  check_outputs({{"--svg", args.svg}});
  const ConeFile in = read_cone_file(args.file);
  const std::size_t d = in.cone.ambient_dim();
  if (d != 2 && d != 3)
    throw InputError(in.path + ": plot draws cones of R^2 and R^3; this cone lives in R^" +
                     std::to_string(d));
  picture::SvgOptions options;
  options.title = args.title;
  // Draw into memory first, so that a failure leaves no half-written file behind.
  std::ostringstream picture;
  picture::write_cone_svg(picture, in.cone, std::filesystem::path(in.path).filename().string(),
                          options);
  write_output(args.svg, picture.str());
  return kExitOk;
}

}  // namespace

Command add_plot_command(CLI::App& parent) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* app = parent.add_subcommand(
      "plot",
      "Draw a cone of R^2 or R^3 (homogeneous cdd .ine/.ext file) and its polar as an SVG "
      "picture: the wedges in R^2, plane sections in R^3.");
  app->add_option("FILE", args->file,
                  "Cone file (cdd format, first column all zero); - reads the standard input")
      ->required();
  app->add_option("--svg", args->svg, "Write the picture to OUT (SVG)")
      ->option_text("OUT")
      ->required();
  app->add_option("--title", args->title, "Title of the picture (default: the file's name)");
  return {app, [args] { return run_plot(*args); }};
}

}  // namespace polycone::cli
