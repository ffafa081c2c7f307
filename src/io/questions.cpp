// batch's questions (questions.hpp): each line parsed once by the JsonValue reader, the
// documents read from the parsed tree, the reports built by their own files
// (report_documents.hpp) and written on one line by the one JSON writer.
#include "polycone/io/questions.hpp"

#include <algorithm>
#include <iterator>

#include "documents.hpp"
#include "json_value.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/json_text.hpp"
#include "report_documents.hpp"
#include "scene_reader.hpp"

namespace polycone::io {
namespace {

using detail::JsonValue;
using Kind = JsonValue::Kind;

// The exit codes a failed line reports (CONVENTIONS.md 4).
constexpr int kBadInput = 2;
constexpr int kLimit = 3;

const JsonValue* member(const JsonValue& obj, const std::string& key) {
  return detail::Reader::find(obj, key);
}

// A value as the line spells it, for messages.
std::string spelled(const JsonValue& v) {
  if (v.kind == Kind::number) return v.text;
  if (v.kind == Kind::string) return detail::json_quoted(v.text);
  std::string text;
  detail::write_pretty_json(text, v);
  return text;
}

// Refuses a key that the question does not read (a misspelled "bset" would otherwise be
// answered with the default), suggesting the closest one.
void check_question_keys(const JsonValue& q, const std::string& kind, const char* doc_key,
                         const std::string& where) {
  std::vector<std::string> allowed = {"question", doc_key};
  if (kind == "resists") allowed.emplace_back("wrench");
  if (kind == "grasp") allowed.insert(allowed.end(), {"fingers", "best", "all"});
  if (kind == "fixture") allowed.insert(allowed.end(), {"lattice", "locator_radius"});
  for (const auto& m : q.members) {
    if (std::find(allowed.begin(), allowed.end(), m.first) != allowed.end()) continue;
    std::string message = where;
    message += ": " + m.first + ": " + unknown_key_message(m.first, allowed);
    message += " (the question '" + kind + "' reads ";
    for (std::size_t k = 0; k < allowed.size(); ++k) {
      message += k ? ", \"" : "\"";
      message += allowed[k];
      message += '"';
    }
    message += ")";
    throw InputError(message);
  }
}

// An integer key in [1, most], as the CLI's option of the same name checks it.
std::size_t count(const JsonValue& v, const char* key, std::size_t most, const std::string& where) {
  const bool digits = v.kind == Kind::number && !v.text.empty() &&
                      v.text.find_first_not_of("0123456789") == std::string::npos;
  if (digits && v.text.size() <= 19) {
    const std::size_t n = std::stoull(v.text);
    if (n >= 1 && n <= most) return n;
  }
  throw InputError(where + ": " + key + ": expected an integer from 1 to " + std::to_string(most) +
                   ", got " + spelled(v));
}

// A length key: a JSON number or a string such as "1/4".
Rational length(const JsonValue& q, const char* key, bool required, bool zero_ok,
                const std::string& where) {
  const JsonValue* v = member(q, key);
  if (!v) {
    if (required)
      throw InputError(where + ": " + key + ": the question 'fixture' needs \"" + key +
                       "\": a number");
    return 0;
  }
  const std::string text =
      v->kind == Kind::number || v->kind == Kind::string ? v->text : spelled(*v);
  return length_value(text, where + ": " + key, zero_ok);
}

// The report of a question's scene document.
detail::Json scene_answer(const std::string& kind, const SceneFile& file, const JsonValue& q,
                          const std::string& where, const AnalysisOptions& o) {
  const Scene s = scene_with_contacts(file);
  using detail::Json;
  if (kind == "analyze") return analysis_document(s, analyze(s, o));
  if (kind == "form_closure") return Json{{"form_closure", is_form_closed(s)}};
  if (kind == "force_closure") {
    const ForceClosure f = force_closure(s, o);
    return Json{{"force_closure", f.determined ? Json(f.closed) : Json()},
                {"decided_by", f.decided_by}};
  }
  if (kind == "quality") return quality_document(s, measure_quality(s, quality_frame(file), o));
  // resists
  const JsonValue* wrench = member(q, "wrench");
  if (!wrench || wrench->kind != Kind::array)
    throw InputError(where + ": wrench: the question 'resists' needs \"wrench\": [...]");
  std::vector<Rational> w;
  for (const JsonValue& item : wrench->items) {
    Rational r;
    if (!parse_rational(item.text, r)) {
      std::string what = where;
      what += ": wrench: '";
      what += item.text;
      what += "' is not a number";
      throw InputError(what);
    }
    w.push_back(r);
  }
  if (w.size() != dof(s.space))
    throw InputError(where + ": wrench: expected " + std::to_string(dof(s.space)) +
                     " numbers, got " + std::to_string(w.size()));
  return resists_document(resists(s, w, o), w, where);
}

detail::Json answer_document(std::string_view text, const std::string& where,
                             const AnalysisOptions& o) {
  JsonValue q;
  detail::JsonError error;
  if (!detail::parse_json(text, q, error)) {
    // JSON refused all the same (a duplicate key, nesting past the bound) is located.
    if (!error.syntax) throw InputError(where + ": " + error.located());
    throw InputError(where + ": not a JSON object on one line");
  }
  if (q.kind != Kind::object) throw InputError(where + ": not a JSON object on one line");
  if (member(q, "polycone")) {  // a bare scene
    const Scene s = scene_with_contacts(scene_from_json(q, where));
    return analysis_document(s, analyze(s, o));
  }
  const JsonValue* question = member(q, "question");
  if (!question || question->kind != Kind::string)
    throw InputError(where + ": expected a scene (with \"polycone\") or {\"question\": ...}");
  const std::string kind = question->text;
  static const char* const kKinds[] = {"analyze", "form_closure", "force_closure", "quality",
                                       "resists", "grasp",        "fixture",       "assembly"};
  if (std::find(std::begin(kKinds), std::end(kKinds), kind) == std::end(kKinds))
    throw InputError(where + ": question: unknown question '" + kind +
                     "': expected analyze, form_closure, force_closure, quality, resists, "
                     "grasp, fixture or assembly");
  const char* doc_key = kind == "assembly" ? "assembly" : "scene";
  check_question_keys(q, kind, doc_key, where);
  const JsonValue* doc = member(q, doc_key);
  if (!doc || doc->kind != Kind::object)
    throw InputError(where + ": the question '" + kind + "' needs \"" + doc_key + "\": {...}");
  const std::string doc_where = where + ": " + doc_key;
  if (kind == "assembly") {
    const assembly::Assembly a = assembly_from_json(*doc, doc_where);
    assembly::AssemblyOptions ao;
    ao.analysis = o;
    return assembly_document(a, assembly::plan_assembly(a, ao), {});
  }
  if (kind == "grasp") {
    const SynthesisScene s = synthesis_scene_from_json(*doc, doc_where);
    synthesis::GraspOptions g;
    // the CLI's --fingers, --best and --all, with the same ranges
    const JsonValue* fingers = member(q, "fingers");
    if (!fingers) throw InputError(where + ": fingers: the question 'grasp' needs \"fingers\": K");
    g.fingers = count(*fingers, "fingers", kMaxFingers, where);
    const JsonValue* all = member(q, "all");
    if (all && all->kind != Kind::boolean)
      throw InputError(where + ": all: expected true or false, got " + spelled(*all));
    const bool every = all && all->boolean;
    const JsonValue* best = member(q, "best");
    if (every && best)
      throw InputError(where + ": best: \"best\" and \"all\": true exclude each other");
    g.best = every ? 0 : best ? count(*best, "best", kMaxBest, where) : 1;
    g.threads = 1;  // the lines are the parallel work
    g.analysis = o;
    return grasps_document(s, synthesis::synthesize_grasps(s.base, s.frame, s.candidates, g));
  }
  if (kind == "fixture") {
    const FixtureScene s = fixture_scene_from_json(*doc, doc_where);
    synthesis::FixtureOptions f;
    f.pitch = length(q, "lattice", true, false, where);
    f.radius = length(q, "locator_radius", false, true, where);
    return fixtures_document(s, synthesis::synthesize_fixtures(s.part, f));
  }
  return scene_answer(kind, scene_from_json(*doc, doc_where), q, where, o);
}

// {"line": L, ...the object's members}, on one line.
std::string with_line(std::size_t line, const detail::Json& object) {
  const std::string body = detail::json_string(object, detail::JsonLayout::one_line);
  return "{\"line\":" + std::to_string(line) + (body.size() > 2 ? "," + body.substr(1) : "}");
}

}  // namespace

Rational length_value(const std::string& text, const std::string& name, bool zero_ok) {
  Rational x;
  if (!parse_rational(text, x))
    throw InputError(name + ": expected a number (such as 1, 0.5 or 1/4), got \"" + text + "\"");
  if (x < 0 || (!zero_ok && x == 0))
    throw InputError(name + ": must be " + (zero_ok ? ">= 0" : "> 0") + ", got " + text);
  return x;
}

std::string answer_question(std::string_view line, const std::string& where,
                            const AnalysisOptions& options) {
  return detail::json_string(answer_document(line, where, options), detail::JsonLayout::one_line);
}

BatchLine answer_batch_line(std::size_t line, std::string_view text, const std::string& source,
                            const AnalysisOptions& options, const OptionSpelling& spelling) {
  using detail::Json;
  const std::string where = source + ":" + std::to_string(line);
  try {
    return {with_line(line, answer_document(text, where, options)), 0};
  } catch (const Interrupted&) {
    throw;
  } catch (const LimitError& e) {
    check_time_limit("the batch");  // the time limit and Ctrl-C end the whole batch
    return {with_line(line, Json{{"error", e.spelt(spelling)}, {"exit", kLimit}}), kLimit};
  } catch (const InputError& e) {
    return {with_line(line, Json{{"error", e.spelt(spelling)}, {"exit", kBadInput}}), kBadInput};
  }
}

}  // namespace polycone::io
