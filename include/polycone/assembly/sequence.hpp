#pragma once
// Disassembly sequences by translations to infinity (CONVENTIONS.md 7), read off the
// extended NDBG.
//
// The parts start as one group. A step takes a group G still together and splits it into
// `remove` and `from` = G - remove, translating `remove` along `direction` to infinity with
// no part of it ever meeting the interior of a part of `from`; fixed parts are never in
// `remove`. The sequence is complete when every group left is one part or holds only
// fixed parts.
//
// What the search guarantees:
// - every step is right by construction: no arc of the direction's blocking graph enters
//   `remove` from `from`, and the graph is that of the sweeps, exact (see blocking.hpp);
// - it is complete for these motions (two-handed, each step one translation to infinity)
//   when the NDBG is complete and exact: a group that can be split at all is split, and a
//   split never spoils what is left, since a sequence for G, restricted to a subset of G,
//   is a sequence for that subset (removing parts removes obstacles only). So
//   `disassemblable` is false only when no such sequence exists;
// - the number of steps is the same for every complete sequence (each step adds one group,
//   and the end has one group per moving part, plus one for the fixed parts), so it is
//   minimal; direction changes are kept few greedily, not minimal: each step takes, where it
//   can, the previous step's direction, then the smallest set, then the plainest direction
//   (least sum of absolute entries), then the earliest group and the first cell.
#include <cstddef>
#include <vector>

#include "polycone/assembly/ndbg.hpp"

namespace polycone::assembly {

struct Step {
  PartSet remove;
  PartSet from;
  /// The translation of `remove`, a primitive integer vector.
  Vector direction;
  /// The NDBG cell it was read from.
  std::size_t cell = 0;
};

struct Sequence {
  bool disassemblable = false;
  /// Always true: the extended NDBG is complete and exact, so `disassemblable` false means
  /// that no sequence exists (kept for the reports, where false was "undetermined").
  bool decided = true;
  std::vector<Step> steps;
  /// The groups that no step splits (empty when disassemblable).
  std::vector<PartSet> blocked;
  /// Steps whose direction differs from the step before.
  std::size_t direction_changes = 0;
};

/// A disassembly sequence from the extended NDBG of the assembly.
Sequence plan_sequence(const Assembly& a, const Ndbg& extended);

}  // namespace polycone::assembly
