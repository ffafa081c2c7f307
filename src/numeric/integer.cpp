#include "polycone/numeric/integer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "polycone/core/errors.hpp"

namespace polycone {

Rational rational_from_double(double x) {
  if (!std::isfinite(x)) throw InputError("not a finite number: " + std::to_string(x));
  Rational r;
  mpq_set_d(r.get_mpq_t(), x);  // exact: a double is a dyadic rational
  return r;
}

namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool is_not_finite_word(std::string_view body) {
  std::string lower(body.substr(0, 9));
  if (body.size() > 8) return false;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

// Digits of a nonnegative decimal, as an integer (leading zeros are decimal, never octal).
Integer integer_of(std::string_view digits) {
  Integer x;
  mpz_set_str(x.get_mpz_t(), std::string(digits).c_str(), 10);
  return x;
}

}  // namespace

NumberStatus parse_rational_status(std::string_view t, Rational& out) {
  std::string_view body = t;
  bool negative = false;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (is_not_finite_word(body)) return NumberStatus::not_finite;
  const std::size_t slash = body.find('/');
  if (slash != std::string_view::npos) {  // p/q
    const std::string_view num_text = body.substr(0, slash);
    std::string_view den_text = body.substr(slash + 1);
    bool den_negative = false;
    if (!den_text.empty() && (den_text.front() == '+' || den_text.front() == '-')) {
      den_negative = den_text.front() == '-';
      den_text.remove_prefix(1);
    }
    if (!all_digits(num_text) || !all_digits(den_text)) return NumberStatus::not_a_number;
    if (num_text.size() + den_text.size() > kMaxNumberDigits) return NumberStatus::too_many_digits;
    if (den_text.find_first_not_of('0') == std::string_view::npos) {
      return NumberStatus::zero_denominator;
    }
    Rational r(integer_of(num_text), integer_of(den_text));
    r.canonicalize();
    if (negative != den_negative) r = -r;
    out = r;
    return NumberStatus::ok;
  }
  // decimal: digits [. digits] [e [+-] digits], with digits on at least one side of the point
  const std::size_t e = body.find_first_of("eE");
  const std::string_view mantissa = body.substr(0, e);
  const std::size_t point = mantissa.find('.');
  const std::string_view int_part = mantissa.substr(0, point);
  const std::string_view frac_part =
      point == std::string_view::npos ? std::string_view() : mantissa.substr(point + 1);
  if (int_part.empty() && frac_part.empty()) return NumberStatus::not_a_number;
  if (!int_part.empty() && !all_digits(int_part)) return NumberStatus::not_a_number;
  if (!frac_part.empty() && !all_digits(frac_part)) return NumberStatus::not_a_number;
  long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view exp_text = body.substr(e + 1);
    bool exp_negative = false;
    if (!exp_text.empty() && (exp_text.front() == '+' || exp_text.front() == '-')) {
      exp_negative = exp_text.front() == '-';
      exp_text.remove_prefix(1);
    }
    if (!all_digits(exp_text)) return NumberStatus::not_a_number;
    for (const char c : exp_text) {  // saturates just past the limit
      exponent = exponent * 10 + (c - '0');
      if (exponent > kMaxDecimalExponent) return NumberStatus::exponent_out_of_range;
    }
    if (exp_negative) exponent = -exponent;
  }
  if (int_part.size() + frac_part.size() > kMaxNumberDigits) return NumberStatus::too_many_digits;
  // value = (int_part frac_part) * 10^(exponent - |frac_part|)
  exponent -= static_cast<long>(frac_part.size());
  std::string digits(int_part);
  digits += frac_part;
  const Integer mant = integer_of(digits);
  Integer p10;
  mpz_ui_pow_ui(p10.get_mpz_t(), 10,
                static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  Rational r = exponent >= 0 ? Rational(mant * p10) : Rational(mant, p10);
  r.canonicalize();
  if (negative) r = -r;
  out = r;
  return NumberStatus::ok;
}

bool parse_rational(const std::string& text, Rational& out) {
  return parse_rational_status(text, out) == NumberStatus::ok;
}

std::string number_fault(NumberStatus status, std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string quoted =
      "'" + std::string(text.substr(0, kShown)) + (text.size() > kShown ? "...'" : "'");
  switch (status) {
    case NumberStatus::ok:
      return quoted + " is a number";
    case NumberStatus::not_a_number:
      return quoted + " is not a number";
    case NumberStatus::not_finite:
      return quoted + " is not a finite number";
    case NumberStatus::zero_denominator:
      return quoted + " has a zero denominator";
    case NumberStatus::exponent_out_of_range:
      return quoted + " has an exponent out of range, beyond polycone's limit of " +
             std::to_string(kMaxDecimalExponent) + " in magnitude";
    case NumberStatus::too_many_digits:
      return quoted + " has more digits than polycone's limit of " +
             std::to_string(kMaxNumberDigits) + " for one number";
  }
  return quoted;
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

bool rational_sqrt(const Rational& q, Rational& root) {
  if (sgn(q) < 0) return false;
  if (mpz_perfect_square_p(q.get_num_mpz_t()) == 0 || mpz_perfect_square_p(q.get_den_mpz_t()) == 0)
    return false;
  Integer a, b;
  mpz_sqrt(a.get_mpz_t(), q.get_num_mpz_t());
  mpz_sqrt(b.get_mpz_t(), q.get_den_mpz_t());
  root = Rational(a, b);  // canonical: a and b are coprime as their squares are
  return true;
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
