#pragma once
// batch's questions (docs/FORMATS.md section 11): one JSON object per line, answered by one
// JSON report per line, so that Python, shell and MPI drivers can send millions of
// questions to one process. `polycone batch` reads the lines and calls answer_batch_line;
// Python calls the same.
//
// A line is a scene (it has "polycone"), answered as `analyze --json` would; or a question
// {"question": Q, "scene": {...}, ...} with Q one of "analyze", "form_closure",
// "force_closure", "quality", "resists" (with "wrench": [...]), "grasp" (with "fingers"
// and "best" or "all"; the scene a synthesis scene), "fixture" (with "lattice" and optionally
// "locator_radius"; the scene a fixture scene), "assembly" (with "assembly": {...}). Each
// line is parsed once, by polycone's own JSON reader (numbers stay exact).
//
// The option values a question shares with the CLI's options (and Python's arguments) are
// checked here, once: the same ranges, the same messages.
#include <cstddef>
#include <string>
#include <string_view>

#include "polycone/analysis/analyze.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::io {

/// `--fingers` / "fingers": 1 to this.
inline constexpr std::size_t kMaxFingers = 64;
/// `--best` / "best": 1 to this.
inline constexpr std::size_t kMaxBest = std::size_t(1) << 30;

/// A length (a fixture's lattice pitch, its locators' radius) given as text: an integer,
/// p/q or a decimal, > 0 (>= 0 when zero_ok). `name` is the option or key in messages.
/// @throws InputError "NAME: expected a number (such as 1, 0.5 or 1/4), got \"TEXT\"",
///   "NAME: must be > 0, got TEXT".
Rational length_value(const std::string& text, const std::string& name, bool zero_ok);

/// The report answering one question (a line's text), as JSON on one line. `where` names
/// the line in messages ("questions.jsonl:12").
/// @throws InputError "WHERE: ..." for a line that is not a question or a bad document;
///   LimitError past a limit of `options` or the time limit.
std::string answer_question(std::string_view line, const std::string& where,
                            const AnalysisOptions& options = {});

/// One line of a batch answered: {"line": L, ...the report...}, or for a line that fails
/// {"line": L, "error": "...", "exit": 2 (bad input) or 3 (a limit)}. `source` names the
/// input in messages. The time limit and a stop request end the whole batch instead.
struct BatchLine {
  std::string text;  ///< one line of JSON, no newline
  int exit = 0;      ///< 0, 2 or 3, as in the text
};
/// A failing line's message spells option keys by `spelling` (errors.hpp: the CLI passes
/// its flags, `--max-pieces`).
/// @throws Interrupted, and LimitError when the time limit has passed.
BatchLine answer_batch_line(std::size_t line, std::string_view text, const std::string& source,
                            const AnalysisOptions& options = {},
                            const OptionSpelling& spelling = cpp_spelling);

}  // namespace polycone::io
