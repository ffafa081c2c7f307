#pragma once
// cddlib's .ine / .ext file formats (CONVENTIONS.md 3), read and written as cddlib does.
//
//   [name line] [comments "*..."] [linearity k i1 .. ik]
//   H-representation | V-representation
//   begin
//    m n integer|rational|real
//    row_1 ... row_m        (n numbers each)
//   end
//   [options: linearity, maximize/minimize, ...; comment lines start with "*"]
//
// H row `b -a_1 .. -a_d` means b - a.x >= 0; V row `0 u` is a ray, `1 v` a point.
// Numbers are read exactly: "real" numbers are exact decimals ("0.1" is 1/10).
//
// Every option keyword of cddlib's, cdd+'s and lrs's formats is honoured exactly or refused
// with a ParseError naming it and its line (docs/FORMATS.md 4 lists them all): `linearity`
// (and cddlib's `equality`, `partial_enum`), `hull`, lrs's `nonnegative` (its rows x_i >= 0
// are added to the matrix), `maximize`/`minimize` (kept as the matrix's objective, for
// solve_cdd_lp); options that only change verbosity, row order or floating-point settings are
// accepted. Before "begin", lines that are no option are the name and comments; after "end",
// a word that is no option is refused, so that a misspelt option is never dropped.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::io {

enum class Representation { H, V };
enum class NumberType { integer, rational, real };

/// A linear program's objective, from `maximize c_0 c_1 .. c_d` or `minimize ...` after
/// "end": the function c_0 + c_1 x_1 + .. + c_d x_d over the H-representation's polyhedron.
enum class CddObjective { none, maximize, minimize };

struct CddMatrix {
  Representation representation = Representation::H;
  NumberType number_type = NumberType::rational;
  std::size_t cols = 0;                     ///< n: 1 + the dimension d
  std::vector<std::vector<Rational>> rows;  ///< m rows of n numbers
  std::vector<std::size_t> linearity;       ///< 0-based row indices, sorted, no duplicates
  CddObjective objective = CddObjective::none;
  std::vector<Rational> objective_row;  ///< n numbers when objective is not none
  std::size_t objective_line = 0;       ///< the line of `maximize`/`minimize`, for messages
};

struct CddReadOptions {
  /// Accept `maximize`/`minimize` (and lrs's `lponly`): only a caller that solves the LP
  /// (`polycone convert`, solve_cdd_lp) sets this; every other reader refuses them, so that
  /// no caller drops an objective unseen.
  bool allow_objective = false;
};

/// Reads a cdd file from a stream. `source` names it in error messages.
/// @throws ParseError "source:line: fault" on any malformed input: empty or binary
///   file, missing "begin"/"end", a bad size line, a row of the wrong length, fewer or more
///   rows than announced, a non-number, NaN or inf, a linearity index out of range, and on
///   any option polycone does not honour (docs/FORMATS.md 4).
CddMatrix read_cdd(std::istream& in, const std::string& source, const CddReadOptions& options = {});
/// Reads a cdd file from disk. @throws ParseError also when the file cannot be opened.
CddMatrix read_cdd_file(const std::string& path, const CddReadOptions& options = {});

/// Writes in cdd format. Integers are printed as integers, fractions as p/q; a
/// NumberType::real matrix is printed in decimal with up to 17 significant digits where
/// that decimal is the number exactly, and exactly (p/q) otherwise: what is written reads
/// back as the same matrix.
void write_cdd(std::ostream& out, const CddMatrix& m);
std::string to_cdd_string(const CddMatrix& m);

}  // namespace polycone::io
