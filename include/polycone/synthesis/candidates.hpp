#pragma once
// Candidate contact points for grasp synthesis (CONVENTIONS.md 6): given points on the
// object's boundary, or points at a spacing along each edge (planar) or on a grid on each
// face (spatial), corners included; each with the contact a fingertip there makes.
#include <cstddef>
#include <optional>
#include <vector>

#include "polycone/contact/scene.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::synthesis {

struct CandidateSpec {
  /// Given points (CONVENTIONS.md 6's [{"point": ...}]), used as they are.
  std::vector<geometry::Point> points;
  /// Or a spacing s > 0: each planar edge is cut into ceil(length / s) equal parts; each
  /// spatial face's triangle, from its corner opposite the longest side, into the grid of
  /// m = ceil(longer of the two other sides / s) parts along both (so a rectangle's two
  /// triangles give the rectangle's grid of spacing at most s). Rational points, corners
  /// and edge ends included, each once.
  std::optional<Rational> spacing;
};

struct Candidates {
  std::vector<geometry::Point> points;
  /// The contacts of a fingertip at each point (one, or several at a saddle vertex), as
  /// geometry derives them (CONVENTIONS.md 5): a face's normal, "any" at a convex corner.
  std::vector<std::vector<Contact>> contacts;
  /// The object's vertices, centroid (area or volume) and planar outline, as
  /// io::quality_frame() takes them from a scene file's object: every grasp's quality
  /// (grasp_frame()) takes its moments about this centroid and its default torque scale from
  /// these vertices, the same for every subset (so qualities compare, and grow with the set).
  std::vector<std::vector<Rational>> object_vertices;
  std::vector<Rational> centroid;
  std::vector<std::vector<Rational>> outline;
};

/// The candidates on `object`. Given points must lie on its boundary (within `tolerance`,
/// then snapped onto it).
/// @throws InputError "candidates[3]: ... does not touch the object" and the like;
///   LimitError past max_points candidates.
Candidates make_candidates(Space space, const geometry::Shape& object, const CandidateSpec& spec,
                           const Rational& tolerance = 0, std::size_t max_points = 100000);

}  // namespace polycone::synthesis
