#pragma once
// Synthesis scenes (CONVENTIONS.md 6), the input of `polycone synth grasp`.
//
// A synthesis scene is a scene file (section 3 and 5 keys) with an "object" and
// "candidates": [{"point": [...]}, ...] (points on the object's boundary), or
// {"spacing": s}. Its own contacts (fingers, environment, "contacts") are kept in every
// grasp; its "friction" applies to the candidates' contacts too.
#include <iosfwd>
#include <string>

#include "polycone/synthesis/grasp.hpp"

namespace polycone::io {

struct SynthesisScene {
  Scene base;  ///< the scene's own contacts and keys
  /// The quality's frame (quality_frame() of the file: its keys, else the object's).
  QualityFrame frame;
  /// The body's outline for the picture (scene_outline() of the file).
  std::vector<std::vector<Rational>> outline;
  geometry::Shape object;
  synthesis::CandidateSpec spec;
  synthesis::Candidates candidates;
};

/// @throws InputError "source: candidates[2].point: ..." and the scene reader's errors;
///   "source: synthesis needs an \"object\"" and "... needs \"candidates\"".
SynthesisScene parse_synthesis_scene(const std::string& text, const std::string& source);
SynthesisScene read_synthesis_scene(std::istream& in, const std::string& source);
SynthesisScene read_synthesis_scene_file(const std::string& path);

}  // namespace polycone::io
