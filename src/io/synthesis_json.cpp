// Synthesis scenes and the grasp report (synthesis_json.hpp).
#include "polycone/io/synthesis_json.hpp"

#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "json_text.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"
#include "scene_geometry.hpp"
#include "scene_reader.hpp"

namespace polycone {

using detail::JsonValue;
using detail::Reader;
using Kind = JsonValue::Kind;

SynthesisScene parse_synthesis_scene(const std::string& text, const std::string& source) {
  JsonValue root = detail::parse_document(text, source, "a JSON scene");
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
  std::string rest_text;
  detail::write_pretty_json(rest_text, rest);
  out.base = parse_scene(rest_text, source);
  const Space space = out.base.space;
  const geometry::Geometry g = detail::read_geometry(r, rest, space, detail::base_folder(source));
  out.object = *g.object;
  const std::size_t k = point_dim(space);
  const char* sname = space == Space::planar ? "planar" : "spatial";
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

namespace {

using json = nlohmann::ordered_json;

json exact(const Rational& q) { return detail::json_rational(q); }

json point(const geometry::Point& p) {
  json a = json::array();
  for (const Rational& x : p) a.push_back(exact(x));
  return a;
}

json count(std::uint64_t x) { return json(x); }

}  // namespace

void write_grasps_json(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g) {
  json j;
  j["polycone"] = 1;
  j["name"] = s.base.name;
  j["space"] = s.base.space == Space::planar ? "planar" : "spatial";
  j["fingers"] = g.fingers;
  j["friction"] = g.friction;
  json cands = json::array();
  for (const auto& p : s.candidates.points) cands.push_back(point(p));
  j["candidates"] = cands;
  j["subsets"] = json{{"total", detail::json_integer(g.subsets)},
                      {"decided", count(g.decided)},
                      {"pruned_by_count", count(g.pruned_by_count)},
                      {"pruned_by_forces", count(g.pruned_by_forces)},
                      {"pruned_by_bound", count(g.pruned_by_bound)},
                      {"closed", count(g.closed)}};
  json grasps = json::array();
  for (const synthesis::Grasp& gr : g.grasps) {
    json e;
    e["candidates"] = gr.candidates;
    json pts = json::array();
    for (std::size_t i : gr.candidates) pts.push_back(point(s.candidates.points[i]));
    e["points"] = pts;
    e["quality"] = gr.quality.epsilon;
    e["quality_squared"] = exact(gr.quality.epsilon_squared);
    e["quality_exact"] = gr.quality.exact;
    grasps.push_back(e);
  }
  j["grasps"] = grasps;
  detail::write_pretty_json(out, j);
  out << '\n';
}

void write_grasps_text(std::ostream& out, const SynthesisScene& s,
                       const synthesis::GraspSynthesis& g) {
  out << "grasp synthesis" << (s.base.name.empty() ? "" : " \"" + s.base.name + "\"") << ": "
      << g.fingers << " fingers, " << g.candidates << " candidates, "
      << (g.friction ? "force closure (friction)" : "form closure (frictionless)") << "\n";
  out << "subsets: " << g.subsets.get_str() << "; decided " << g.decided << ", pruned "
      << g.pruned_by_count << " (too few rows) + " << g.pruned_by_forces
      << " (forces miss a half-space) + " << g.pruned_by_bound << " (quality bound); closed "
      << g.closed << "\n";
  if (g.grasps.empty()) out << "no grasp closes\n";
  for (std::size_t k = 0; k < g.grasps.size(); ++k) {
    const auto& gr = g.grasps[k];
    out << "  " << k + 1 << ". epsilon " << gr.quality.epsilon << (gr.quality.exact ? "" : " (~)")
        << ":";
    for (std::size_t i : gr.candidates) {
      out << " " << i << " (";
      for (std::size_t c = 0; c < s.candidates.points[i].size(); ++c)
        out << (c ? ", " : "") << s.candidates.points[i][c].get_str();
      out << ")";
    }
    out << "\n";
  }
}

}  // namespace polycone
