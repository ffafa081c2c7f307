// Reader and writer of cddlib's .ine / .ext files.
//
// cddlib reads whitespace-separated tokens, so a row may span lines; this reader does the
// same, but reports every fault at the line of the token that revealed it. When the rows
// are laid out one per line (as cddlib and every tool write them), a row of the wrong
// length is blamed on its own line rather than on the "end" that arrived too early.
//
// Limits, so that a hostile size line cannot make us allocate gigabytes: at most
// kMaxCols columns and kMaxEntries numbers; each number within parse_rational's limits
// (kMaxDecimalExponent, kMaxNumberDigits). Memory is otherwise proportional to the file's size.
#include "polycone/io/cdd_file.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "json_value.hpp"
#include "polycone/core/errors.hpp"
#include "scene_reader.hpp"

namespace polycone::io {
namespace {

constexpr std::size_t kMaxCols = 100'000;
constexpr std::uint64_t kMaxEntries = 100'000'000;
// Rows reserved up front; the rest grow with the file, whatever the size line claims.
constexpr std::size_t kMaxReservedRows = 4096;
// Longer tokens are shortened in messages.
constexpr std::size_t kMaxQuotedChars = 40;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Offset of the first byte that cannot be in a text file (NUL, a control character other
// than whitespace, or a byte that is not part of valid UTF-8), or npos. UTF-8 is allowed
// because names and comments may hold any language.
std::size_t first_non_text_byte(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = byte(i);
    if (c < 0x80) {
      if ((c < 0x20 && !(c >= 0x09 && c <= 0x0D)) || c == 0x7F) return i;
      ++i;
      continue;
    }
    std::size_t bad = 0;  // (the writer's U+FFFD count; a text file refuses the byte)
    const std::size_t n = detail::utf8_sequence(text, i, bad);  // the one UTF-8 decoder
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::size_t line_of_offset(std::string_view text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
}

// 'token' quoted for a message, shortened when long.
std::string quoted(std::string_view token) {
  std::string shown(token.substr(0, kMaxQuotedChars));
  if (token.size() > kMaxQuotedChars) shown += "...";
  return "'" + shown + "'";
}

// A nonnegative decimal integer of digits only; saturates at UINT64_MAX so that a huge
// count reads as "too large" rather than as garbage.
bool parse_count(std::string_view text, std::uint64_t& out) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (text.empty()) return false;
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    value = value > (kMax - digit) / 10 ? kMax : value * 10 + digit;
  }
  out = value;
  return true;
}

struct Token {
  std::string_view text;
  std::size_t line = 0;
};

// Whitespace-separated tokens of the file, with their 1-based line numbers.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}

  // The next token, crossing lines; nullopt at the end of the file.
  std::optional<Token> next() { return scan(/*cross_lines=*/true); }
  // The next token on the current line; nullopt at the end of the line.
  std::optional<Token> next_in_line() { return scan(/*cross_lines=*/false); }
  // Moves past the end of the current line.
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  // The line of the last token returned (1 before any), for faults found at the end.
  std::size_t last_line() const { return last_line_; }

