#pragma once
// The inputs of bench_decisions: seeded random cones in R^3 and R^6 with 4..50 integer rows,
// built so that each question gets both answers. Per (question, dimension, rows) a few
// cases cycle through three constructions:
//
//  - NONZERO of face{A}: "hemisphere" (every row has a.w > 0 for a random w, so -w is in
//    the cone: yes), "balanced" (the last row is minus the sum of the others, so the rows
//    positively span their hull: no when they have rank n), "uniform" (rows uniform in
//    [-9, 9]^n: the answer is chance, mostly no for many rows).
//  - ELEMENT r of span{U}, U in a hemisphere around w (a pointed cone): "inside" (r a
//    positive combination of three generators: yes), "near" (r = 5 (u_a + u_b) plus noise
//    of +-2: near the boundary, chance), "outside" (r.w < 0: no).
//  - SUBSET face{A} in face{B}, with B = K = span{v_1..v_n} (a random simplicial cone) given
//    by its n facets and m - n redundant nonnegative combinations of them: "cut" (A is K cut
//    by m - n uniform rows: yes), "loosened" (one facet k of K replaced by k + k' for another
//    facet k', plus redundant rows: no), "noisy" (K's facets and combinations with small
//    integer noise: chance).
//  - SUBSET face{A} in span{B}: "yes" (A = K cut by uniform rows, B = span of the v_i and
//    m - n hemisphere generators), "no" (A = K, B = span{v_1 + v_2, v_2, .., v_n} and
//    combinations: v_1 is missing), "noisy" (both perturbed: chance).
//
// SUBSET needs m >= n (K has n facets), so it starts at 6 rows in R^6.
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/cone/forms.hpp"

namespace polycone::bench {

enum class Question { nonzero, element, subset_face_face, subset_face_span };

/// "NONZERO", "ELEMENT", "SUBSET f-f", "SUBSET f-s".
const char* question_name(Question q);

struct DecisionCase {
  std::string kind;  ///< the construction, e.g. "hemisphere"
  FaceForm face;     ///< NONZERO: the cone; SUBSET: A
  FaceForm face_b;   ///< SUBSET face-face: B
  SpanForm span;     ///< ELEMENT: the cone; SUBSET face-span: B
  Vector point;      ///< ELEMENT: r
};

struct DecisionSet {
  Question question = Question::nonzero;
  std::size_t dim = 0;
  std::size_t rows = 0;  ///< m: rows of A (NONZERO, SUBSET) or generators (ELEMENT)
  std::vector<DecisionCase> cases;
};

/// Every set, by question, dimension and rows. quick: fewer sizes and cases.
std::vector<DecisionSet> decision_sets(bool quick);

}  // namespace polycone::bench
