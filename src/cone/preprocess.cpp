#include "preprocess.hpp"

#include "polycone/linalg/elimination.hpp"

namespace polycone::detail {
namespace {

// the time limit's message: these LPs are part of the conversion
constexpr const char* kTask = "the conversion";

bool certified_zero_cone(const RowsRef& f, const lp::ConeMembership& cone) {
  const std::size_t d = f.dim;
  if (d == 0) return true;
  Vector target(d, Integer(0));
  for (const auto& a : f.inequalities)
    for (std::size_t j = 0; j < d; ++j) target[j] -= a[j];
  bool spans = false;
  if (!cone.certify_member(target, &spans)) return false;
  if (spans) return true;
  Matrix all = f.inequalities;
  all.insert(all.end(), f.equalities.begin(), f.equalities.end());
  return rank(std::move(all), d) == d;
}

// A sample of 16 rows, evenly spaced, of which at least 4 look redundant (an estimate
// only: what is dropped is proved). On cones whose rows are all facets (cyclic_d6_n020:
// 800 rows in R^7) the sample costs about 1% of the conversion, where testing every row
// would cost 30%.
bool sample_looks_redundant(const RowsRef& f, lp::ConeMembership& cone) {
  constexpr std::size_t kSample = 16, kEnough = 4;
  const std::size_t m = f.inequalities.size();
  std::size_t redundant = 0;
  for (std::size_t k = 0; k < kSample; ++k) {
    const std::size_t i = k * m / kSample;
    cone.set_active(i, false);
    redundant += cone.looks_member(f.inequalities[i]);
    cone.set_active(i, true);
  }
  return redundant >= kEnough;
}

std::vector<std::size_t> irredundant_inequalities(const RowsRef& f, lp::ConeMembership& cone) {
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

}  // namespace

Preprocessor::Preprocessor(const RowsRef& f) : f_(f) {}

lp::ConeMembership& Preprocessor::cone() {
  if (!cone_) cone_.emplace(f_.dim, f_.inequalities, f_.equalities, kTask);
  return *cone_;
}

bool Preprocessor::zero() {
  // (no inequality: the cone is a linear space, which the double description finds quickly)
  return f_.inequalities.size() > 2 * f_.dim + 2 && certified_zero_cone(f_, cone());
}

bool Preprocessor::removal_pays() {
  return f_.dim >= 5 && f_.inequalities.size() > 4 * f_.dim && sample_looks_redundant(f_, cone());
}

std::vector<std::size_t> Preprocessor::irredundant() {
  return irredundant_inequalities(f_, cone());
}

}  // namespace polycone::detail
