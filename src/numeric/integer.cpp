#include "polycone/numeric/integer.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "polycone/errors.hpp"

namespace polycone {

Rational rational_from_double(double x) {
  if (!std::isfinite(x)) throw InputError("not a finite number: " + std::to_string(x));
  Rational r;
  mpq_set_d(r.get_mpq_t(), x);  // exact: a double is a dyadic rational
  return r;
}

namespace {

// Largest decimal exponent accepted: 10^4000 already has 13000 bits, far beyond any
// meaningful coefficient, and an unbounded exponent would let "1e999999999" exhaust memory.
constexpr long kMaxExponent = 4000;

bool all_digits(const std::string& s, std::size_t b, std::size_t e) {
  if (b >= e) return false;
  for (std::size_t i = b; i < e; ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

}  // namespace

bool parse_rational(const std::string& t, Rational& out) {
  if (t.empty()) return false;
  std::size_t i = 0;
  bool negative = false;
  if (t[i] == '+' || t[i] == '-') {
    negative = t[i] == '-';
    ++i;
  }
  const std::size_t slash = t.find('/');
  if (slash != std::string::npos) {  // p/q
    std::size_t j = slash + 1;
    bool den_negative = false;
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) {
      den_negative = t[j] == '-';
      ++j;
    }
    if (!all_digits(t, i, slash) || !all_digits(t, j, t.size())) return false;
    Integer num(t.substr(i, slash - i), 10), den(t.substr(j), 10);
    if (den == 0) return false;
    if (negative != den_negative) num = -num;
    Rational r(num, den);
    r.canonicalize();
    out = r;
    return true;
  }
  // decimal: digits [. digits] [e [+-] digits]
  std::size_t e = t.find_first_of("eE", i);
  const std::size_t mant_end = e == std::string::npos ? t.size() : e;
  const std::size_t dot = t.find('.', i);
  std::string int_part, frac_part;
  if (dot != std::string::npos && dot < mant_end) {
    int_part = t.substr(i, dot - i);
    frac_part = t.substr(dot + 1, mant_end - dot - 1);
    if (int_part.empty() && frac_part.empty()) return false;
    if (!int_part.empty() && !all_digits(int_part, 0, int_part.size())) return false;
    if (!frac_part.empty() && !all_digits(frac_part, 0, frac_part.size())) return false;
  } else {
    int_part = t.substr(i, mant_end - i);
    if (!all_digits(int_part, 0, int_part.size())) return false;
  }
  long exponent = 0;
  if (e != std::string::npos) {
    std::size_t k = e + 1;
    bool exp_negative = false;
    if (k < t.size() && (t[k] == '+' || t[k] == '-')) {
      exp_negative = t[k] == '-';
      ++k;
    }
    if (!all_digits(t, k, t.size()) || t.size() - k > 6) return false;
    exponent = std::stol(t.substr(k));
    if (exp_negative) exponent = -exponent;
  }
  exponent -= static_cast<long>(frac_part.size());
  if (exponent > kMaxExponent || exponent < -kMaxExponent - 1000) return false;
  Integer mant(int_part.empty() ? std::string("0") : int_part, 10);
  if (!frac_part.empty()) mant = Integer(int_part + frac_part, 10);
  Integer p10;
  mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  Rational r = exponent >= 0 ? Rational(mant * p10) : Rational(mant, p10);
  r.canonicalize();
  if (negative) r = -r;
  out = r;
  return true;
}

void make_primitive(Vector& v) {
  Integer g = 0;
  for (const auto& x : v) {
    if (x != 0) {
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
      if (g == 1) return;
    }
  }
  if (g == 0 || g == 1) return;
  for (auto& x : v) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
}

Vector primitive_integer_vector(const std::vector<Rational>& v) {
  Integer l = 1;
  for (const auto& x : v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
  Vector out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out[i] = v[i].get_num() * (l / v[i].get_den());
  }
  make_primitive(out);
  return out;
}

Integer dot(const Vector& a, const Vector& b) {
  Integer s = 0;
  const std::size_t n = a.size() < b.size() ? a.size() : b.size();
  for (std::size_t i = 0; i < n; ++i) mpz_addmul(s.get_mpz_t(), a[i].get_mpz_t(), b[i].get_mpz_t());
  return s;
}

std::string to_string(const Vector& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? " " : "") << v[i].get_str();
  return o.str();
}

}  // namespace polycone
