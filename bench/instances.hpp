#pragma once
// The benchmark's inputs: homogeneous cones, each to be converted in one direction.
//
//  - polytope families with closed-form counts (cube, cross-polytope, cyclic, product of
//    simplices, simplex), homogenized, in both directions, up to the sizes where cddlib's
//    GMP build takes about 10 s;
//  - random cones in R^3 and R^6 with 4..200 rows (robotics size): face -> span of rows
//    near a circular cone (randsph) and of uniform random rows (randhs), and span -> face
//    of rays drawn near the circular cone with another seed (randray);
//  - contact wrench cones in R^6 of k contacts on a box (cwc_box) and of one or two
//    rectangular feet (cwc_feet) with 4- or 8-edge friction pyramids, span -> face;
//  - cones with a large lineality space (lineality): m random rows in R^d with m << d
//    (10 in R^200, one half-space in R^1999), both directions, and the span form of that
//    half-space (what `polycone info` converts back);
//  - the yardstick's back directions: span -> face of the extreme rays of randsph /
//    randhs, face -> span of the facets of every wrench cone, derived here with polycone's
//    exact conversion (gen.py derives them with scdd_gmp: the same rows, another order).
// The random and wrench cones are generated exactly as /work/shared/bench/gen.py does
// (same seeds, same Python RNG stream), so they are the yardstick's own instances, with
// its names, families and directions.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "polycone/cone/forms.hpp"

namespace polycone::bench {

enum class Direction { h_to_v, v_to_h };

/// "HtoV" (face form -> span form) or "VtoH" (span form -> face form).
const char* direction_name(Direction d);

/// A built instance: the input of one conversion.
struct Instance {
  Direction direction = Direction::h_to_v;
  FaceForm face;  ///< the input when direction is h_to_v
  SpanForm span;  ///< the input when direction is v_to_h
  std::size_t dim() const { return direction == Direction::h_to_v ? face.dim : span.dim; }
  /// Rows of the input: inequalities + equalities, or rays + lines.
  std::size_t input_rows() const;
};

/// An instance before it is built: the large ones cost memory and seconds to build, so
/// only those that pass the --filter are.
struct InstanceSpec {
  std::string name;    ///< e.g. "cube_d06", unique together with the direction
  std::string family;  ///< sizes of one family grow along the list (for --max-seconds)
  Direction direction = Direction::h_to_v;
  std::optional<std::size_t> expected;  ///< closed-form number of output rows, if known
  std::function<Instance()> build;
};

/// Every instance, families in increasing size. quick: a small set for a smoke test.
std::vector<InstanceSpec> all_instances(bool quick);

}  // namespace polycone::bench
