#pragma once
// Which part blocks which, and along which translations: the pairwise relations an
// assembly's blocking graphs are read from (Wilson and Latombe's NDBG).
//
// For parts a and b and a translation direction v of a (b held still):
// - infinitesimally, a is blocked by b when some contact between them forbids v: with the
//   contacts on a (normals from a into b, CONVENTIONS.md 2 and 5), an "all" contact whose
//   normal n has n . v > 0 for one of its normals, an "any" contact with n . v > 0 for all;
// - extended, a is blocked by b when a, swept along v to infinity, meets b's interior:
//   int(a + t v) n int(b) != {} for some t >= 0, that is t v in int(b (+) -a). For convex
//   pieces P of a and Q of b the directions that meet are the interior of the cone spanned
//   by the vertices of Q (+) -P, the differences q - p of their vertices: an open cone,
//   {v | f . v < 0 for every facet f}. Parts are cut into convex pieces
//   (geometry/convex_pieces.hpp: a polygon, itself when convex, else triangles; a
//   polyhedron or mesh, itself when convex, else exact convex pieces of any number of face
//   planes), so the sweeps are exact for every part.
// Moving b along v is moving a along -v, so one relation serves both.
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/assembly/assembly.hpp"
#include "polycone/assembly/directions.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone::assembly {

/// The relations of parts a < b.
struct PairRelation {
  std::size_t a = 0;
  std::size_t b = 0;
  /// The contacts on part a where it touches b, normals from a into b.
  std::vector<Contact> contacts;
  /// Open cones of the directions along which a swept to infinity meets b's interior, each
  /// as its facet rows f (v is inside when f . v < 0 for every row; no rows: every v).
  std::vector<Matrix> sweeps;
};

struct Relations {
  Space space = Space::planar;
  std::size_t parts = 0;
  /// One per pair a < b, in the order (0, 1), (0, 2), ..., (1, 2), ...
  std::vector<PairRelation> pairs;
  /// The parts' names: a contact's "with".
  std::vector<std::string> names;

  const PairRelation& pair(std::size_t i, std::size_t j) const;
  /// Every contact normal (rows of R^2 or R^3): the planes of the infinitesimal arrangement.
  Matrix contact_normals() const;
  /// Every facet row of every sweep cone: the planes of the extended arrangement.
  Matrix sweep_planes() const;
};

/// The contacts and sweeps of every pair of parts. Time: a contact derivation per pair, and
/// a cone per pair of convex pieces: spatial pieces that a facet plane of one separates
/// strictly, a hull of |P| |Q| projected differences (O(n log n)); touching at a common
/// point on such a plane, the sum of two tangent cones; otherwise the double description
/// over the differences.
/// @throws InputError naming both parts when two parts overlap.
Relations pair_relations(const Assembly& a);

/// Does `blocker` stop `mover` translating along v by an infinitesimal amount?
bool blocks_infinitesimally(const Relations& r, std::size_t blocker, std::size_t mover,
                            const Vector& v);
/// Does `blocker` stop `mover` translating along v to infinity?
bool blocks_extended(const Relations& r, std::size_t blocker, std::size_t mover, const Vector& v);

/// The contacts on the parts of `moving` where they touch the parts of `rest` (normals from
/// the moving parts into the rest), in the order of the pairs: the scene of the question
/// "can `moving` leave `rest`, held fixed?".
std::vector<Contact> contacts_of(const Relations& r, const PartSet& moving, const PartSet& rest);

}  // namespace polycone::assembly
