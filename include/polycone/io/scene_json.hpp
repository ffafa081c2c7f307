#pragma once
// Scene files (CONVENTIONS.md 3): JSON with "polycone": 1.
//
//   {"polycone": 1, "name": "...", "space": "planar" | "spatial",
//    "contacts": [{"name": "P1", "point": [1, 1], "normal": [0, 1]},
//                 {"point": [..], "normals": [[..], [..]], "combine": "all" | "any",
//                  "friction": 0.5, "friction_edges": 12}],
//    "friction": 0.3,                optional, mu of the contacts that give no "friction"
//    "friction_edges": 8,            optional, spatial friction pyramids (per contact too)
//    "soft": true, "torsion": 0.01,  optional, soft-finger contacts (spatial; per contact too)
//    "centroid": [x, y(, z)],        optional, the point the quality takes moments about
//    "torque_scale": 2,              optional, > 0, the quality's moment divisor
//    "outline": [[x, y], ...]}       optional, the body's polygon for pictures
//
// Numbers are exact: JSON integers, JSON decimals read as the exact decimal they spell
// (0.1 is 1/10, 1e400 is 10^400), or strings such as "3/2" or "1e-400", within the limits
// of parse_rational (kMaxDecimalExponent, kMaxNumberDigits). Unknown keys are errors (a
// typo must not be silently ignored), and every error names the JSON path. The JSON itself
// is read strictly (RFC 8259), nested at most 1000 deep.
//
// The reader only reads: it returns what the file says (a SceneFile). The contacts of the
// geometry keys (CONVENTIONS.md 5) are derived by the caller, scene_with_contacts().
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "polycone/analysis/quality.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::io {

/// What a scene file says, read and checked, nothing derived.
struct SceneFile {
  /// The file's name in messages (the reader's `source`).
  std::string source;
  /// The name, space and friction_edges, the hand-written "contacts" (each with the scene's
  /// defaults applied where it gives no value of its own, apply_defaults()). No contact from
  /// the geometry keys.
  Scene scene;
  /// The "outline" key: the body's polygon for pictures (scene_outline()).
  std::vector<std::vector<Rational>> outline;
  /// The quality's keys "centroid" and "torque_scale" (quality_frame()).
  std::optional<std::vector<Rational>> centroid;
  std::optional<Rational> torque_scale;
  /// The top-level "friction", "soft" and "torsion": the values of the contacts that give
  /// none, the derived ones too.
  ContactDefaults defaults;
  /// Whether the file has any geometry key ("object", "fingers", "environment",
  /// "tolerance"), and what they say: shapes in the scene's frame (poses applied, meshes
  /// read and snapped to the tolerance's grid). Without geometry keys, an empty geometry.
  bool has_geometry = false;
  geometry::Geometry geometry;
};

/// @throws InputError "source: invalid JSON: line L, column C: what" for malformed JSON,
///   "source: line L, column C: duplicate key ..." and "source: line L, column C: arrays and
///   objects nested more than 1000 deep ..." for JSON refused all the same, and
///   "source: contacts[3].normal: expected 2 numbers for a planar scene, got 3" for a
///   well-formed file that is not a valid scene; ParseError "source: empty file ...",
///   "source: binary file ...".
SceneFile read_scene(std::istream& in, const std::string& source);
/// read_scene on a file. @throws ParseError "path: cannot open: <reason>" and
///   "path: cannot read: is a directory" too.
SceneFile read_scene_file(const std::string& path);
SceneFile parse_scene(const std::string& text, const std::string& source);

/// The scene the analyses take: the file's own contacts, then those derived from its
/// geometry (geometry::with_derived_contacts(): one per finger, then each environment
/// shape's), which take the file's defaults (apply_defaults(), the one place they are
/// applied). A file without geometry keys gives its scene as read.
/// @throws InputError "source: fingers[1] ('F2') ... does not touch the object ..." and the
///   other errors of geometry::derive_contacts(), named after the file; "source: soft: soft
///   contacts need \"torsion\" ..." for derived contacts made soft without a torsion.
Scene scene_with_contacts(const SceneFile& file);

/// The frame the file's quality is measured in: the "centroid" key, else the object's
/// (area or volume) centroid, else none; the "torque_scale" key; the object's vertices, else
/// the "outline" (for the default torque scale).
QualityFrame quality_frame(const SceneFile& file);

/// The body's outline a picture draws: the "outline" key, else a planar object's polygon,
/// else none.
std::vector<std::vector<Rational>> scene_outline(const SceneFile& file);

/// scene_with_contacts(parse_scene(text, source)) and scene_with_contacts(read_scene_file(
/// path)): a file read into the scene an analysis takes (what the CLI's commands do).
Scene load_scene(const std::string& text, const std::string& source);
Scene load_scene_file(const std::string& path);

}  // namespace polycone::io

namespace polycone::io {

/// Writes a scene as a plain scene file (CONVENTIONS.md 3): "polycone", "name", "space",
/// the contacts ("normal" for one normal combined "all", else "normals" and "combine"; "kind"
/// and "with" when they have them, and each contact's friction),
/// "friction_edges" when it is not the default, soft contacts' "soft" and "torsion", the
/// frame's "centroid" and "torque_scale" when it has them (quality_frame(): a derived
/// object's centroid too), and the outline. No geometry keys: read back, the file gives the
/// same contacts, hence the same analysis (the quality's default torque scale then comes from
/// the outline, planar, or the contact points, spatial, instead of the object's vertices).
/// Numbers are JSON integers, or exact strings "p/q".
void write_scene_json(std::ostream& out, const Scene& scene, const QualityFrame& frame = {},
                      const std::vector<std::vector<Rational>>& outline = {});

}  // namespace polycone::io
