#pragma once
// Fast exact form-closure decisions, without certificates: for planners that test many
// candidate grasps or fixtures (Table 1: A = {0}). form_closure() (displacements.hpp) gives
// the same answers with Gordan certificates or an escape motion, and handles "any"
// contacts; this is the plain yes/no for frictionless contacts, batched.
#include <cstddef>
#include <vector>

#include "polycone/contact/scene.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone {

/// Whether contact vectors d_1..d_m (the rows, each of length n: the face form
/// {dq | d_i . dq <= 0}) hold the body: the only admissible displacement is 0, i.e. the d_i
/// positively span R^n. Exact. With m = n + 1 rows (the fewest that can close, e.g. 7
/// contacts in space) it tests the signs of the one dependency among the rows, by an
/// elimination in double precision that is exact (every number an integer below 2^53,
/// each division checked) and verified on the integers; otherwise, or when the numbers
/// are too large, it converts the face form exactly.
/// @throws InputError if a row does not have n entries.
bool is_form_closed(const Matrix& rows, std::size_t n);

/// is_form_closed for each set of rows, in order (one scratch space for the batch).
std::vector<bool> form_closed_batch(const std::vector<Matrix>& sets, std::size_t n);

/// Form closure of a scene: its contact rows when every contact is "all" (intersection),
/// else form_closure(scene).closed (the tree over the "any" contacts). Friction is ignored,
/// as in form_closure: form closure is kinematic.
/// @throws InputError on an invalid scene.
bool is_form_closed(const Scene& scene);

}  // namespace polycone
