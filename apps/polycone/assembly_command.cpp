// `polycone assembly FILE [--json] [-o OUT] [--svg OUT]`: which parts of an assembly come
// apart, in which directions, in which order (CONVENTIONS.md 7).
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "pictures.hpp"
#include "polycone/assembly/plan.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/io/assembly_file.hpp"
#include "polycone/io/assembly_report.hpp"
#include "polycone/picture/html.hpp"
#include "polycone/picture/svg.hpp"

namespace polycone::cli {
namespace {

struct AssemblyArgs {
  std::string file;
  std::string output;
  std::string svg;
  std::string html;
  bool json = false;
  bool arcs = false;
  std::size_t max_cells = assembly::CellOptions{}.max_cells;
  std::size_t max_sweep_planes = 64;  // accepted for old scripts; no effect (issue 28)
  std::size_t max_pieces = AnalysisOptions{}.max_pieces;
  std::size_t max_convex_pieces = geometry::DecompositionOptions{}.max_pieces;
};

int run_assembly(const AssemblyArgs& args) {
  std::vector<OutputPath> outputs = {{"-o", args.output}};
  if (!args.svg.empty()) outputs.push_back({"--svg", args.svg});
  if (!args.html.empty()) outputs.push_back({"--html", args.html});
  check_outputs(outputs);
  Budget::process().set_limit("max_convex_pieces", args.max_convex_pieces);
  const assembly::Assembly a = args.file == "-" ? io::read_assembly(std::cin, kStdinName)
                                                : io::read_assembly_file(args.file);
  assembly::AssemblyOptions options;
  options.ndbg.cells.max_cells = args.max_cells;
  options.analysis.max_pieces = args.max_pieces;
  assembly::AssemblyPlan plan;
  try {
    plan = assembly::plan_assembly(a, options);
  } catch (const LimitError&) {
    throw;
  } catch (const ParseError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(input_name(args.file) + ": " + e.what());
  }
  // the pictures first: a closed pipe on the report never loses them (pictures.hpp)
  Pictures pictures;
  // planar: a frame per step; spatial: an orthographic view (polycone/picture/svg.hpp)
  pictures.write(args.svg, [&](std::ostream& out) { picture::write_assembly_svg(out, a, plan); });
  if (!args.html.empty()) {
    std::ostringstream json;  // with the arcs: the blocking graph of each cell
    io::write_assembly_json(json, a, plan, io::AssemblyReportOptions{true});
    picture::HtmlView view;
    view.kind = "assembly";
    view.title = a.name;
    view.report_json = json.str();
    view.extra.emplace_back("space", a.space == Space::planar ? "\"planar\"" : "\"spatial\"");
    view.extra.emplace_back("bodies", picture::assembly_bodies_json(a));
    pictures.write(args.html, [&](std::ostream& out) { picture::write_html(out, view); });
  }
  std::ostringstream report;
  if (args.json)
    io::write_assembly_json(report, a, plan, io::AssemblyReportOptions{args.arcs});
  else
    io::write_assembly_text(report, a, plan);
  write_output(args.output, report.str());
  pictures.finish();  // a picture that cannot be drawn never costs the report (FORMATS.md 6)
  return kExitOk;
}

}  // namespace

Command add_assembly_command(CLI::App& parent) {
  auto args = std::make_shared<AssemblyArgs>();
  CLI::App* app = parent.add_subcommand(
      "assembly",
      "Assembly planning: for each part the infinitesimal motions that separate it from the "
      "rest, the non-directional blocking graph (infinitesimal and extended translations), and "
      "a disassembly sequence by translations, reversed into an assembly sequence.");
  app->add_option("FILE", args->file,
                  "Assembly file (JSON, \"polycone\": 1, \"parts\"); - reads the standard input")
      ->required();
  app->add_flag("--json", args->json, "Write the JSON report instead of the text one");
  app->add_flag("--arcs", args->arcs,
                "With --json: list each NDBG cell's blocking arcs [blocker, blocked]");
  app->add_option("-o,--output", args->output,
                  "Write the report to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_option("--svg", args->svg,
                  "Also draw the disassembly of a planar assembly, one frame per step, to OUT")
      ->option_text("OUT");
  app->add_option("--html", args->html,
                  "Also write an interactive 3-D view to OUT (one HTML file, works offline): "
                  "each step animated along its direction, the blocking graph beside it")
      ->option_text("OUT");
  app->add_option("--max-cells", args->max_cells,
                  "Largest number of cells of an arrangement of directions; past it, stop with "
                  "exit code 3")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
  app->add_option("--max-sweep-planes", args->max_sweep_planes,
                  "No effect, accepted for old scripts: the spatial NDBG is built from the "
                  "blocking cones' boundaries, complete at any size")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(0), std::size_t(1) << 20));
  app->add_option("--max-convex-pieces", args->max_convex_pieces,
                  "Largest number of convex pieces of one part's shape (a nonconvex mesh is cut "
                  "into convex pieces); past it, stop with exit code 3")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
  add_max_pieces_option(app, args->max_pieces,
                        "Largest number of partial pieces examined for the \"any\" contacts of "
                        "one separating motion; past it, stop with exit code 3");
  return {app, [args] { return run_assembly(*args); }};
}

}  // namespace polycone::cli
