#pragma once
// The CLI's subcommands. Each lives in its own file and registers itself on the top-level
// app; main() runs the one that was parsed and maps its exceptions to exit codes.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "output_file.hpp"  // OutputError, write_output
#include "polycone/analysis/displacements.hpp"
#include "polycone/analysis/resists.hpp"

namespace polycone::cli {

struct Command {
  CLI::App* app = nullptr;  ///< the subcommand, owned by the parent app
  /// Runs the subcommand once its options are parsed; returns the exit code. Throws the
  /// library's errors, which main() maps to exit codes.
  std::function<int()> run;
};

/// `--max-pieces N` (FORMATS.md 6), with the same default display and bounds on every
/// command that has it (analyze, modes, cwc); defined in cone_io.cpp.
void add_max_pieces_option(CLI::App* app, std::size_t& value, const std::string& description);

/// `polycone convert FILE [--float] [-o OUT] [--max-rays N] [--benchmark]`.
Command add_convert_command(CLI::App& parent);

/// The cone commands (cone_commands.cpp); inputs are homogeneous cdd files.
/// `polycone dual FILE [--minimal] [-o OUT]`: the polar cone, the other representation.
Command add_dual_command(CLI::App& parent);
/// `polycone intersect A B [--minimal] [-o OUT]`: A n B as an H file (eq. 21).
Command add_intersect_command(CLI::App& parent);
/// `polycone sum A B [--minimal] [-o OUT]`: A + B as a V file (eq. 22).
Command add_sum_command(CLI::App& parent);
/// `polycone project FILE --coords "0 2" [--face] [--minimal] [-o OUT]`: elimination.
Command add_project_command(CLI::App& parent);
/// `polycone info FILE [--json]`: dimensions, pointedness, counts, an interior point.
Command add_info_command(CLI::App& parent);

/// `polycone test nonzero|contains|subset|equal ... [--method M] [--json]` (decide_command.cpp):
/// the answer and its certificate; exit code 0 for yes, 1 for no. Also `test resists`.
Command add_test_command(CLI::App& parent);

/// `polycone test resists SCENE --wrench "f m" [--json]` (resists_command.cpp).
struct ResistsArgs {
  std::string scene;
  std::string wrench;
  bool json = false;
  AnalysisOptions options;
};
int run_resists_test(const ResistsArgs& args);

/// `polycone quality SCENE [--json] [-o OUT]` (quality_command.cpp): the Ferrari-Canny
/// epsilon of the scene's grasp.
Command add_quality_command(CLI::App& parent);

/// `polycone analyze SCENE [--json] [-o OUT] [--max-pieces N] [--svg OUT]`.
Command add_analyze_command(CLI::App& parent);

/// `polycone plot FILE --svg OUT [--title T]` (plot_command.cpp): a cone of R^2 or R^3 and
/// its polar, drawn in SVG.
Command add_plot_command(CLI::App& parent);

/// `polycone cwc SCENE [--span] [-o OUT]`: the contact wrench cone in face form.
Command add_cwc_command(CLI::App& parent);

/// `polycone contacts SCENE [--json] [-o OUT]` (contacts_command.cpp): the contacts derived
/// from the scene's geometry, as a plain scene file.
Command add_contacts_command(CLI::App& parent);

/// `polycone modes SCENE [--friction] [--json] [-o OUT] [--max-modes N]` (modes_command.cpp):
/// the contact modes, each with a witness twist.
Command add_modes_command(CLI::App& parent);

/// `polycone assembly FILE [--json] [-o OUT] [--svg OUT] [--arcs] [--max-cells N]`
/// (assembly_command.cpp): NDBG, separating motions and a disassembly sequence.
Command add_assembly_command(CLI::App& parent);

/// `polycone synth grasp SCENE --fingers K [--all | --best N] [--json] [--threads N]`
/// (synth_command.cpp): grasp synthesis.
Command add_synth_command(CLI::App& parent);

/// `polycone batch [FILE] [--threads N] [-o OUT]` (batch_command.cpp): one JSON question per
/// line, one JSON report per line.
Command add_batch_command(CLI::App& parent);

}  // namespace polycone::cli
