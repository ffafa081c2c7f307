#pragma once
// The report of `polycone assembly` (docs/FORMATS.md section 9): the NDBG, the separating
// motions and a disassembly sequence, as JSON for programs and text for people.
#include <iosfwd>

#include "polycone/assembly/assembly.hpp"
#include "polycone/assembly/plan.hpp"

namespace polycone::io {

struct AssemblyReportOptions {
  /// Write each NDBG cell's arcs (blocker, blocked): O(parts^2) per cell.
  bool arcs = false;
};

/// The JSON report (see docs/FORMATS.md section 9): "polycone", "name", "space", "parts",
/// "touching", "motions", "ndbg" {"infinitesimal", "extended"}, "disassemblable",
/// "sequence", "blocked", "direction_changes", "assembly_sequence".
void write_assembly_json(std::ostream& out, const assembly::Assembly& a,
                         const assembly::AssemblyPlan& plan,
                         const AssemblyReportOptions& options = {});

/// The same for people.
void write_assembly_text(std::ostream& out, const assembly::Assembly& a,
                         const assembly::AssemblyPlan& plan);

}  // namespace polycone::io
