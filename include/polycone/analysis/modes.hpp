#pragma once
// Contact modes of a scene (CONVENTIONS.md 8), exactly: which contacts stay in contact and
// which separate, and with friction which of the contacting ones stick or slide. Every mode
// comes with an exact witness twist (a displacement dq that realizes it).
//
// Contacting/separating modes. Contact i has the gap rate g_i(dq): d . dq for a contact with
// one normal, max_k d_k . dq for one combined "all", min_k d_k . dq for one combined "any"
// (the admissible set is {dq | g_i(dq) <= 0 for all i}, eq. 7-8). At an admissible dq the
// contact stays in contact when g_i(dq) = 0 and separates when g_i(dq) < 0. A mode is a set
// of contacting contacts realized by some admissible dq. For a scene without "any" contacts
// these are exactly the faces of the cone A = {dq | D dq <= 0}: the relative interior of a
// face is where exactly its tight rows are zero. For an "all" contact with several normals
// the mode also says which of its normals stay tight (a finger in a corner can stay in the
// corner or slide along one wall), so faces and modes stay one to one.
//
// How it is computed. Each piece A_c of A (one normal chosen per "any" contact, as
// admissible_displacements walks them) is converted to its minimal span form once; its faces
// are the closed sets of the Galois connection between extreme rays and rows (a face is the
// set of rays zero on every row tight on all of them), enumerated from the lineality space
// up by adding one ray at a time and closing, never by trying subsets of contacts. A face's
// witness is the sum of its rays. The pieces' lattices are merged by contact-level mode: a
// face of A_c where an "any" contact's chosen row is tight is that contact's mode only where
// its other normals' rows are >= 0 (otherwise one of them is < 0 and the contact separates),
// so such a face counts when one exact LP finds a point of its relative interior with those
// rows >= 0 (that point is its witness). Every admissible dq lies in such a face of the piece
// that chooses, for each "any" contact, a normal of least d_k . dq; so the merge is complete.
// Modes equal between pieces are reported once (the first piece's witness).
//
// Sticking/sliding modes (friction). The tangential velocity of the body's material point
// at a contact x is T dq with rows [t; x cross t] for the contact's tangent directions t.
// Planar: t = n rotated +90 degrees (counterclockwise); its sign is "left" (> 0) or "right"
// (< 0), sticking at 0. Spatial: t1 = (-n_y, n_x, 0), or (1, 0, 0) when n is along z, and
// t2 = n cross t1; the cell is the pair of signs, (0, 0) sticking. For a contact with several
// normals, t comes from the first of its normals tight in the face. Each contacting mode is
// split into the cells of the arrangement of its contacting contacts' tangential hyperplanes
// inside it, incrementally (each cell split by the next hyperplane, each side kept when an
// exact LP finds a point strictly on it); each cell's witness is that LP's point.
//
// Cost: one conversion per piece, O(faces * rays^2 * rows) for the lattice; with friction, up to
// two small exact LPs per cell per tangential row (the parent cell's witness decides one side).
#include <cstddef>
#include <vector>

#include "polycone/analysis/displacements.hpp"
#include "polycone/contact/scene.hpp"

namespace polycone {

struct ModesOptions {
  /// Split each contacting mode into its sticking/sliding cells.
  bool friction = false;
  /// Largest number of modes (with friction: of cells, counted as they are found) before a
  /// LimitError. A scene of k contacts has at most 3^k planar cells per face; 100000 modes
  /// with their witnesses take a few tens of MB.
  std::size_t max_modes = 100000;
  /// Tree over the "any" contacts' normals (max_pieces, method), as for the displacement set.
  AnalysisOptions analysis;
};

/// The sliding of one contacting contact, in a sticking/sliding mode.
struct ContactSliding {
  std::size_t contact = 0;
  /// Which of the contact's normals the tangent directions come from (0 for one normal).
  std::size_t normal = 0;
  /// Signs (-1, 0, +1) of the tangential velocity: planar one (+1 "left"), spatial two
  /// (along t1, t2). All zero: sticking.
  std::vector<int> signs;
  bool sticking() const;
};

struct ContactMode {
  /// The contacts that stay in contact, ascending (0-based, in the scene's order).
  std::vector<std::size_t> contacting;
  /// For each contact in `contacting` that has several normals and is combined "all": the
  /// normals that stay tight, ascending. Parallel to `contacting` (empty for other contacts).
  std::vector<std::vector<std::size_t>> tight_normals;
  /// With friction, one entry per contacting contact, in the same order; else empty.
  std::vector<ContactSliding> sliding;
  /// A primitive integer displacement dq realizing the mode exactly: g_i(dq) = 0 for the
  /// contacting contacts, < 0 for the others, and the stated tangential signs.
  Vector twist;
};

struct ContactModes {
  std::size_t dof = 0;
  bool friction = false;
  /// Contacting/separating modes: with friction, `contacting_modes` counts them and `modes`
  /// lists the sticking/sliding modes; without, `modes` lists them. Sorted: more contacting
  /// contacts first, then by contacting set, tight normals and slidings.
  std::size_t contacting_modes = 0;
  std::vector<ContactMode> modes;
  /// The nonzero pieces whose lattices were merged, and their faces (before merging).
  std::size_t pieces = 0;
  std::size_t faces = 0;
};

/// Every contact mode of the scene, exact, each with a witness.
/// @throws InputError on an invalid scene. @throws LimitError past options.max_modes modes,
///   options.analysis.max_pieces tree nodes, or the time limit.
ContactModes contact_modes(const Scene& scene, const ModesOptions& options = {});

/// The rows [t; x cross t] whose signs give the contact's sliding at its normal `normal`:
/// one planar, two spatial (see above). Primitive integer vectors.
Matrix tangential_rows(Space space, const Contact& contact, std::size_t normal);

}  // namespace polycone
