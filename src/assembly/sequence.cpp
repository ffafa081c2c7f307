#include "polycone/assembly/sequence.hpp"

#include <algorithm>
#include <iterator>
#include <optional>
#include <tuple>

#include "polycone/core/budget.hpp"

namespace polycone::assembly {

namespace {

// The best set `group` can lose along one cell's direction: a part that nothing in the
// group blocks (the first one), else the smallest source component; never a fixed part,
// never the whole group.
std::optional<PartSet> removable_in(const Assembly& a, const BlockingGraph& g,
                                    const PartSet& group) {
  for (std::size_t j : g.free_parts(group))
    if (!a.parts[j].fixed) return PartSet{j};
  std::optional<PartSet> best;
  for (PartSet& c : removable_sets(a, g, group))
    if (!best || c.size() < best->size()) best = std::move(c);
  return best;
}

bool splittable(const Assembly& a, const PartSet& group) {
  return group.size() > 1 &&
         std::any_of(group.begin(), group.end(), [&](std::size_t i) { return !a.parts[i].fixed; });
}

struct Group {
  PartSet parts;
  /// Per cell: the set the group can lose along it, computed once.
  std::vector<std::optional<PartSet>> removable;
};

}  // namespace

Sequence plan_sequence(const Assembly& a, const Ndbg& extended) {
  Sequence out;
  std::vector<Group> groups;
  const auto add_group = [&](PartSet parts) {
    Group g;
    g.parts = std::move(parts);
    if (splittable(a, g.parts)) {
      g.removable.reserve(extended.cells.size());
      for (const NdbgCell& c : extended.cells) {
        check_time_limit("the disassembly sequence");
        g.removable.push_back(removable_in(a, c.graph, g.parts));
      }
    }
    groups.push_back(std::move(g));
  };
  add_group(all_parts(a));
  const Vector* last = nullptr;
  // Plain directions first: the sum of the absolute entries ((0, 0, 1) before (0, -1, 3)).
  std::vector<Integer> simplicity;
  for (const NdbgCell& c : extended.cells) {
    Integer sum = 0;
    for (const Integer& x : c.cell.direction) sum += abs(x);
    simplicity.push_back(sum);
  }
  while (true) {
    // (changes direction, size of the set, the direction's size, group, cell)
    std::optional<std::tuple<bool, std::size_t, Integer, std::size_t, std::size_t>> best;
    for (std::size_t gi = 0; gi < groups.size(); ++gi)
      for (std::size_t ci = 0; ci < groups[gi].removable.size(); ++ci) {
        const auto& s = groups[gi].removable[ci];
        if (!s) continue;
        const bool change = last && extended.cells[ci].cell.direction != *last;
        const auto key = std::make_tuple(change, s->size(), simplicity[ci], gi, ci);
        if (!best || key < *best) best = key;
      }
    if (!best) break;
    const auto [change, size, plain, gi, ci] = *best;
    Step step;
    step.remove = *groups[gi].removable[ci];
    std::set_difference(groups[gi].parts.begin(), groups[gi].parts.end(), step.remove.begin(),
                        step.remove.end(), std::back_inserter(step.from));
    step.direction = extended.cells[ci].cell.direction;
    step.cell = ci;
    if (change) ++out.direction_changes;
    out.steps.push_back(step);
    last = &extended.cells[ci].cell.direction;
    // The group becomes `from`; `remove` goes on as a group of its own.
    groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(gi));
    add_group(step.from);
    add_group(step.remove);
  }
  for (const Group& g : groups)
    if (splittable(a, g.parts)) out.blocked.push_back(g.parts);
  std::sort(out.blocked.begin(), out.blocked.end());
  out.disassemblable = out.blocked.empty();
  out.decided = out.disassemblable || (extended.complete && extended.exact);
  return out;
}

}  // namespace polycone::assembly
