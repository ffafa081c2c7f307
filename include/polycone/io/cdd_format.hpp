#pragma once
// cddlib's .ine / .ext file formats (CONVENTIONS.md 3), read and written as cddlib does.
//
//   [name line] [comments "*..."] [linearity k i1 .. ik]
//   H-representation | V-representation
//   begin
//    m n integer|rational|real
//    row_1 ... row_m        (n numbers each)
//   end
//   [options such as "linearity" may also follow "end"; other trailing lines are ignored]
//
// H row `b -a_1 .. -a_d` means b - a.x >= 0; V row `0 u` is a ray, `1 v` a point.
// Numbers are read exactly: "real" numbers are exact decimals ("0.1" is 1/10).
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone {

enum class Representation { H, V };
enum class NumberType { integer, rational, real };

struct CddMatrix {
  Representation representation = Representation::H;
  NumberType number_type = NumberType::rational;
  std::size_t cols = 0;                     ///< n: 1 + the dimension d
  std::vector<std::vector<Rational>> rows;  ///< m rows of n numbers
  std::vector<std::size_t> linearity;       ///< 0-based row indices, sorted, no duplicates
};

/// Reads a cdd file from a stream. `source` names it in error messages.
/// @throws ParseError "source:line: fault" on any malformed input: empty or binary
///   file, missing "begin"/"end", a bad size line, a row of the wrong length, fewer or more
///   rows than announced, a non-number, NaN or inf, a linearity index out of range.
CddMatrix read_cdd(std::istream& in, const std::string& source);
/// Reads a cdd file from disk. @throws ParseError also when the file cannot be opened.
CddMatrix read_cdd_file(const std::string& path);

/// Writes in cdd format. Integers are printed as integers, fractions as p/q; a
/// NumberType::real matrix is printed in decimal with up to 17 significant digits where
/// that decimal is the number exactly, and exactly (p/q) otherwise: what is written reads
/// back as the same matrix.
void write_cdd(std::ostream& out, const CddMatrix& m);
std::string to_cdd_string(const CddMatrix& m);

}  // namespace polycone
