#pragma once
// Contacts and scenes (CONVENTIONS.md 2): a moving body touched at points, each contact
// giving d = [n; x cross n] and the constraint d . dq <= 0 (Hirai & Asada, eq. 4-6).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone {

enum class Space { planar, spatial };
/// "planar" or "spatial", as scene files, reports and messages spell it.
inline const char* to_string(Space space) { return space == Space::planar ? "planar" : "spatial"; }

/// Degrees of freedom: 3 for a planar body (dx, dy, dtheta), 6 for a spatial one.
std::size_t dof(Space space);
/// Coordinates of a point or normal: 2 or 3.
std::size_t point_dim(Space space);

/// How a contact with several normals constrains the body.
enum class Combine {
  all,  ///< intersection: a point in a concave edge or corner of the body
  any,  ///< union: a point on a convex edge or vertex of the body
};

/// How a contact derived from geometry touches (CONVENTIONS.md 5), in that section's order.
enum class ContactKind {
  face,            ///< "face": a point on a face (edge, planar) of the object
  convex_vertex,   ///< "convex-vertex"
  concave_vertex,  ///< "concave-vertex"
  convex_edge,     ///< "convex-edge"
  concave_edge,    ///< "concave-edge"
  vertex_face,     ///< "vertex-face": an object vertex on a fixed face, or the reverse
  patch_corner,    ///< "patch-corner": a corner of a face-face or edge-face patch
  edge_edge,       ///< "edge-edge"
  vertex_vertex,   ///< "vertex-vertex"
};

/// Every kind, in CONVENTIONS.md 5's order.
inline constexpr ContactKind kContactKinds[] = {
    ContactKind::face,         ContactKind::convex_vertex, ContactKind::concave_vertex,
    ContactKind::convex_edge,  ContactKind::concave_edge,  ContactKind::vertex_face,
    ContactKind::patch_corner, ContactKind::edge_edge,     ContactKind::vertex_vertex};

/// The scene file's string of a kind ("convex-vertex").
const char* to_string(ContactKind kind);
/// The kind a scene file's string names; none for any other string.
std::optional<ContactKind> parse_contact_kind(std::string_view text);

struct Contact {
  std::string name;                            ///< optional, for reports
  std::vector<Rational> point;                 ///< x, in the scene's frame
  std::vector<std::vector<Rational>> normals;  ///< n, from the body toward what it touches
  Combine combine = Combine::all;
  /// Coulomb friction coefficient mu >= 0 (no value: frictionless).
  std::optional<Rational> friction;
  /// Edges of this contact's spatial friction pyramid (no value: the scene's friction_edges).
  std::optional<std::size_t> friction_edges;
  /// A soft finger (spatial only): besides its force, the contact can apply a moment about
  /// its normal of at most `torsion` times its normal force (Murray, Li and Sastry, "A
  /// Mathematical Introduction to Robotic Manipulation", 1994, section 5.2, the soft-finger
  /// model |tau_n| <= gamma f_n). `torsion` is gamma, a length (moment per unit normal
  /// force), >= 0; a soft contact needs one. Only statics use it (force closure, the CWC,
  /// the quality, `test resists`); displacements and form closure are frictionless
  /// kinematics and ignore it.
  bool soft = false;
  std::optional<Rational> torsion;
  /// gamma of a soft contact, else 0.
  Rational torsion_of() const { return soft && torsion ? *torsion : Rational(0); }
  /// For a contact derived from geometry (CONVENTIONS.md 5): how it touches (none for a
  /// hand-written contact), and the finger's or environment shape's name (empty for a
  /// hand-written one). Neither changes the analysis.
  std::optional<ContactKind> kind;
  std::string with;

  friend bool operator==(const Contact&, const Contact&) = default;
};

struct Scene {
  std::string name;
  Space space = Space::planar;
  std::vector<Contact> contacts;
  /// Edges of the inscribed friction pyramid of a spatial contact (planar cones are exact
  /// with 2 edges). 8 by default: at mu = 0.5 the pyramid keeps 92% of the cone's radius.
  std::size_t friction_edges = 8;
  /// The edges a contact uses: its own friction_edges, else the scene's.
  std::size_t edges_of(const Contact& c) const {
    return c.friction_edges ? *c.friction_edges : friction_edges;
  }
  friend bool operator==(const Scene&, const Scene&) = default;
};

/// A scene file's top-level "friction", "soft" and "torsion" (CONVENTIONS.md 3): the values
/// of the contacts that do not give their own.
struct ContactDefaults {
  std::optional<Rational> friction;
  bool soft = false;
  std::optional<Rational> torsion;
};

/// Which of "friction", "soft" and "torsion" a contact gives itself (a contact derived from
/// geometry gives none).
struct OwnContactKeys {
  bool friction = false;
  bool soft = false;
  bool torsion = false;
};

/// The one place the defaults reach the contacts (the reader's hand-written contacts and
/// the contacts derived from geometry alike): each key `own` does not name takes the
/// default: friction = d.friction, soft = d.soft, and torsion = d.torsion when the contact
/// is soft (else none).
void apply_defaults(Contact& contact, const ContactDefaults& defaults, OwnContactKeys own = {});

/// Checks sizes and values: points and normals of point_dim numbers, nonzero normals,
/// at least one normal per contact, mu >= 0, friction_edges >= 3 for spatial friction, soft
/// contacts only in space and each with a torsion >= 0.
/// @throws InputError naming the contact ("contacts[3].normal: ...").
void validate(const Scene& scene);

/// d = [n; x cross n] as a primitive integer vector (a positive multiple, so the same
/// constraint). In the plane x cross n = x_x n_y - x_y n_x.
Vector contact_vector(Space space, const std::vector<Rational>& point,
                      const std::vector<Rational>& normal);

/// The direction of the wrench [f; x cross f] of a force f applied at x: that wrench
/// scaled to a primitive integer vector (a positive multiple, so the same ray of a cone, not
/// the wrench's magnitude). contact_vector() is the same map applied to a normal.
Vector wrench_direction(Space space, const std::vector<Rational>& point,
                        const std::vector<Rational>& force);

/// The edges of the contact's friction cone around normal n: planar, exactly n +- mu n_perp;
/// spatial, `edges` rational vectors inside the Coulomb cone {f | |f_t| <= mu f_n} (inscribed:
/// rational approximations of the ideal pyramid's edges, pulled inward until they are
/// exactly inside). mu = 0 gives n alone.
std::vector<std::vector<Rational>> friction_edges(Space space, const std::vector<Rational>& normal,
                                                  const Rational& mu, std::size_t edges);

}  // namespace polycone
