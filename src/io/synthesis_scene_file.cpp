// Reading synthesis scenes (synthesis_scene_file.hpp).
#include "polycone/io/synthesis_scene_file.hpp"

#include <istream>
#include <ostream>

#include "documents.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"
#include "scene_geometry.hpp"
#include "scene_reader.hpp"

namespace polycone::io {

using detail::JsonValue;
using detail::Reader;
using Kind = JsonValue::Kind;

SynthesisScene parse_synthesis_scene(const std::string& text, const std::string& source) {
  return synthesis_scene_from_json(detail::parse_document(text, source, "a JSON scene"), source);
}

SynthesisScene synthesis_scene_from_json(const JsonValue& root, const std::string& source) {
  const Reader r(source);
  r.expect(root, Kind::object, "", "a JSON object");
  const JsonValue* cand = Reader::find(root, "candidates");
  if (!cand) r.fail("", "missing key 'candidates' (points on the object, or {\"spacing\": s})");
  if (!Reader::find(root, "object")) r.fail("", "grasp synthesis needs an \"object\"");
  SynthesisScene out;
  // The rest is a scene: read it without "candidates", as `analyze` would.
  JsonValue rest = root;
  rest.members.erase(
      std::remove_if(rest.members.begin(), rest.members.end(),
                     [](const detail::JsonMember& m) { return m.first == "candidates"; }),
      rest.members.end());
  const SceneFile file = scene_from_json(rest, source);
  out.base = scene_with_contacts(file);
  out.frame = quality_frame(file);
  out.outline = scene_outline(file);
  const Space space = out.base.space;
  const geometry::Geometry& g = file.geometry;
  out.object = *g.object;
  const std::size_t k = point_dim(space);
  const char* sname = to_string(space);
  if (cand->kind == Kind::object) {
    r.check_keys(*cand, {"spacing"}, "candidates");
    const JsonValue* s = Reader::find(*cand, "spacing");
    if (!s) r.fail("candidates", "missing key 'spacing' (or give a list of points)");
    out.spec.spacing = r.number(*s, "candidates.spacing");
    if (*out.spec.spacing <= 0)
      r.fail("candidates.spacing", "must be > 0, got " + Reader::shown(*s));
  } else {
    r.expect(*cand, Kind::array, "candidates", "a list of {\"point\": [...]}, or {\"spacing\": s}");
    for (std::size_t i = 0; i < cand->items.size(); ++i) {
      const std::string path = "candidates[" + std::to_string(i) + "]";
      const JsonValue& c = cand->items[i];
      r.expect(c, Kind::object, path, "an object with \"point\"");
      r.check_keys(c, {"point"}, path);
      const JsonValue* p = Reader::find(c, "point");
      if (!p) r.fail(path, "missing key 'point'");
      out.spec.points.push_back(r.numbers(*p, path + ".point", k, sname));
    }
    if (out.spec.points.empty()) r.fail("candidates", "no candidate points");
  }
  try {
    out.candidates = synthesis::make_candidates(space, out.object, out.spec, g.tolerance);
  } catch (const LimitError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  // The scene's "friction" holds for the candidates' contacts too.
  if (const JsonValue* f = Reader::find(root, "friction")) {
    const Rational mu = r.friction(*f, "friction");
    for (auto& cs : out.candidates.contacts)
      for (Contact& c : cs) c.friction = mu;
  }
  // So do its "soft" and "torsion" (the scene reader has checked them).
  const JsonValue* soft = Reader::find(root, "soft");
  if (soft && soft->kind == Kind::boolean && soft->boolean) {
    const JsonValue* t = Reader::find(root, "torsion");
    for (auto& cs : out.candidates.contacts)
      for (Contact& c : cs) {
        c.soft = true;
        if (t) c.torsion = r.number(*t, "torsion");
      }
  }
  return out;
}

SynthesisScene read_synthesis_scene(std::istream& in, const std::string& source) {
  return parse_synthesis_scene(detail::read_stream_text(in, source), source);
}

SynthesisScene read_synthesis_scene_file(const std::string& path) {
  return parse_synthesis_scene(detail::read_text_file(path), path);
}

}  // namespace polycone::io
