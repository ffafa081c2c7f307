// `polycone plot FILE --svg OUT`: a picture of a cone of R^2 or R^3 and its polar, as the
// paper's Fig. 4 draws "a PCC and its polar".
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/picture/html.hpp"
#include "polycone/picture/svg.hpp"

namespace polycone::cli {
namespace {

struct PlotArgs {
  std::string file;
  std::string svg;
  std::string html;
  std::string title;
};

// `plot --html` on a polytope or polyhedron of R^2 or R^3 (an inhomogeneous cdd file): its
// vertices and its facets, each found from the other by an exact conversion.
void write_polytope_page(std::ostream& out, const io::CddMatrix& m, const std::string& name,
                         const std::string& title) {
  const std::size_t d = m.cols - 1;
  if (d != 2 && d != 3)
    throw InputError(name + ": plot draws polytopes of R^2 and R^3; this one lives in R^" +
                     std::to_string(d));
  const io::CddMatrix other = io::convert(m);
  const io::CddMatrix& h = m.representation == io::Representation::H ? m : other;
  const io::CddMatrix& v = m.representation == io::Representation::H ? other : m;
  std::vector<std::vector<Rational>> vertices;
  for (const auto& row : v.rows)
    if (row[0] != 0) {
      std::vector<Rational> p;
      for (std::size_t k = 1; k < row.size(); ++k) p.push_back(row[k] / row[0]);
      vertices.push_back(p);
    }
  if (vertices.size() + h.linearity.size() < v.rows.size() || vertices.empty())
    throw InputError(name +
                     ": --html draws bounded polytopes; this polyhedron is unbounded "
                     "or empty");
  std::vector<std::vector<Rational>> facets;
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    facets.push_back(h.rows[i]);
    if (std::binary_search(h.linearity.begin(), h.linearity.end(), i)) {
      std::vector<Rational> minus = h.rows[i];
      for (auto& x : minus) x = -x;
      facets.push_back(minus);
    }
  }
  picture::write_polytope_html(out, vertices, facets, title);
}

int run_plot(const PlotArgs& args) {
  if (args.svg.empty() && args.html.empty())
    throw InputError("plot: give --svg OUT, --html OUT or both");
  std::vector<OutputPath> outputs;
  if (!args.svg.empty()) outputs.push_back({"--svg", args.svg});
  if (!args.html.empty()) outputs.push_back({"--html", args.html});
  check_outputs(outputs);
  const std::string name = input_name(args.file);
  const io::CddMatrix m = read_cdd_input(args.file);
  const std::string label =
      args.title.empty() ? std::filesystem::path(name).filename().string() : args.title;
  if (!io::is_homogeneous(m) && !args.html.empty()) {
    std::ostringstream page;
    write_polytope_page(page, m, name, label);
    write_output(args.html, page.str());
    if (args.svg.empty()) return kExitOk;
  }
  if (!io::is_homogeneous(m) && !args.svg.empty()) {  // a polytope: its vertices and facets
    picture::SvgOptions polytope_options;
    polytope_options.title = args.title;
    std::ostringstream picture;
    picture::write_polytope_svg(picture, m, name, polytope_options);
    write_output(args.svg, picture.str());
    return kExitOk;
  }
  const ConeFile in = cone_file_of(m, name);
  const std::size_t d = in.cone.ambient_dim();
  if (d != 2 && d != 3)
    throw InputError(in.path + ": plot draws cones of R^2 and R^3; this cone lives in R^" +
                     std::to_string(d));
  picture::SvgOptions options;
  options.title = args.title;
  // Draw into memory first, so that a failure leaves no half-written file behind.
  if (!args.html.empty()) {
    std::ostringstream page;
    picture::write_cone_html(page, in.cone, label);
    write_output(args.html, page.str());
  }
  if (!args.svg.empty()) {
    std::ostringstream picture;
    picture::write_cone_svg(picture, in.cone, std::filesystem::path(in.path).filename().string(),
                            options);
    write_output(args.svg, picture.str());
  }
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
  app->add_option("--svg", args->svg, "Write the picture to OUT (SVG)")->option_text("OUT");
  app->add_option("--html", args->html,
                  "Write an interactive 3-D view to OUT (one HTML file, works offline): the cone "
                  "and its polar, or a polytope (an inhomogeneous file) with its vertices and "
                  "facets")
      ->option_text("OUT");
  app->add_option("--title", args->title, "Title of the picture (default: the file's name)");
  return {app, [args] { return run_plot(*args); }};
}

}  // namespace polycone::cli
