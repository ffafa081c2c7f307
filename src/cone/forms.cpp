#include "polycone/cone/forms.hpp"

#include <string>

#include "polycone/core/errors.hpp"

namespace polycone {

void validate_rows(const Matrix& rows, std::size_t dim, const char* what) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != dim)
      throw InputError(std::string(what) + "[" + std::to_string(i) + "]: expected " +
                       std::to_string(dim) + " numbers, got " + std::to_string(rows[i].size()));
  }
}

void validate(const FaceForm& f) {
  validate_rows(f.inequalities, f.dim, "face form: inequalities");
  validate_rows(f.equalities, f.dim, "face form: equalities");
}

void validate(const SpanForm& s) {
  validate_rows(s.rays, s.dim, "span form: rays");
  validate_rows(s.lines, s.dim, "span form: lines");
}

}  // namespace polycone
