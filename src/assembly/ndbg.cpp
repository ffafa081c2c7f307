#include "polycone/assembly/ndbg.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "polycone/core/budget.hpp"

namespace polycone::assembly {

namespace {

constexpr std::size_t kWord = 64;

}  // namespace

BlockingGraph::BlockingGraph(std::size_t parts)
    : parts_(parts), words_((parts + kWord - 1) / kWord), blockers_(parts * words_, 0) {}

void BlockingGraph::set_blocks(std::size_t blocker, std::size_t blocked) {
  blockers_[blocked * words_ + blocker / kWord] |= std::uint64_t{1} << (blocker % kWord);
}

bool BlockingGraph::blocks(std::size_t blocker, std::size_t blocked) const {
  return (blockers_[blocked * words_ + blocker / kWord] >> (blocker % kWord)) & 1U;
}

std::vector<std::pair<std::size_t, std::size_t>> BlockingGraph::arcs() const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t j = 0; j < parts_; ++j)
    for (std::size_t i = 0; i < parts_; ++i)
      if (blocks(i, j)) out.emplace_back(i, j);
  return out;
}

PartSet BlockingGraph::free_parts(const PartSet& group) const {
  std::vector<std::uint64_t> mask(words_, 0);
  for (std::size_t i : group) mask[i / kWord] |= std::uint64_t{1} << (i % kWord);
  PartSet out;
  for (std::size_t j : group) {
    const std::uint64_t* row = &blockers_[j * words_];
    std::uint64_t hit = 0;
    for (std::size_t w = 0; w < words_; ++w) hit |= row[w] & mask[w];
    if (hit == 0) out.push_back(j);  // a part never blocks itself
  }
  return out;
}

std::vector<PartSet> BlockingGraph::source_components(const PartSet& group) const {
  std::vector<std::uint64_t> mask(words_, 0);
  for (std::size_t i : group) mask[i / kWord] |= std::uint64_t{1} << (i % kWord);
  const auto has = [&](const std::vector<std::uint64_t>& set, std::size_t i) {
    return ((set[i / kWord] >> (i % kWord)) & 1U) != 0;
  };
  // ancestors[x]: the members of the group from which an arc path reaches x, x included,
  // grown a frontier at a time by OR-ing the frontier's rows of blockers.
  std::vector<std::vector<std::uint64_t>> ancestors(parts_);
  for (std::size_t x : group) {
    std::vector<std::uint64_t> seen(words_, 0), frontier(words_, 0), next(words_, 0);
    seen[x / kWord] = frontier[x / kWord] = std::uint64_t{1} << (x % kWord);
    bool grew = true;
    while (grew) {
      std::fill(next.begin(), next.end(), 0);
      for (std::size_t y : group)
        if (has(frontier, y))
          for (std::size_t w = 0; w < words_; ++w) next[w] |= blockers_[y * words_ + w];
      grew = false;
      for (std::size_t w = 0; w < words_; ++w) {
        next[w] &= mask[w] & ~seen[w];
        seen[w] |= next[w];
        grew = grew || next[w] != 0;
      }
      frontier.swap(next);
    }
    ancestors[x] = std::move(seen);
  }
  std::vector<PartSet> out;
  std::vector<bool> done(parts_, false);
  for (std::size_t x : group) {
    if (done[x]) continue;
    // x's component is a source when every ancestor of x is also reached from x.
    bool source = true;
    PartSet comp;
    for (std::size_t y : group) {
      if (!has(ancestors[x], y)) continue;
      if (!has(ancestors[y], x)) {
        source = false;
        continue;
      }
      comp.push_back(y);
      done[y] = true;
    }
    if (source) out.push_back(comp);
  }
  return out;
}

std::vector<PartSet> removable_sets(const Assembly& a, const BlockingGraph& g,
                                    const PartSet& group) {
  std::vector<PartSet> out;
  for (PartSet& c : g.source_components(group)) {
    if (c.size() == group.size()) continue;
    if (std::any_of(c.begin(), c.end(), [&](std::size_t i) { return a.parts[i].fixed; })) continue;
    out.push_back(std::move(c));
  }
  return out;
}

BlockingGraph blocking_graph(const Relations& r, Motion motion, const Vector& v) {
  BlockingGraph g(r.parts);
  for (const PairRelation& p : r.pairs) {
    const bool infinitesimal = motion == Motion::infinitesimal;
    const auto test = infinitesimal ? blocks_infinitesimally : blocks_extended;
    if (test(r, p.b, p.a, v)) g.set_blocks(p.b, p.a);
    if (test(r, p.a, p.b, v)) g.set_blocks(p.a, p.b);
  }
  return g;
}

