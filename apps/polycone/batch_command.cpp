// `polycone batch [FILE] [--threads N] [-o OUT]`: a stream of questions, one JSON object per
// line, answered by one JSON report per line, in order (docs/FORMATS.md section 11), so that
// Python, shell and MPI drivers can send millions of questions to one process.
//
// A line is a scene (it has "polycone"), answered as `analyze --json` would; or a question
// {"question": Q, "scene": {...}, ...} with Q one of "analyze", "form_closure",
// "force_closure", "quality", "resists" (with "wrench": [...]), "grasp" (with "fingers"
// and "best" or "all"; the scene a synthesis scene), "fixture" (with "lattice" and optionally
// "locator_radius"; the scene a fixture scene), "assembly" (with "assembly": {...}).
// A report is {"line": L, ...}; a line that fails is {"line": L, "error": "...", "exit": 2
// or 3}, and the others go on. Blank lines are skipped. The exit code is the largest of the
// lines' (0 when every line is answered).
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/analysis/analyze.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/assembly_json.hpp"
#include "polycone/io/fixture_json.hpp"
#include "polycone/io/json_text.hpp"
#include "polycone/io/report.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/io/synthesis_json.hpp"

namespace polycone::cli {
namespace {

struct BatchArgs {
  std::string file = "-";
  std::string output;
  std::size_t threads = 0;
  std::size_t max_pieces = AnalysisOptions{}.max_pieces;
};

// The JSON text without the layout's whitespace: one line.
std::string one_line(const std::string& pretty) {
  std::string out;
  out.reserve(pretty.size());
  bool in_string = false, escaped = false;
  for (char c : pretty) {
    if (in_string) {
      out += c;
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c == ' ' || c == '\n' || c == '\t' || c == '\r') continue;
    out += c;
  }
  return out;
}

// {"line": L, ...rest of the object}
std::string with_line(std::size_t line, const std::string& object) {
  const std::string body = one_line(object);
  return "{\"line\":" + std::to_string(line) + (body.size() > 2 ? "," + body.substr(1) : "}");
}

using nlohmann::ordered_json;

// Refuses a key that the question does not read (a misspelled "bset" would otherwise be
// answered with the default), suggesting the closest one.
void check_question_keys(const ordered_json& q, const std::string& kind, const char* doc_key,
                         const std::string& where) {
  std::vector<std::string> allowed = {"question", doc_key};
  if (kind == "resists") allowed.emplace_back("wrench");
  if (kind == "grasp") allowed.insert(allowed.end(), {"fingers", "best", "all"});
  if (kind == "fixture") allowed.insert(allowed.end(), {"lattice", "locator_radius"});
  for (const auto& item : q.items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
    std::string message = where;
    message += ": " + item.key() + ": " + unknown_key_message(item.key(), allowed);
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
std::size_t count(const ordered_json& q, const char* key, std::size_t most,
                  const std::string& where) {
  const ordered_json& v = q[key];
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() < 1 || v.get<std::uint64_t>() > most)
    throw InputError(where + ": " + key + ": expected an integer from 1 to " +
                     std::to_string(most) + ", got " + v.dump());
  return v.get<std::size_t>();
}

std::string answer(const std::string& text, const std::string& where, const AnalysisOptions& o) {
  const ordered_json q = ordered_json::parse(text, nullptr, false);
  if (q.is_discarded() || !q.is_object())
    throw InputError(where + ": not a JSON object on one line");
  if (q.contains("polycone")) {  // a bare scene
    const Scene s = parse_scene(text, where);
    std::ostringstream out;
    write_report_json(out, s, analyze(s, o));
    return out.str();
  }
  if (!q.contains("question") || !q["question"].is_string())
    throw InputError(where + ": expected a scene (with \"polycone\") or {\"question\": ...}");
  const std::string kind = q["question"].get<std::string>();
  static const char* const kKinds[] = {"analyze", "form_closure", "force_closure", "quality",
                                       "resists", "grasp",        "fixture",       "assembly"};
  if (std::find(std::begin(kKinds), std::end(kKinds), kind) == std::end(kKinds))
    throw InputError(where + ": question: unknown question '" + kind +
                     "': expected analyze, form_closure, force_closure, quality, resists, "
                     "grasp, fixture or assembly");
  const char* doc_key = kind == "assembly" ? "assembly" : "scene";
  check_question_keys(q, kind, doc_key, where);
  if (!q.contains(doc_key) || !q[doc_key].is_object())
    throw InputError(where + ": the question '" + kind + "' needs \"" + doc_key + "\": {...}");
  const std::string doc = *json_member_text(text, doc_key);  // its numbers' exact spelling
  const std::string doc_where = where + ": " + doc_key;
  std::ostringstream out;
  if (kind == "assembly") {
    const assembly::Assembly a = parse_assembly(doc, doc_where);
    assembly::AssemblyOptions ao;
    ao.analysis = o;
    write_assembly_json(out, a, assembly::plan_assembly(a, ao));
    return out.str();
  }
  if (kind == "grasp") {
    const SynthesisScene s = parse_synthesis_scene(doc, doc_where);
    synthesis::GraspOptions g;
    // the CLI's --fingers, --best and --all, with the same ranges
    if (!q.contains("fingers"))
      throw InputError(where + ": fingers: the question 'grasp' needs \"fingers\": K");
    g.fingers = count(q, "fingers", 64, where);
    if (q.contains("all") && !q["all"].is_boolean())
      throw InputError(where + ": all: expected true or false, got " + q["all"].dump());
    const bool all = q.contains("all") && q["all"].get<bool>();
    if (all && q.contains("best"))
      throw InputError(where + ": best: \"best\" and \"all\": true exclude each other");
    g.best = all ? 0 : q.contains("best") ? count(q, "best", std::size_t(1) << 30, where) : 1;
    g.threads = 1;  // the lines are the parallel work
    g.analysis = o;
    write_grasps_json(out, s, synthesis::synthesize_grasps(s.base, s.candidates, g));
    return out.str();
  }
  if (kind == "fixture") {
    const FixtureScene s = parse_fixture_scene(doc, doc_where);
    synthesis::FixtureOptions f;
    const auto length = [&](const char* key, bool required, bool zero_ok) -> Rational {
      std::optional<std::string> t = json_member_text(text, key);
      if (t && t->size() >= 2 && t->front() == '"') *t = t->substr(1, t->size() - 2);
      if (!t) {
        if (required)
          throw InputError(where + ": " + key + ": the question 'fixture' needs \"" + key +
                           "\": a number");
        return 0;
      }
      Rational r;
      if (!parse_rational(*t, r) || r < 0 || (!zero_ok && r == 0))
        throw InputError(where + ": " + key + ": expected a number " + (zero_ok ? ">= 0" : "> 0") +
                         ", got " + *t);
      return r;
    };
    f.pitch = length("lattice", true, false);
    f.radius = length("locator_radius", false, true);
    write_fixtures_json(out, s, synthesis::synthesize_fixtures(s.part, f));
    return out.str();
  }
  const Scene s = parse_scene(doc, doc_where);
  if (kind == "analyze") {
    write_report_json(out, s, analyze(s, o));
  } else if (kind == "form_closure") {
    out << ordered_json{{"form_closure", is_form_closed(s)}}.dump();
  } else if (kind == "force_closure") {
    const ForceClosure f = force_closure(s, o);
    out << ordered_json{{"force_closure", f.determined ? ordered_json(f.closed) : ordered_json()},
                        {"decided_by", f.decided_by}}
               .dump();
  } else if (kind == "quality") {
    out << quality_json(s, o).dump();
  } else {  // resists
    if (!q.contains("wrench") || !q["wrench"].is_array())
      throw InputError(where + ": wrench: the question 'resists' needs \"wrench\": [...]");
    std::vector<std::string> texts;
    json_member_text(text, "wrench", &texts);
    std::vector<Rational> w;
    for (const std::string& t : texts) {
      Rational r;
      if (!parse_rational(t, r)) {
        std::string what = where;
        what += ": wrench: '";
        what += t;
        what += "' is not a number";
        throw InputError(what);
      }
      w.push_back(r);
    }
    if (w.size() != dof(s.space))
      throw InputError(where + ": wrench: expected " + std::to_string(dof(s.space)) +
                       " numbers, got " + std::to_string(w.size()));
    out << resistance_json(resists(s, w, o), w, where).dump();
  }
  return out.str();
}

struct Result {
  std::string text;
  int code = kExitOk;
};

Result answer_line(std::size_t line, const std::string& text, const std::string& source,
                   const AnalysisOptions& o) {
  const std::string where = source + ":" + std::to_string(line);
  try {
    return {with_line(line, answer(text, where, o)), kExitOk};
  } catch (const Interrupted&) {
    throw;
  } catch (const LimitError& e) {
    check_time_limit("the batch");  // the time limit and Ctrl-C end the whole batch
    return {with_line(line, ordered_json{{"error", e.what()}, {"exit", kExitLimit}}.dump()),
            kExitLimit};
  } catch (const InputError& e) {
    return {with_line(line, ordered_json{{"error", e.what()}, {"exit", kExitBadInput}}.dump()),
            kExitBadInput};
  }
}

int run_batch(const BatchArgs& args) {
  check_outputs({{"-o", args.output}});
  std::ifstream file;
  std::istream* in = &std::cin;
  const std::string source = args.file == "-" ? kStdinName : args.file;
  if (args.file != "-") {
    std::error_code ec;
    if (std::filesystem::is_directory(args.file, ec))
      throw ParseError(args.file, 0, "cannot read: is a directory");
    file.open(args.file, std::ios::binary);
    if (!file) {
      const int error = errno;
      throw ParseError(args.file, 0, std::string("cannot open: ") + std::strerror(error));
    }
    in = &file;
  }
  AnalysisOptions o;
  o.max_pieces = args.max_pieces;
  std::size_t threads = args.threads ? args.threads : std::thread::hardware_concurrency();
  threads = std::max<std::size_t>(threads, 1);
  std::ostringstream all;
  int code = kExitOk;
  std::size_t line_number = 0;
  // Chunks of lines: answered in parallel, written in order, so the memory stays bounded.
  constexpr std::size_t kChunk = 1024;
  std::string line;
  bool more = true;
  while (more) {
    std::vector<std::pair<std::size_t, std::string>> chunk;
    while (chunk.size() < kChunk && (more = static_cast<bool>(std::getline(*in, line)))) {
      ++line_number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      chunk.emplace_back(line_number, line);
    }
    std::vector<Result> results(chunk.size());
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_lock;
    const auto work = [&] {
      try {
        for (std::size_t k = next++; k < chunk.size(); k = next++)
          results[k] = answer_line(chunk[k].first, chunk[k].second, source, o);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_lock);
        if (!error) error = std::current_exception();
        next = chunk.size();
      }
    };
    const std::size_t t = std::min(threads, std::max<std::size_t>(chunk.size(), 1));
    std::vector<std::thread> pool;
    for (std::size_t i = 1; i < t; ++i) pool.emplace_back(work);
    work();
    for (std::thread& th : pool) th.join();
    if (error) std::rethrow_exception(error);
    for (const Result& r : results) {
      all << r.text << '\n';
      code = std::max(code, r.code);
    }
    if (args.output.empty() || args.output == "-") {  // stream to stdout chunk by chunk
      std::cout << all.str() << std::flush;
      all.str("");
    }
  }
  if (!args.output.empty() && args.output != "-") write_output(args.output, all.str());
  return code;
}

}  // namespace

Command add_batch_command(CLI::App& parent) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* app = parent.add_subcommand(
      "batch",
      "Answer a stream of questions, one JSON object per line (a scene, or {\"question\": "
      "\"analyze|form_closure|force_closure|quality|resists|grasp|assembly\", ...}), with one "
      "JSON report per line, in order; lines are answered in parallel.");
  app->add_option("FILE", args->file, "JSON lines (-, the default: the standard input)");
  app->add_option("-o,--output", args->output, "Write the reports to OUT (-: stdout)")
      ->option_text("OUT");
  app->add_option("--threads", args->threads, "Worker threads (0, the default: one per core)")
      ->check(CLI::Range(std::size_t(0), std::size_t(1024)));
  add_max_pieces_option(app, args->max_pieces,
                        "Largest number of partial pieces of one line's \"any\" contacts");
  return {app, [args] { return run_batch(*args); }};
}

}  // namespace polycone::cli
