#include "polycone/numeric/sqrt.hpp"

#include <cmath>
#include <cstdio>

#include "polycone/core/errors.hpp"

namespace polycone {

namespace {

// q = m * 100^e with m in [1, 100) (q > 0).
Rational split_hundreds(const Rational& q, long& e) {
  const long digits = static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 10)) -
                      static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 10));
  e = digits >= 0 ? digits / 2 : -((1 - digits) / 2);  // floor(digits / 2), within 1 of right
  auto power = [](long k) {                            // 100^|k| as a rational
    Integer p;
    mpz_ui_pow_ui(p.get_mpz_t(), 100, static_cast<unsigned long>(k < 0 ? -k : k));
    return Rational(p);
  };
  Rational m = e >= 0 ? Rational(q / power(e)) : Rational(q * power(e));
  while (m >= 100) m /= 100, ++e;
  while (m < 1) m *= 100, --e;
  return m;
}

Rational ten_to(long e) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
  return e >= 0 ? Rational(p) : Rational(1) / Rational(p);
}

}  // namespace

Rational approximate_sqrt(const Rational& q) {
  if (sgn(q) < 0) throw InputError("approximate_sqrt: a negative number");
  if (sgn(q) == 0) return 0;
  if (Rational root; rational_sqrt(q, root)) return root;
  long e = 0;
  const Rational m = split_hundreds(q, e);  // sqrt(q) = sqrt(m) 10^e, sqrt(m) in [1, 10)
  return rational_from_double(std::sqrt(m.get_d())) * ten_to(e);
}

std::string decimal_sqrt(const Rational& q) {
  char buf[64];
  if (sgn(q) <= 0) return sgn(q) == 0 ? "0" : "nan";
  long e = 0;
  const Rational m = split_hundreds(q, e);
  if (e > -150 && e < 150) {  // the double's own text, as before
    std::snprintf(buf, sizeof buf, "%.6g", std::sqrt(q.get_d()));
    return buf;
  }
  double r = std::sqrt(m.get_d());  // in [1, 10)
  std::snprintf(buf, sizeof buf, "%.6g", r);
  if (std::string(buf) == "10") r = 1, ++e;
  std::snprintf(buf, sizeof buf, "%.6ge%c%02ld", r, e < 0 ? '-' : '+', e < 0 ? -e : e);
  return buf;
}

}  // namespace polycone
