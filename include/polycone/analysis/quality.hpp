#pragma once
// Grasp quality: the Ferrari-Canny epsilon (Ferrari and Canny, "Planning optimal grasps",
// ICRA 1992; CONVENTIONS.md 6), the radius of the largest ball about the origin inside the
// convex hull of the contacts' unit wrenches.
//
// The unit wrenches. Each contact gives, for each edge f of its friction cone (its normal
// without friction; in space the inscribed pyramid of its friction_edges edges), the force
// scaled to a unit normal component, f^ = f |n| / (f . n), with the wrench
// [f^; (x - c) x f^ / rho]: moments about the centroid c, divided by the torque scale rho.
// A soft contact gives the two wrenches of each edge with its torsion +-gamma (f^ . n^) n^
// added to the moment (soft_wrench(), forces.hpp). "any" contacts: epsilon is the minimum
// over the choices of one normal per "any" contact (the part may choose where it slips, so
// the grasp must hold under each), the choice that attains it reported.
//
// What is exact. The hull is computed exactly: its facets are the vertices a of the polar
// polytope {a | a . r_k <= 1}, found by an exact conversion (cone/conversion.hpp) of the
// rows [r_k, -1] in R^(dof+1), where r_k = [f^; (x - c) x f^] are rational. The moment
// divisor is linear, so it maps the facets one to one and the distance of facet a is
// 1 / sqrt(|a_f|^2 + rho^2 |a_m|^2); rho^2 is rational (the default is a largest squared
// distance), so epsilon^2 is an exact rational and the weakest facet is found exactly.
// - The verdict (epsilon > 0, the origin inside the hull) is exact and independent of the
//   wrenches' lengths: it is force closure on the same pyramids (force_closure() with
//   FrictionModel::pyramid, or with the Coulomb model when given its contact_edges).
// - |n| is rational when |n|^2 is the square of a rational (axis-aligned normals, the
//   normals of Pythagorean rotations): then epsilon^2 is the exact value (`exact`). Else |n|
//   is rounded down to a rational s with relative error below 2^-40: every unit wrench is
//   then scaled by s / |n| (a positive factor, so the verdict is unchanged), the hull of the
//   rounded wrenches is exact, and since each wrench moved by at most `error_bound` (computed
//   in doubles), epsilon is within about `error_bound` of the true value (the support
//   function of a hull moves no more than its points do).
// - epsilon itself, the square root, and the unit weakest direction are doubles.
//
// Cost: one exact conversion per choice of the "any" contacts, with one row per unit
// wrench (K contacts x E edges, twice that for soft ones) in R^(dof+1); its output is the
// hull's facets. Planar grasps of a few contacts take microseconds; spatial grasps with
// friction pyramids take the time of their hull (about E^(K/2)... facets in the worst case).
#include <cstddef>
#include <optional>
#include <vector>

#include "polycone/analysis/displacements.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone {

/// The frame the quality measures moments in: where they are taken about and what divides
/// them. Not part of the scene (the contacts): a scene file gives it (io::quality_frame(): the
/// keys "centroid" and "torque_scale", the object's centroid and vertices), synthesis its
/// object's.
struct QualityFrame {
  /// The point moments are taken about; none: the origin.
  std::optional<std::vector<Rational>> centroid;
  /// The torque scale (> 0); none: the largest distance from the centroid to one of
  /// `vertices`, or without vertices to a contact point (1 if that is 0).
  std::optional<Rational> torque_scale;
  /// The object's vertices (the planar outline when there is no object), for the default
  /// torque scale; may be empty.
  std::vector<std::vector<Rational>> vertices;

  friend bool operator==(const QualityFrame&, const QualityFrame&) = default;
};

struct QualityOptions {
  /// Where moments are taken about and what divides them.
  QualityFrame frame;
  /// max_pieces bounds the choices of the "any" contacts (each costs one hull).
  AnalysisOptions analysis;
  /// The pyramid edges of each contact (spatial friction), in contact order; empty: the
  /// scene's (Scene::edges_of). Pass ForceClosure::contact_edges to measure the pyramids
  /// that decided a Coulomb-model force closure.
  std::vector<std::size_t> edges;
};

struct GraspQuality {
  /// The origin is inside the hull of every choice's unit wrenches: force closure (exact).
  bool closed = false;
  /// The Ferrari-Canny epsilon: 0 when not closed, else the least distance from the origin
  /// to a facet of the hull (of the weakest choice).
  double epsilon = 0;
  /// epsilon^2, exact, of the hull of the (rounded, see `exact`) unit wrenches; 0 when not
  /// closed.
  Rational epsilon_squared = 0;
  /// Every normal had a rational length: epsilon_squared is the true value exactly.
  bool exact = true;
  /// |epsilon - the true epsilon| is at most about this (0 when exact): the largest distance
  /// a unit wrench moved when |n| was rounded.
  double error_bound = 0;
  /// closed: the weakest facet's unit normal u in the normalized wrench space
  /// [f; m / rho] (moments about the centroid): max_k u . w_k = epsilon, so the contacts'
  /// unit wrenches reach least far along u, and an external wrench along -u is the one
  /// they resist worst. Empty when not closed.
  std::vector<double> weakest_direction;
  /// The same facet exactly: a with a . [f; m] = 1 on it, for the rounded wrenches [f; m]
  /// (moments about the centroid, not divided by rho). Empty when not closed.
  std::vector<Rational> weakest_facet;
  /// The choice of the "any" contacts (one normal index each, in contact order) where
  /// epsilon is least (closed) or where the hull misses the origin (not closed).
  std::vector<std::size_t> weakest_choice;
  /// The centroid used: QualityFrame::centroid, else the origin.
  std::vector<Rational> centroid;
  /// The torque scale used, and its square exactly: QualityFrame::torque_scale; else the
  /// largest distance from the centroid to one of QualityFrame::vertices, or without them to
  /// a contact point (1 if that is 0).
  double torque_scale = 1;
  Rational torque_scale_squared = 1;
  /// Facets of the weakest choice's hull (0 when not closed), unit wrenches per choice, and
  /// the choices computed.
  std::size_t facets = 0;
  std::size_t wrenches = 0;
  std::size_t choices = 0;
};

/// The Ferrari-Canny epsilon of the scene's contacts (see above).
/// @throws InputError on an invalid scene, a frame's centroid of the wrong size
///   ("centroid: expected 2 numbers, got 3"), a torque scale <= 0 or a wrong number of
///   options.edges;
///   LimitError past options.analysis.max_pieces choices or the time limit.
GraspQuality epsilon_quality(const Scene& scene, const QualityOptions& options = {});

}  // namespace polycone