 private:
  std::optional<Token> scan(bool cross_lines) {
    while (pos_ < text_.size() && (is_blank(text_[pos_]) || text_[pos_] == '\n')) {
      if (text_[pos_] == '\n') {
        if (!cross_lines) return std::nullopt;
        ++line_;
      }
      ++pos_;
    }
    if (pos_ == text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_blank(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    last_line_ = line_;
    return Token{text_.substr(start, pos_ - start), line_};
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t last_line_ = 1;
};

// A "linearity k i1 .. ik" line; checked against m once the size line is read.
struct LinearityLine {
  std::size_t line = 0;
  std::vector<std::uint64_t> indices;  // 1-based, as in the file
};

// How many numbers of the matrix sit on each line, to blame a short or long row on its
// own line when the file has one row per line.
struct LineCount {
  std::size_t line = 0;
  std::size_t count = 0;
};

// Options of cddlib's, cdd+'s and lrs's formats that polycone does not honour itself
// (docs/FORMATS.md 4 has the whole table). `accepted` ones only change verbosity, the order
// of the work or floating-point settings, never the answer; their arguments, on their
// line, are skipped. The others are refused, with the reason.
struct KnownOption {
  std::string_view word;
  bool accepted;
  const char* reason;  // why it is refused; empty for accepted ones
};

constexpr const char* kNoIncidence =
    "polycone writes the other representation only, without incidence or adjacency lists";
constexpr const char* kPartial =
    "it stops lrs's reverse search early, and the answer would be partial; polycone computes "
    "the whole answer (\x02max_rays\x03 bounds it)";  // option_key("max_rays"), errors.hpp
constexpr const char* kNoProjection =
    "for a cone, `polycone project FILE --coords ...` projects it";
constexpr const char* kOutput = "polycone writes the other representation only";

constexpr KnownOption kKnownOptions[] = {
    // verbosity, logs and checkpoints
    {"debug", true, ""},
    {"verbose", true, ""},
    {"dynout_off", true, ""},
    {"stdout_off", true, ""},
    {"logfile_on", true, ""},
    {"logfile_off", true, ""},
    {"show_tableau", true, ""},
    {"checkpoint", true, ""},
    // the order of the work: the same answer
    {"lexmin", true, ""},
    {"lexmax", true, ""},
    {"minindex", true, ""},
    {"maxindex", true, ""},
    {"mincutoff", true, ""},
    {"maxcutoff", true, ""},
    {"mixcutoff", true, ""},
    {"random", true, ""},
    {"lineshell", true, ""},
    {"initbasis_at_bottom", true, ""},
    {"nondegenerate", true, ""},
    {"startingcobasis", true, ""},
    {"cache", true, ""},
    {"seed", true, ""},
    {"dual_simplex", true, ""},
    {"criss-cross", true, ""},
    {"CMIalgorithm", true, ""},
    {"signpivot", true, ""},
    // arithmetic settings: polycone is exact
    {"digits", true, ""},
    {"zero_tolerance", true, ""},
    {"round_output_off", true, ""},
    {"output_digits", true, ""},
    // refused: other outputs
    {"incidence", false, kNoIncidence},
    {"#incidence", false, kNoIncidence},
    {"input_incidence", false, kNoIncidence},
    {"adjacency", false, kNoIncidence},
    {"#adjacency", false, kNoIncidence},
    {"input_adjacency", false, kNoIncidence},
    {"postanalysis", false, kNoIncidence},
    {"printcobasis", false, kOutput},
    {"printslack", false, kOutput},
    {"allbases", false, kOutput},
    {"geometric", false, kOutput},
    {"countonly", false, kOutput},
    {"integervertices", false, kOutput},
    {"condensed_listing", false, kOutput},
    {"verify_input", false, kOutput},
    {"volume", false, "polycone computes no volumes"},
    {"triangulation", false, "polycone computes no triangulations"},
    {"voronoi", false, "polycone computes no Voronoi diagrams"},
    {"Voronoi", false, "polycone computes no Voronoi diagrams"},
    {"find_interior", false, "for a cone, `polycone info FILE` gives an interior point"},
    {"facet_listing", false, kOutput},
    {"facet_listing_external", false, kOutput},
    {"vertex_listing", false, kOutput},
    {"vertex_listing_external", false, kOutput},
    {"tope_listing", false, kOutput},
    {"row_decomposition", false, kOutput},
    {"solve_rowsubproblem", false, kOutput},
    {"manual_pivot", false, "it asks for pivots interactively"},
    {"algebraic", false, "cdd+ dropped it in version 0.51"},
    // refused: partial answers
    {"maxdepth", false, kPartial},
    {"mindepth", false, kPartial},
    {"maxoutput", false, kPartial},
    {"maxcobases", false, kPartial},
    {"truncate", false, kPartial},
    {"bound", false, kPartial},
    {"estimates", false, kPartial},
    {"subtreesize", false, kPartial},
    {"restart", false, kPartial},
    // refused: other problems
    {"dualperturb", false, "it perturbs the objective function"},
    {"strict_inequality", false, "polycone reads closed inequalities and equalities only"},
    {"redund", false, "`polycone convert` twice gives the minimal representation"},
    {"redund_list", false, "`polycone convert` twice gives the minimal representation"},
    {"noredundcheck", false, "`polycone convert` twice gives the minimal representation"},
    {"project", false, kNoProjection},
    {"eliminate", false, kNoProjection},
    {"extract", false, kNoProjection},
    {"preprojection", false, kNoProjection},
};

const KnownOption* known_option(std::string_view word) {
  for (const KnownOption& option : kKnownOptions) {
    if (option.word == word) return &option;
  }
  return nullptr;
}

bool is_linearity_word(std::string_view word) {
  // cddlib's synonyms (cdd+ spells the last one out)
  return word == "linearity" || word == "equality" || word == "partial_enum" ||
         word == "partial_enumeration";
}

bool is_lponly_word(std::string_view word) {
  return word == "lponly" || word == "lponly_d" || word == "lponly_r" || word == "lponly_rd" ||
         word == "lponly_b";
}

std::string option_name(std::string_view word) { return "option `" + std::string(word) + "`"; }

class Reader {
 public:
  Reader(std::string_view text, const std::string& source, const CddReadOptions& options)
      : cursor_(text), source_(source), options_(options) {}

  CddMatrix read() {
    read_header();
    read_size();
    read_rows();
    read_end();
    read_trailer();
    apply_linearity();
    apply_options();
    return std::move(matrix_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& fault) const {
    throw ParseError(source_, line, fault);
  }

  // Everything before "begin": name, comments, representation and linearity lines.
  void read_header() {
    std::optional<std::string_view> representation;
    std::size_t first_end_line = 0;  // an "end" before any "begin" shows where it was missed
    while (true) {
      const std::optional<Token> first = cursor_.next();
      if (!first && first_end_line != 0) {
        fail(first_end_line,
             "missing 'begin' before this 'end' (expected 'begin', a line "
             "'m n number-type', the rows and 'end')");
      }
      if (!first) {
        fail(cursor_.last_line(),
             "missing 'begin': the file ends before the matrix "
             "(expected 'begin', a line 'm n number-type', the rows and 'end')");
      }
      const std::string_view word = first->text;
      if (word == "begin") return;
      if (word == "end" && first_end_line == 0) first_end_line = first->line;
      if (word == "H-representation" || word == "V-representation") {
        if (representation && *representation != word) {
          fail(first->line, "conflicting representations: " + quoted(word) + " after " +
                                quoted(*representation));
        }
        representation = word;
        declared_line_ = first->line;
        matrix_.representation = word == "H-representation" ? Representation::H : Representation::V;
        continue;  // lrs reads words, not lines: a keyword may follow on the same line
      } else if (is_linearity_word(word)) {
        read_linearity(first->line);
        continue;
      } else if (word == "nonnegative") {
        if (nonnegative_line_ == 0) nonnegative_line_ = first->line;
        continue;
      } else if (word == "hull") {
        if (hull_line_ == 0) hull_line_ = first->line;
        continue;
      } else if (word[0] != '*' && belongs_after_end(word)) {
        fail(first->line, option_name(word) +
                              " is not supported before 'begin' (cddlib and lrs read it only "
                              "after 'end', and skip it here; move it after 'end')");
      }
      // A name line, a comment ("*..."), or an option that changes no answer.
      cursor_.skip_line();
    }
  }

  // An option that cddlib and lrs read only after "end" and that changes the answer there.
  static bool belongs_after_end(std::string_view word) {
    if (word == "maximize" || word == "minimize" || is_lponly_word(word)) return true;
    const KnownOption* option = known_option(word);
    return option != nullptr && !option->accepted;
  }

  // The rest of a "linearity k i1 .. ik" line.
  void read_linearity(std::size_t line) {
    const char* const usage = "expected 'linearity k i1 .. ik' with k row numbers";
    LinearityLine parsed{line, {}};
    const std::optional<Token> count_token = cursor_.next_in_line();
    std::uint64_t count = 0;
    if (!count_token || !parse_count(count_token->text, count)) {
      fail(line, std::string(usage) +
                     (count_token ? ", found " + quoted(count_token->text) : std::string()));
    }
    while (const std::optional<Token> token = cursor_.next_in_line()) {
      std::uint64_t index = 0;
      if (!parse_count(token->text, index)) {
        fail(line, "linearity: " + quoted(token->text) + " is not a row number; " + usage);
      }
      parsed.indices.push_back(index);
    }
    if (parsed.indices.size() != count) {
      fail(line, "linearity announces " + std::string(count_token->text) +
                     " row numbers but lists " + std::to_string(parsed.indices.size()));
    }
    linearity_lines_.push_back(std::move(parsed));
  }

  // "m n number-type" after "begin".
  void read_size() {
    const char* const usage = "expected 'm n number-type' after begin";
    const auto next_or_fail = [&]() {
      const std::optional<Token> token = cursor_.next();
      if (!token) fail(cursor_.last_line(), std::string(usage) + ", found the end of the file");
      return *token;
    };
    std::uint64_t m = 0, n = 0;
    const Token m_token = next_or_fail();
    if (!parse_count(m_token.text, m)) {
      fail(m_token.line, std::string(usage) + ", found " + quoted(m_token.text) +
                             " where the number of rows m belongs");
    }
    const Token n_token = next_or_fail();
    if (!parse_count(n_token.text, n)) {
      fail(n_token.line, std::string(usage) + ", found " + quoted(n_token.text) +
                             " where the number of columns n belongs");
    }
    if (n == 0) fail(n_token.line, std::string(usage) + ": n must be at least 1");
    if (n > kMaxCols || (m != 0 && n > kMaxEntries / m)) {
      fail(n_token.line,
           "matrix size " + std::string(m_token.text) + " x " + std::string(n_token.text) +
               " is too large: this reader accepts at most " + std::to_string(kMaxCols) +
               " columns and " + std::to_string(kMaxEntries) + " numbers");
    }
    const Token type_token = next_or_fail();
    if (type_token.text == "integer") {
      matrix_.number_type = NumberType::integer;
    } else if (type_token.text == "rational") {
      matrix_.number_type = NumberType::rational;
    } else if (type_token.text == "real") {
      matrix_.number_type = NumberType::real;
    } else {
      Rational ignored;
      if (parse_rational_status(type_token.text, ignored) == NumberStatus::ok) {
        fail(type_token.line, std::string(usage) + ", found the number " + quoted(type_token.text) +
                                  " where the number type belongs");
      }
      fail(type_token.line, "unknown number type " + quoted(type_token.text) +
                                ": expected integer, rational or real");
    }
    rows_ = static_cast<std::size_t>(m);
    matrix_.cols = static_cast<std::size_t>(n);
    matrix_.rows.reserve(std::min(rows_, kMaxReservedRows));
  }

  void read_rows() {
    const std::size_t n = matrix_.cols;
    for (std::size_t r = 0; r < rows_; ++r) {
      std::vector<Rational> row;
      row.reserve(n);
      for (std::size_t c = 0; c < n; ++c) {
        const std::optional<Token> token = cursor_.next();
        if (!token) fail_short_at_eof(r, c);
        if (token->text == "end") fail_short_at_end(*token, r, c);
        if (c == 0) row_start_line_ = token->line;
        count_on_line(token->line);
        row.push_back(parse_entry(*token, r, c));
      }
      matrix_.rows.push_back(std::move(row));
    }
  }

  void read_end() {
    const std::optional<Token> token = cursor_.next();
    if (!token) {
      fail(cursor_.last_line(),
           "missing 'end' after the " + std::to_string(rows_) + " rows announced");
    }
    // What follows "end" on its line is read as options, as cddlib does (never dropped).
    if (token->text == "end") return;
    count_on_line(token->line);
    if (const LineCount* misfit = misfit_row(rows_)) fail_row_length(*misfit);
    fail(token->line, "more than " + std::to_string(rows_) + " rows: expected 'end', found " +
                          quoted(token->text));
  }

  // After "end": one option a line, honoured or refused; comment lines start with '*'.
  void read_trailer() {
    while (const std::optional<Token> first = cursor_.next()) {
      const std::string_view word = first->text;
      const std::size_t line = first->line;
      if (word[0] == '*') {
        cursor_.skip_line();
      } else if (is_linearity_word(word)) {
        read_linearity(line);
      } else if (word == "maximize" || word == "minimize") {
        read_objective(word, line);
      } else if (is_lponly_word(word)) {
        if (lponly_line_ == 0) lponly_line_ = line;
        cursor_.skip_line();
      } else if (word == "hull") {
        if (hull_line_ == 0) hull_line_ = line;
        cursor_.skip_line();
      } else if (const KnownOption* option = known_option(word)) {
        if (!option->accepted)
          fail(line, option_name(word) + " is not supported (" + option->reason + ")");
        cursor_.skip_line();
      } else {
        fail_unknown_trailer(word, line);
      }
    }
  }

  [[noreturn]] void fail_unknown_trailer(std::string_view word, std::size_t line) const {
    if (word == "nonnegative") {
      fail(line, option_name(word) +
                     " is not supported after 'end' (lrs reads it only before 'begin', and "
                     "skips it here; move it before 'begin')");
    }
    if (word == "H-representation" || word == "V-representation") {
      fail(line, quoted(word) + " after 'end': it belongs before 'begin'");
    }
    if (word == "begin" || word == "end") {
      fail(line, quoted(word) + " after 'end': a cdd file holds one matrix");
    }
    Rational ignored;
    if (parse_rational_status(word, ignored) == NumberStatus::ok) {
      fail(line, "a number after 'end': the matrix ended with its " + std::to_string(rows_) +
                     " rows announced (options and their arguments follow it)");
    }
    fail(line, "unknown option " + quoted(word) +
                   " after 'end' (cddlib and lrs skip words they do not know; polycone refuses "
                   "them, so that a misspelt option is not dropped; comment lines start with '*')");
  }

  // "maximize c_0 c_1 .. c_d" (or minimize): n numbers, which may continue on the next
  // lines as cddlib reads them; nothing else may follow them on their last line.
  void read_objective(std::string_view word, std::size_t line) {
    if (matrix_.objective != CddObjective::none) {
      fail(line, "a second objective: line " + std::to_string(matrix_.objective_line) +
                     " already gives one");
    }
    const std::size_t n = matrix_.cols;
    const std::string usage = option_name(word) + " needs the " + std::to_string(n) +
                              " numbers c_0 .. c_" + std::to_string(n - 1) +
                              " of the function c_0 + c_1 x_1 + ..";
    std::vector<Rational> row;
    row.reserve(n);
    for (std::size_t c = 0; c < n; ++c) {
      const std::optional<Token> token = cursor_.next();
      if (!token) fail(line, usage + ", found " + std::to_string(c));
      Rational value;
      const NumberStatus status = parse_rational_status(token->text, value);
      if (status != NumberStatus::ok) {
        fail(token->line, number_fault(status, token->text) + " (" + option_name(word) +
                              ", number " + std::to_string(c + 1) + " of " + std::to_string(n) +
                              ")");
      }
      row.push_back(std::move(value));
    }
    if (const std::optional<Token> extra = cursor_.next_in_line()) {
      fail(extra->line, usage + ", found more: " + quoted(extra->text));
    }
    matrix_.objective = word == "maximize" ? CddObjective::maximize : CddObjective::minimize;
    matrix_.objective_row = std::move(row);
    matrix_.objective_line = line;
  }

  // hull, nonnegative, lponly and the objective, once the whole file is read.
  void apply_options() {
    if (hull_line_ != 0) {
      if (declared_line_ != 0 && matrix_.representation == Representation::H) {
        fail(hull_line_,
             "conflicting representations: option `hull` (a V-representation) "
             "and 'H-representation' at line " +
                 std::to_string(declared_line_));
      }
      matrix_.representation = Representation::V;
    }
    const bool v = matrix_.representation == Representation::V;
    if (nonnegative_line_ != 0) {
      if (v) {
        fail(nonnegative_line_,
             "option `nonnegative` is not supported for a V-representation (lrs adds x_i >= 0 "
             "to an H-representation only)");
      }
      if (!matrix_.linearity.empty()) {
        fail(nonnegative_line_,
             "option `nonnegative` is not supported with `linearity` (lrs refuses the pair; "
             "write the rows x_i >= 0 out)");
      }
      // lrs's meaning: x_i >= 0 for every variable, the rows `0 .. 1 .. 0`.
      for (std::size_t j = 1; j < matrix_.cols; ++j) {
        std::vector<Rational> row(matrix_.cols, Rational(0));
        row[j] = 1;
        matrix_.rows.push_back(std::move(row));
      }
    }
    if (lponly_line_ != 0 && matrix_.objective == CddObjective::none) {
      fail(lponly_line_, "option `lponly` needs `maximize` or `minimize`: there is no LP to solve");
    }
    if (matrix_.objective == CddObjective::none) return;
    const std::string word = matrix_.objective == CddObjective::maximize ? "maximize" : "minimize";
    if (v) {
      fail(matrix_.objective_line,
           option_name(word) +
               " is not supported for a V-representation (an LP is over an H-representation's "
               "polyhedron; lrs skips it here)");
    }
    if (!options_.allow_objective) {
      fail(matrix_.objective_line, option_name(word) +
                                       " is not supported here (the file is an LP: `polycone "
                                       "convert FILE` solves it)");
    }
  }

  void apply_linearity() {
    for (const LinearityLine& lin : linearity_lines_) {
      for (const std::uint64_t index : lin.indices) {
        if (index == 0 || index > rows_) {
          fail(lin.line, "linearity row " + std::to_string(index) + " is out of range: " +
                             (rows_ == 0 ? std::string("the matrix has no rows")
                                         : "rows are numbered 1.." + std::to_string(rows_)));
        }
        matrix_.linearity.push_back(static_cast<std::size_t>(index - 1));
      }
    }
    std::sort(matrix_.linearity.begin(), matrix_.linearity.end());
    matrix_.linearity.erase(std::unique(matrix_.linearity.begin(), matrix_.linearity.end()),
                            matrix_.linearity.end());
  }

  Rational parse_entry(const Token& token, std::size_t r, std::size_t c) const {
    const std::string where =
        " (row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1) + ")";
    Rational value;
    const NumberStatus status = parse_rational_status(token.text, value);
    if (status != NumberStatus::ok) fail(token.line, number_fault(status, token.text) + where);
    if (matrix_.number_type == NumberType::integer && value.get_den() != 1) {
      fail(token.line,
           quoted(token.text) + " is not an integer" + where + ", but the number type is integer");
    }
    return value;
  }

  void count_on_line(std::size_t line) {
    if (line_counts_.empty() || line_counts_.back().line != line) {
      line_counts_.push_back({line, 0});
    }
    ++line_counts_.back().count;
  }

  // When at least half of the lines hold exactly n numbers, the file has one row per line:
  // the first of its first `max_rows` lines with another count is the faulty row.
  const LineCount* misfit_row(std::size_t max_rows) const {
    const std::size_t n = matrix_.cols;
    const auto full =
        static_cast<std::size_t>(std::count_if(line_counts_.begin(), line_counts_.end(),
                                               [n](const LineCount& l) { return l.count == n; }));
    if (2 * full < line_counts_.size()) return nullptr;
    const std::size_t limit = std::min(max_rows, line_counts_.size());
    for (std::size_t i = 0; i < limit; ++i) {
      if (line_counts_[i].count != n) return &line_counts_[i];
    }
    return nullptr;
  }

  [[noreturn]] void fail_row_length(const LineCount& misfit, const std::string& prefix = "") const {
    const auto row = static_cast<std::size_t>(&misfit - line_counts_.data()) + 1;
    fail(misfit.line, prefix + "row " + std::to_string(row) + " has " +
                          std::to_string(misfit.count) + " numbers, expected " +
                          std::to_string(matrix_.cols));
  }

  // "end" arrived while row r still lacked numbers from column c on. Without a line layout
  // to go by, the short row is blamed on the line where it starts.
  [[noreturn]] void fail_short_at_end(const Token& end, std::size_t r, std::size_t c) const {
    if (const LineCount* misfit = misfit_row(rows_)) fail_row_length(*misfit);
    if (c == 0) {
      fail(end.line, "expected " + std::to_string(rows_) + " rows, found " + std::to_string(r) +
                         " before 'end'");
    }
    fail(row_start_line_, "row " + std::to_string(r + 1) + " has " + std::to_string(c) +
                              " numbers, expected " + std::to_string(matrix_.cols));
  }

  // The file ended while row r still lacked numbers from column c on.
  [[noreturn]] void fail_short_at_eof(std::size_t r, std::size_t c) const {
    if (const LineCount* misfit = misfit_row(rows_)) {
      fail_row_length(*misfit, misfit == &line_counts_.back() ? "truncated file: " : "");
    }
    if (c == 0) {
      fail(cursor_.last_line(), "truncated file: expected " + std::to_string(rows_) +
                                    " rows, found " + std::to_string(r));
    }
    fail(row_start_line_, "truncated file: row " + std::to_string(r + 1) + " has " +
                              std::to_string(c) + " numbers, expected " +
                              std::to_string(matrix_.cols));
  }

  Cursor cursor_;
  const std::string& source_;
  const CddReadOptions& options_;
  CddMatrix matrix_;
  std::size_t declared_line_ = 0;     // the line of H-/V-representation
  std::size_t hull_line_ = 0;         // the first `hull`
  std::size_t nonnegative_line_ = 0;  // the first `nonnegative`
  std::size_t lponly_line_ = 0;       // the first `lponly`
  std::size_t rows_ = 0;
  std::vector<LinearityLine> linearity_lines_;
  std::vector<LineCount> line_counts_;
  std::size_t row_start_line_ = 0;  // line of the first number of the row being read
};

CddMatrix read_cdd_text(std::string_view text, const std::string& source,
                        const CddReadOptions& options) {
  // A UTF-8 byte order mark, as some editors write, is not part of the first token.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::size_t bad = first_non_text_byte(text);
  if (bad != std::string_view::npos) {
    throw ParseError(source, line_of_offset(text, bad), "binary file: not a cdd text file");
  }
  if (std::all_of(text.begin(), text.end(), [](char c) { return is_blank(c) || c == '\n'; })) {
    throw ParseError(source, 0, "empty file: expected a cdd H- or V-representation");
  }
  return Reader(text, source, options).read();
}

// ---- writer ----

std::string exact_string(const Rational& x) {
  if (x.get_den() == 1) return x.get_num().get_str();
  Rational canonical = x;
  canonical.canonicalize();
  return canonical.get_str();
}

// The double nearest to x (ties to even). mpq_get_d truncates toward zero, which would
// write the decimal "0.1", read as 1/10, back as 0.09999999999999999.
double nearest_double(const Rational& x) {
  const double toward_zero = x.get_d();
  if (!std::isfinite(toward_zero)) return toward_zero;
  const double away = std::nextafter(toward_zero, sgn(x) >= 0 ? HUGE_VAL : -HUGE_VAL);
  if (!std::isfinite(away)) return toward_zero;
  const Rational error_toward = abs(x - Rational(toward_zero));
  const Rational error_away = abs(Rational(away) - x);
  if (error_away < error_toward) return away;
  if (error_away == error_toward && (std::bit_cast<std::uint64_t>(toward_zero) & 1) != 0) {
    return away;
  }
  return toward_zero;
}

// The shortest decimal that reads back as the same double, without the '+' of exponents
// (so that exact-decimal readers need not accept it), when that decimal is x exactly (the
// answers of --float, and the decimals of a file read as real: "0.1" is written "0.1").
// Any other value (a decimal of more digits than a double holds, 1/3, a value beyond a
// double's range or rounding to zero) is written exactly instead, so that writing never
// changes a number: what is written reads back the same (found by fuzz/fuzz_cdd_reader).
std::string real_string(const Rational& x) {
  const double d = nearest_double(x);
  if (!std::isfinite(d) || (d == 0 && sgn(x) != 0)) return exact_string(x);
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, d);
  std::string text(buffer, result.ptr);
  if (text == "-0") return "0";
  const std::size_t plus = text.find('+');
  if (plus != std::string::npos) text.erase(plus, 1);
  Rational back;
  if (!parse_rational(text, back) || back != x) return exact_string(x);
  return text;
}

// A rational built without canonicalize() may hold 4/2, which is still an integer.
bool is_integer(const Rational& x) {
  return x.get_den() == 1 || mpz_divisible_p(x.get_num_mpz_t(), x.get_den_mpz_t()) != 0;
}

const char* number_type_name(const CddMatrix& m) {
  if (m.number_type == NumberType::real) return "real";
  for (const std::vector<Rational>& row : m.rows) {
    if (!std::all_of(row.begin(), row.end(), is_integer)) return "rational";
  }
  return "integer";
}

void validate_for_writing(const CddMatrix& m) {
  if (m.cols == 0) throw InputError("write_cdd: a cdd matrix needs at least 1 column");
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    if (m.rows[i].size() != m.cols) {
      throw InputError("write_cdd: row " + std::to_string(i + 1) + " has " +
                       std::to_string(m.rows[i].size()) + " numbers, expected " +
                       std::to_string(m.cols));
    }
  }
  for (const std::size_t index : m.linearity) {
    if (index >= m.rows.size()) {
      throw InputError("write_cdd: linearity index " + std::to_string(index) +
                       " is out of range for " + std::to_string(m.rows.size()) + " rows");
    }
  }
  if (m.objective != CddObjective::none && m.objective_row.size() != m.cols) {
    throw InputError("write_cdd: the objective has " + std::to_string(m.objective_row.size()) +
                     " numbers, expected " + std::to_string(m.cols));
  }
}

}  // namespace

CddMatrix read_cdd(std::istream& in, const std::string& source, const CddReadOptions& options) {
  return read_cdd_text(detail::read_stream_text(in, source), source, options);
}

CddMatrix read_cdd_file(const std::string& path, const CddReadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ParseError(path, 0, "cannot read: is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw ParseError(path, 0, std::string("cannot open: ") + std::strerror(error));
  }
  return read_cdd(in, path, options);
}

void write_cdd(std::ostream& out, const CddMatrix& m) {
  validate_for_writing(m);
  out << (m.representation == Representation::H ? "H-representation\n" : "V-representation\n");
  if (!m.linearity.empty()) {
    std::vector<std::size_t> linearity = m.linearity;
    std::sort(linearity.begin(), linearity.end());
    linearity.erase(std::unique(linearity.begin(), linearity.end()), linearity.end());
    out << "linearity " << linearity.size();
    for (const std::size_t index : linearity) out << ' ' << index + 1;
    out << '\n';
  }
  out << "begin\n " << m.rows.size() << ' ' << m.cols << ' ' << number_type_name(m) << '\n';
  const bool real = m.number_type == NumberType::real;
  std::string line;
  for (const std::vector<Rational>& row : m.rows) {
    line.clear();
    for (const Rational& x : row) {
      line += ' ';
      line += real ? real_string(x) : exact_string(x);
    }
    line += '\n';
    out << line;
  }
  out << "end\n";
  if (m.objective != CddObjective::none) {
    out << (m.objective == CddObjective::maximize ? "maximize\n" : "minimize\n");
    line.clear();
    for (const Rational& x : m.objective_row) {
      line += ' ';
      line += real ? real_string(x) : exact_string(x);
    }
    out << line << '\n';
  }
}

std::string to_cdd_string(const CddMatrix& m) {
  std::ostringstream out;
  write_cdd(out, m);
  return out.str();
}

}  // namespace polycone::io
