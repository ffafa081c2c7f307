#pragma once
// Contacts from geometry (CONVENTIONS.md 5; Hirai & Asada, section 2): the object's
// contacts with the fingers and the environment, each with its kind and its "with".
//
// Exact for exact input. At a point where the object and a fixed body touch, the contact
// is read from the two tangent cones: the body's convex pieces P (from the object) and Q
// (from the fixed body) give, for each pair, the normals that separate them, the extreme
// rays of cone(normals of P) n cone(-normals of Q); one ray is one inequality, several are
// their union ("any"). So:
// - a finger on a face: that face's outward normal; on a convex edge or vertex, "any" of
//   the incident faces' normals; on a concave one, "all" of them;
// - an object vertex on a fixed face: minus that face's outward normal; a fixed corner on
//   an object face: the face's normal;
// - face-face and edge-face patches: a contact at each corner of the patch. Points of a
//   patch share one normal n, and n . (dx + dtheta x p) is affine in p, so the corners of
//   the patch's convex hull give the whole patch's constraint: those are the ones written;
// - edge-edge and vertex-vertex: the separating normals (crossing edges in space: the one
//   normal e1 x e2).
#include <string>
#include <vector>

#include "polycone/contact/scene.hpp"
#include "polycone/geometry/convex_pieces.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

/// The contacts of the geometry: one per finger (in order), then each environment shape's
/// (in order), named after the finger, or "<shape> <k>". Complexity: O(F T) for F fingers
/// and T triangles, plus, per environment shape, O((T_A + T_B) log(T_A + T_B) + K) for K
/// pairs of triangles whose boxes touch (a bounding-volume hierarchy, src/geometry/bvh.hpp),
/// and the overlap test of the convex pieces where the shapes' boxes share a volume.
/// A finger on a saddle vertex gives one contact per convex piece of the vertex's cone.
/// @throws InputError "fingers[1] ('F2') is inside the object, 0.25 deep",
///   "fingers[1] ('F2') at (3, 1) does not touch the object (0.5 away)",
///   "the object and environment[0] ('table') overlap: ... 0.1 deep".
std::vector<Contact> derive_contacts(const Geometry& geometry);

/// The contacts of `moving` with one fixed shape `fixed`, both in the scene's frame and of
/// the same space (two polygons or two polyhedra): what derive_contacts() gives for an object
/// touching one environment shape, normals pointing from `moving` into `fixed`, each
/// contact's "with" set to `with` and named "<with> 1", "<with> 2", ... None when they do not
/// touch. The labels name the two shapes in messages ("parts[0] ('base')").
/// @throws InputError "<moving_label> and <fixed_label> overlap: ..." exactly when their
///   interiors meet: the local checks' messages (a vertex deep inside, an edge through a
///   face, faces on one side of a plane, no plane separating them at a point), else the
///   convex pieces' test (overlap.hpp): "... overlap: their interiors meet at (x, y, z), a
///   point inside both".
std::vector<Contact> contacts_between(const Shape& moving, const Shape& fixed,
                                      const std::string& moving_label,
                                      const std::string& fixed_label, const std::string& with);
/// The same, with the shapes' convex pieces (convex_pieces(moving), convex_pieces(fixed)) that
/// the caller already has, for the overlap test.
std::vector<Contact> contacts_between(const Shape& moving, const Shape& fixed,
                                      const std::vector<ConvexPiece>& moving_pieces,
                                      const std::vector<ConvexPiece>& fixed_pieces,
                                      const std::string& moving_label,
                                      const std::string& fixed_label, const std::string& with);

/// The scene with the derived contacts added after its own (hand-written contacts are kept
/// as they are).
Scene with_derived_contacts(Scene scene, const Geometry& geometry);

/// A shape's vertices: a polygon's, a polyhedron's used ones (used_vertices()).
std::vector<Point> shape_vertices(const Shape& shape);
/// A shape's centroid: a polygon's area centroid, a polyhedron's volume centroid.
Point shape_centroid(const Shape& shape);

}  // namespace polycone::geometry
