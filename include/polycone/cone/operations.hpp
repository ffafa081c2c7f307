#pragma once
// The paper's constructions on cones (section 3.4 and 4): intersection (eq. 21), convex
// sum (eq. 22), and the derived quantities a user asks of a cone. DUAL is Cone::polar().
#include <cstddef>
#include <vector>

#include "polycone/cone/cone.hpp"

namespace polycone {

/// A n B = face{rows of A, rows of B} (eq. 21). Costs nothing when both hold a face form;
/// otherwise the missing face forms are computed. @throws InputError on different dimensions.
Cone intersection(const Cone& a, const Cone& b);

/// A + B = span{vectors of A, vectors of B} (eq. 22). Costs nothing when both hold a span
/// form. @throws InputError on different dimensions.
Cone convex_sum(const Cone& a, const Cone& b);

/// The dimension of the linear hull of the cone (the rank of its span form).
std::size_t dimension(const Cone& c);

/// A canonical basis of the lineality space, the largest subspace in the cone: the minimal
/// span form's lines when the cone holds it, else from a face form the kernel of the rows,
/// with no conversion.
Matrix lineality_space(const Cone& c);

/// Does the cone contain no line?
bool is_pointed(const Cone& c);

/// A point in the relative interior: the sum of the rays of a span form (made primitive).
/// The zero vector for a subspace (including {0}).
Vector relative_interior_point(const Cone& c);

/// The image of the cone under x -> (x_k for k in coordinates): elimination of the other
/// variables. Projects the span form's vectors, so the result holds a span form; its face
/// form is computed on demand. @throws InputError on an index out of range or repeated.
Cone projection(const Cone& c, const std::vector<std::size_t>& coordinates);

}  // namespace polycone
