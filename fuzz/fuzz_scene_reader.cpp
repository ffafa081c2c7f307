// Fuzz target: the JSON scene reader (io/scene_json, io/scene_geometry_json) and the
// contacts it derives from geometry. Any bytes either give a scene or throw InputError
// naming the source, never crash. A scene that parses is written as a plain scene and read
// back to the same file. A small one is analysed, and answers that must agree are compared:
// form closure by the tree and by the direct test; frictionless force closure and form
// closure; the displacement set is empty exactly when the body is held; an escape motion
// satisfies the rows of its choice. The same bytes are read as an assembly file too: it parses
// or throws InputError naming the source; a small one is planned, and every step is checked
// against the blocking graph of its own direction (no arc enters the removed set, no fixed
// part moves, the groups split are groups still together). And as a fixture scene: it parses
// or throws InputError naming the source; a small polygon's fixtures are searched on a lattice
// of half its size, and every design must be form-closed by the conversion, with its
// locators sorted from [0, 0].
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.hpp"
#include "polycone/analysis/displacements.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/assembly/plan.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/assembly_file.hpp"
#include "polycone/io/assembly_report.hpp"
#include "polycone/io/fixtures_report.hpp"
#include "polycone/io/scene_json.hpp"

using namespace polycone;

namespace {

std::string plain(const Scene& s) {
  std::ostringstream out;
  io::write_scene_json(out, s);
  return out.str();
}

bool small_scene(const Scene& s) {
  if (s.contacts.size() > 8) return false;
  std::size_t any = 0;
  for (const Contact& c : s.contacts) {
    if (c.normals.size() > 3) return false;
    if (c.combine == Combine::any) ++any;
    if (!fuzz::small_numbers(c.normals, 48) ||
        !fuzz::small_numbers(std::vector<std::vector<Rational>>{c.point}, 48))
      return false;
  }
  return any <= 4;
}

void compare_answers(const Scene& scene) {
  AnalysisOptions options;
  options.max_pieces = 500;
  const FormClosure fc = form_closure(scene, options);
  fuzz::check(is_form_closed(scene) == fc.closed, "form closure: the tree and the direct test");
  const DisplacementSet ds = admissible_displacements(scene, options);
  fuzz::check(ds.pieces.empty() == fc.closed, "held exactly when no displacement but 0 is left");
  if (!fc.closed) {
    bool nonzero = false;
    for (const Integer& x : fc.escape) nonzero = nonzero || x != 0;
    fuzz::check(nonzero && fc.escape_choice.size() <= scene.contacts.size(),
                "an escape motion is given");
    std::size_t k = 0;  // the choice counts the "any" contacts, in order
    for (const Contact& c : scene.contacts) {
      std::vector<std::size_t> used;
      if (c.combine == Combine::any) {
        fuzz::check(k < fc.escape_choice.size(), "a choice for each any contact");
        used.push_back(fc.escape_choice[k++]);
      } else {
        for (std::size_t j = 0; j < c.normals.size(); ++j) used.push_back(j);
      }
      for (std::size_t j : used) {
        const Vector d = contact_vector(scene.space, c.point, c.normals.at(j));
        fuzz::check(dot(d, fc.escape) <= 0, "the escape motion keeps every contact of its choice");
      }
    }
  }
  bool frictionless = true;
  for (const Contact& c : scene.contacts)
    frictionless = frictionless && !(c.friction && *c.friction > 0);
  if (frictionless) {
    fuzz::check(force_closure(scene, options).closed == fc.closed,
                "without friction, force closure is form closure");
  }
}

// Runs a reader on the bytes: true when it parsed; a refusal must name the source (a size
// past a documented limit is refused too, with LimitError).
template <class Read>
bool parsed(const Read& read) {
  try {
    read();
    return true;
  } catch (const InputError& e) {
    fuzz::check(std::string(e.what()).rfind("fuzz.json", 0) == 0, "message names the file",
                e.what());
  } catch (const LimitError&) {
  }
  return false;
}

void check_assembly(const std::string& text) {
  assembly::Assembly a;
  if (!parsed([&] { a = io::parse_assembly(text, "fuzz.json"); })) return;
  if (a.parts.size() > 5) return;
  for (const auto& part : a.parts)
    for (const auto& shape : part.shapes)
      if (const auto* poly = std::get_if<geometry::Polygon>(&shape.body)) {
        if (poly->vertices.size() > 12 || !fuzz::small_numbers(poly->vertices, 32)) return;
      } else {
        const auto& p = std::get<geometry::Polyhedron>(shape.body);
        if (p.triangles.size() > 24 || !fuzz::small_numbers(p.vertices, 32)) return;
      }
  assembly::AssemblyOptions options;
  options.ndbg.cells.max_cells = 4000;
  options.analysis.max_pieces = 200;
  assembly::AssemblyPlan plan;
  try {
    plan = assembly::plan_assembly(a, options);
  } catch (const InputError&) {
    return;  // overlapping parts, a saddle vertex: refused with a message
  } catch (const LimitError&) {
    return;
  }
  std::vector<assembly::PartSet> groups{{}};
  for (std::size_t i = 0; i < a.parts.size(); ++i) groups[0].push_back(i);
  for (const auto& st : plan.sequence.steps) {
    assembly::PartSet g = st.remove;
    g.insert(g.end(), st.from.begin(), st.from.end());
    std::sort(g.begin(), g.end());
    const auto it = std::find(groups.begin(), groups.end(), g);
    fuzz::check(it != groups.end(), "a step splits a group still together");
    const assembly::BlockingGraph graph =
        assembly::blocking_graph(plan.relations, assembly::Motion::extended, st.direction);
    for (std::size_t i : st.remove) {
      fuzz::check(!a.parts[i].fixed, "no fixed part moves");
      for (std::size_t j : st.from)
        fuzz::check(!graph.blocks(j, i), "no part left behind blocks a removed one");
    }
    groups.erase(it);
    groups.push_back(st.remove);
    groups.push_back(st.from);
  }
}

void check_fixtures(const std::string& text) {
  io::FixtureScene f;
  if (!parsed([&] { f = io::parse_fixture_scene(text, "fuzz.json"); })) return;
  const auto& v = f.part.vertices;
  if (v.size() > 6 || !fuzz::small_numbers(v, 24)) return;
  Rational lo_x = v[0][0], hi_x = lo_x, lo_y = v[0][1], hi_y = lo_y;
  for (const auto& p : v) {
    lo_x = std::min(lo_x, p[0]);
    hi_x = std::max(hi_x, p[0]);
    lo_y = std::min(lo_y, p[1]);
    hi_y = std::max(hi_y, p[1]);
  }
  synthesis::FixtureOptions o;
  o.pitch = std::max(hi_x - lo_x, hi_y - lo_y) / 2;
  o.radius = text.size() % 2 ? o.pitch / 7 : Rational(0);
  // Small bounds, so that one input stays within milliseconds under the sanitizers.
  o.max_fixtures = 100;
  o.max_triples = 20000;
  o.max_holes = 400;
  synthesis::FixtureSynthesis r;
  try {
    r = synthesis::synthesize_fixtures(f.part, o);
  } catch (const LimitError&) {
    return;
  }
  for (const synthesis::Fixture& d : r.fixtures) {
    fuzz::check(d.locators[0][0] == 0 && d.locators[0][1] == 0, "the first locator at [0, 0]");
    fuzz::check(d.locators[0] < d.locators[1] && d.locators[1] < d.locators[2],
                "the locators sorted");
    fuzz::check(is_form_closed(synthesis::fixture_scene(d)),
                "a fixture is form-closed by the conversion");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  check_assembly(text);
  check_fixtures(text);
  Scene scene;
  if (!parsed([&] { scene = io::load_scene(text, "fuzz.json"); })) return 0;
  const std::string written = plain(scene);
  const std::string again = plain(io::load_scene(written, "written.json"));
  fuzz::check(again == written, "a written scene reads back the same", written + "\n" + again);
  if (!small_scene(scene)) return 0;
  try {
    compare_answers(scene);
  } catch (const LimitError&) {
  }
  return 0;
}
