#pragma once
// Certified membership in a finitely generated cone, by the verified float LP
// (verified.hpp): the float phase 1 guesses which generators express v, and an exact solve
// of that square system proves it. Used to drop redundant rows before a conversion and to
// detect the cone {0} at LP cost (cone/preprocess). Only a "yes" is ever used: it is exact.
#include <cstddef>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::lp {
namespace detail {
struct FloatBasis;
}

class ConeMembership {
 public:
  /// The cone of `generators` plus the linear span of `lines`, all of length dim. `task`
  /// names the work in the time limit's message ("the conversion ran past the time limit").
  ConeMembership(std::size_t dim, const Matrix& generators, const Matrix& lines,
                 const char* task = "the linear program");

  /// Leaves generator i out of later questions (or puts it back).
  void set_active(std::size_t i, bool active) { active_[i] = active; }
  bool active(std::size_t i) const { return active_[i]; }

  /// True only when v is proved to be a nonnegative combination of the active generators
  /// plus a combination of the lines (exactly). False proves nothing. With `spans`, also
  /// whether the proof used dim independent generators and lines (then they span R^dim).
  bool certify_member(const Vector& v, bool* spans = nullptr) const;

  /// The float answer alone (no proof): for cheap estimates, never for an answer.
  bool looks_member(const Vector& v) const;

  std::size_t dim() const { return dim_; }
  /// The generators in doubles, row-major, each scaled to max-abs 1 (what the float phase
  /// reads), and the number of lines: for float screens that decide whether an LP is worth
  /// asking (cone/preprocess.cpp).
  const std::vector<double>& scaled_generators() const { return gen_; }
  std::size_t line_count() const { return lines_.size(); }

 private:
  detail::FloatBasis float_basis(const Vector& v, std::vector<std::size_t>& source) const;

  std::size_t dim_;
  const char* task_;
  const Matrix& generators_;
  const Matrix& lines_;
  std::vector<double> gen_, line_;  // scaled to max-abs 1, row-major
  std::vector<bool> active_;
};

}  // namespace polycone::lp
