// Pairwise blocking against independent oracles: the sweeps against the separating axis
// theorem, the contacts seen from either part, and infinitesimal blocking against extended.
#include <gtest/gtest.h>

#include <random>

#include "polycone/assembly/blocking.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/contacts.hpp"
#include "sweep_oracle.hpp"

namespace polycone::assembly {
namespace {

using testing_assembly::part_sweep_hits;
using testing_assembly::random_boxes;
using testing_assembly::random_tiling;

Vector random_direction(std::mt19937& rng, std::size_t dim, int range) {
  std::uniform_int_distribution<int> d(-range, range);
  while (true) {
    Vector v(dim);
    for (auto& x : v) x = d(rng);
    if (std::any_of(v.begin(), v.end(), [](const Integer& x) { return x != 0; })) return v;
  }
}

TEST(Sweeps, PlanarAgainstSeparatingAxes) {
  std::mt19937 rng(21);
  std::size_t hits = 0, misses = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Assembly a = random_tiling(rng, 2 + trial % 4);
    const Relations r = pair_relations(a);
    for (int k = 0; k < 30; ++k) {
      const Vector v = random_direction(rng, 2, 3);
      for (std::size_t i = 0; i < a.parts.size(); ++i)
        for (std::size_t j = 0; j < a.parts.size(); ++j) {
          if (i == j) continue;
          const bool want = part_sweep_hits(a, i, j, v);
          ASSERT_EQ(blocks_extended(r, j, i, v), want)
              << "part " << i << " along " << to_string(v) << " against part " << j;
          (want ? hits : misses)++;
        }
    }
  }
  EXPECT_GT(hits, 1000U);
  EXPECT_GT(misses, 1000U);
}

TEST(Sweeps, NonconvexPolygonsAgainstSeparatingAxes) {
  // A U-shaped bin and blocks around and inside it: triangulated pieces.
  std::mt19937 rng(22);
  Assembly a;
  a.space = Space::planar;
  const auto add = [&](const std::string& name, std::vector<geometry::Point> pts) {
    Part p;
    p.name = name;
    p.shapes.push_back({name, geometry::make_polygon(std::move(pts), name)});
    a.parts.push_back(std::move(p));
  };
  const auto q = [](int x, int y) { return geometry::Point{Rational(x), Rational(y)}; };
  add("bin", {q(-3, 0), q(3, 0), q(3, 4), q(2, 4), q(2, 1), q(-2, 1), q(-2, 4), q(-3, 4)});
  add("inside", {q(-1, 1), q(1, 1), q(1, 2), q(-1, 2)});
  add("hook", {q(3, 3), q(6, 3), q(6, 6), q(-1, 6), q(-1, 5), q(5, 5), q(5, 4), q(3, 4)});
  add("right", {q(3, 0), q(5, 0), q(5, 2), q(3, 2)});
  const Relations r = pair_relations(a);
  for (int k = 0; k < 400; ++k) {
    const Vector v = random_direction(rng, 2, 4);
    for (std::size_t i = 0; i < a.parts.size(); ++i)
      for (std::size_t j = 0; j < a.parts.size(); ++j)
        if (i != j) {
          ASSERT_EQ(blocks_extended(r, j, i, v), part_sweep_hits(a, i, j, v));
        }
  }
}

TEST(Sweeps, BoxesAgainstSeparatingAxes) {
  std::mt19937 rng(23);
  std::size_t hits = 0, misses = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Assembly a = random_boxes(rng);
    if (a.parts.size() < 2) continue;
    const Relations r = pair_relations(a);
    for (int k = 0; k < 25; ++k) {
      const Vector v = random_direction(rng, 3, 2);
      for (std::size_t i = 0; i < a.parts.size(); ++i)
        for (std::size_t j = 0; j < a.parts.size(); ++j) {
          if (i == j) continue;
          const bool want = part_sweep_hits(a, i, j, v);
          ASSERT_EQ(blocks_extended(r, j, i, v), want);
          (want ? hits : misses)++;
        }
    }
  }
  EXPECT_GT(hits, 100U);
  EXPECT_GT(misses, 100U);
}

// Blocking as the contacts say, derived with `mover` as the moving shape.
bool blocked_by(const std::vector<Contact>& contacts, const Vector& v) {
  for (const Contact& c : contacts) {
    std::size_t pushing = 0;
    for (const auto& n : c.normals) {
      Rational d = 0;
      for (std::size_t k = 0; k < v.size(); ++k) d += n[k] * v[k];
      pushing += d > 0 ? 1 : 0;
    }
    if (c.combine == Combine::any ? pushing == c.normals.size() : pushing > 0) return true;
  }
  return false;
}

TEST(Blocking, EitherPartsContactsAgreeAndInfinitesimalImpliesExtended) {
  std::mt19937 rng(24);
  std::size_t blocked = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const Assembly a = trial % 2 ? random_tiling(rng, 3) : random_boxes(rng);
    if (a.parts.size() < 2) continue;
    const Relations r = pair_relations(a);
    const std::size_t dim = point_dim(a.space);
    // own[i][j]: the contacts on i where it touches j, derived with i as the moving shape.
    std::vector<std::vector<std::vector<Contact>>> own(a.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i)
      for (std::size_t j = 0; j < a.parts.size(); ++j)
        own[i].push_back(i == j ? std::vector<Contact>{}
                                : geometry::contacts_between(a.parts[i].shapes[0],
                                                             a.parts[j].shapes[0], "m", "o", "o"));
    for (int k = 0; k < 30; ++k) {
      const Vector v = random_direction(rng, dim, 2);
      for (std::size_t i = 0; i < a.parts.size(); ++i)
        for (std::size_t j = 0; j < a.parts.size(); ++j) {
          if (i == j) continue;
          const bool inf = blocks_infinitesimally(r, j, i, v);
          // The relation keeps the contacts of the lower-numbered part only; the other
          // part's own contacts, derived afresh, must say the same.
          ASSERT_EQ(inf, blocked_by(own[i][j], v))
              << "part " << i << " along " << to_string(v) << " against part " << j;
          // Pushing into a part at once means meeting it along the whole sweep.
          if (inf) {
            EXPECT_TRUE(blocks_extended(r, j, i, v));
          }
          blocked += inf ? 1 : 0;
        }
    }
  }
  EXPECT_GT(blocked, 100U);
}

TEST(Blocking, OverlappingPartsAreRefusedByName) {
  Assembly a;
  a.space = Space::planar;
  for (int i = 0; i < 2; ++i) {
    Part p;
    p.name = i ? "second" : "first";
    p.shapes.push_back({p.name, geometry::box_polygon({Rational(i), Rational(0)},
                                                      {Rational(i + 2), Rational(1)}, p.name)});
    a.parts.push_back(p);
  }
  try {
    pair_relations(a);
    FAIL() << "overlap not found";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'first'"), std::string::npos) << what;
    EXPECT_NE(what.find("'second'"), std::string::npos) << what;
    EXPECT_NE(what.find("overlap"), std::string::npos) << what;
  }
  a.parts[1].name = "first";
  EXPECT_THROW(pair_relations(a), InputError);  // names must be unique
}

}  // namespace
}  // namespace polycone::assembly
