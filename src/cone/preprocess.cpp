#include "preprocess.hpp"

#include "polycone/linalg/elimination.hpp"
#include "polycone/lp/cone_membership.hpp"

namespace polycone::detail {

// the time limit's message: these LPs are part of the conversion
constexpr const char* kTask = "the conversion";

bool certified_zero_cone(const RowsRef& f) {
  const std::size_t d = f.dim;
  if (d == 0) return true;
  if (f.inequalities.empty()) return false;  // then the cone is a linear space: the DD is quick
  Vector target(d, Integer(0));
  for (const auto& a : f.inequalities)
    for (std::size_t j = 0; j < d; ++j) target[j] -= a[j];
  lp::ConeMembership cone(d, f.inequalities, f.equalities, kTask);
  bool spans = false;
  if (!cone.certify_member(target, &spans)) return false;
  if (spans) return true;
  Matrix all = f.inequalities;
  all.insert(all.end(), f.equalities.begin(), f.equalities.end());
  return rank(std::move(all), d) == d;
}

std::vector<std::size_t> irredundant_inequalities(const RowsRef& f) {
  lp::ConeMembership cone(f.dim, f.inequalities, f.equalities, kTask);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < f.inequalities.size(); ++i) {
    cone.set_active(i, false);
    if (!cone.certify_member(f.inequalities[i])) {
      cone.set_active(i, true);
      kept.push_back(i);
    }
  }
  return kept;
}

bool zero_test_pays(const RowsRef& f) { return f.inequalities.size() > 2 * f.dim + 2; }

// Many rows against the dimension, and a sample of 16 rows, evenly spaced, of which at
// least 4 look redundant to the float LP (an estimate only: what is dropped is proved).
// On cones whose rows are all facets (cyclic_d6_n020: 800 rows in R^7) the sample costs
// about 1% of the conversion, where testing every row would cost 30%.
bool redundancy_removal_pays(const RowsRef& f) {
  const std::size_t m = f.inequalities.size();
  if (f.dim < 5 || m <= 4 * f.dim) return false;
  constexpr std::size_t kSample = 16, kEnough = 4;
  lp::ConeMembership cone(f.dim, f.inequalities, f.equalities, kTask);
  std::size_t redundant = 0;
  for (std::size_t k = 0; k < kSample; ++k) {
    const std::size_t i = k * m / kSample;
    cone.set_active(i, false);
    redundant += cone.looks_member(f.inequalities[i]);
    cone.set_active(i, true);
  }
  return redundant >= kEnough;
}

}  // namespace polycone::detail
