#include "polycone/cone/forms.hpp"

#include <string>

#include "polycone/errors.hpp"

namespace polycone {
namespace {

void check_rows(const Matrix& rows, std::size_t dim, const char* what) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != dim)
      throw InputError(std::string(what) + "[" + std::to_string(i) + "]: expected " +
                       std::to_string(dim) + " numbers, got " + std::to_string(rows[i].size()));
  }
}

}  // namespace

void validate(const FaceForm& f) {
  check_rows(f.inequalities, f.dim, "face form: inequalities");
  check_rows(f.equalities, f.dim, "face form: equalities");
}

void validate(const SpanForm& s) {
  check_rows(s.rays, s.dim, "span form: rays");
  check_rows(s.lines, s.dim, "span form: lines");
}

}  // namespace polycone