namespace {

Vector negated_vector(Vector v) {
  for (Integer& x : v) x = -x;
  return v;
}

// The open cones of directions v along which p.a, moving by an infinitesimal amount, pushes
// into p.b: {n . v > 0} for each normal of an "all" contact, {n_k . v > 0 for every k} for
// an "any" one (rows -n).
std::vector<Matrix> contact_cones(const PairRelation& p) {
  std::vector<Matrix> out;
  for (const Contact& c : p.contacts) {
    if (c.combine == Combine::any) {
      Matrix rows;
      for (const auto& n : c.normals) rows.push_back(negated_vector(primitive_integer_vector(n)));
      out.push_back(std::move(rows));
    } else {
      for (const auto& n : c.normals)
        out.push_back(Matrix{negated_vector(primitive_integer_vector(n))});
    }
  }
  return out;
}

Integer plainness(const Vector& v) {
  Integer s = 0;
  for (const Integer& x : v) s += abs(x);
  return s;
}

bool plainer(const Vector& a, const Vector& b) {
  const Integer pa = plainness(a), pb = plainness(b);
  if (pa != pb) return pa < pb;
  return a < b;
}

}  // namespace

Ndbg build_ndbg(const Relations& r, Motion motion, const NdbgOptions& options) {
  Ndbg out;
  out.motion = motion;
  const std::size_t dim = point_dim(r.space);
  const bool infinitesimal = motion == Motion::infinitesimal;
  if (dim == 2) {
    std::vector<DirectionCell> cells =
        direction_cells(dim, infinitesimal ? r.contact_normals() : r.sweep_planes(), options.cells);
    out.model = infinitesimal ? "the arrangement of the contact normals"
                              : "the arrangement of the sweep cones' facets";
    out.cells.reserve(cells.size());
    for (DirectionCell& c : cells) {
      check_time_limit("the blocking graphs");
      BlockingGraph g = blocking_graph(r, motion, c.direction);
      out.cells.push_back({std::move(c), std::move(g)});
    }
    return out;
  }
  std::vector<std::vector<Matrix>> unions;
  unions.reserve(r.pairs.size());
  for (const PairRelation& p : r.pairs)
    unions.push_back(infinitesimal ? contact_cones(p) : p.sweeps);
  // Plain candidates: the 26 directions of entries in {-1, 0, 1} and the contact normals,
  // both ways.
  Matrix plain;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0) plain.push_back({Integer(x), Integer(y), Integer(z)});
  for (const Vector& n : distinct_planes(r.contact_normals())) {
    plain.push_back(n);
    plain.push_back(negated_vector(n));
  }
  std::vector<DirectionCell> cells = boundary_cells(unions, plain, options.cells);
  // The graphs from the unions' cones, each once (primitive rows, sorted), widest first: the
  // same tests as blocks_extended and blocks_infinitesimally, in integers.
  for (std::vector<Matrix>& u : unions) {
    check_time_limit("the blocking graphs");
    for (Matrix& c : u) {
      for (Vector& f : c) make_primitive(f);
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
    }
    std::sort(u.begin(), u.end(), [](const Matrix& x, const Matrix& y) {
      return x.size() != y.size() ? x.size() < y.size() : x < y;
    });
    u.erase(std::unique(u.begin(), u.end()), u.end());
  }
  const auto in_union = [](const std::vector<Matrix>& u, const Vector& v, int side) {
    return std::any_of(u.begin(), u.end(), [&](const Matrix& c) {
      return std::all_of(c.begin(), c.end(),
                         [&](const Vector& f) { return side * sign_of_dot(f, v) < 0; });
    });
  };
  const auto graph_of = [&](const Vector& v) {
    BlockingGraph g(r.parts);
    for (std::size_t k = 0; k < r.pairs.size(); ++k) {
      const PairRelation& p = r.pairs[k];
      if (in_union(unions[k], v, 1)) g.set_blocks(p.b, p.a);   // p.a moving along v
      if (in_union(unions[k], v, -1)) g.set_blocks(p.a, p.b);  // p.b along v: p.a along -v
    }
    return g;
  };
  out.model = infinitesimal
                  ? "the cells of the contact cones' boundaries, one per graph and dimension"
                  : "the cells of the sweep cones' boundaries, one per graph and dimension";
  // progress (budget.hpp): the candidate directions' graphs
  const ProgressStage progress("assembly: blocking graphs", cells.size());
  std::map<std::pair<std::size_t, std::vector<std::pair<std::size_t, std::size_t>>>, std::size_t>
      listed;
  for (DirectionCell& c : cells) {
    progress.add();
    check_time_limit("the blocking graphs");
    BlockingGraph g = graph_of(c.direction);
    auto key = std::make_pair(c.dimension, g.arcs());
    const auto it = listed.find(key);
    if (it == listed.end()) {
      listed.emplace(std::move(key), out.cells.size());
      out.cells.push_back({std::move(c), std::move(g)});
    } else if (plainer(c.direction, out.cells[it->second].cell.direction)) {
      out.cells[it->second].cell.direction = std::move(c.direction);
    }
  }
  std::sort(out.cells.begin(), out.cells.end(), [](const NdbgCell& a, const NdbgCell& b) {
    if (a.cell.dimension != b.cell.dimension) return a.cell.dimension > b.cell.dimension;
    return a.cell.direction < b.cell.direction;
  });
  return out;
}

}  // namespace polycone::assembly
