// The reports of the cone tests (decisions_report.hpp).
#include "polycone/io/decisions_report.hpp"

#include <ostream>
#include <sstream>

#include "json_writer.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone::io {
namespace {

using detail::Json;

// What every test prints: the answer first, then the certificate.
struct Answer {
  bool yes = false;
  Json certificate = Json::object();
  std::string explanation;      // text lines after "yes"/"no", each ending in '\n'
  Json extra = Json::object();  // keys after "files" and "method" (the vector of contains)
};

void write_answer(std::ostream& out, const DecisionHeader& h, const Answer& a,
                  ReportFormat format) {
  if (format == ReportFormat::json) {
    Json j{{"test", h.test}, {"files", h.files}, {"method", h.method}};
    for (const auto& [key, value] : a.extra.items()) j[key] = value;
    j["answer"] = a.yes ? "yes" : "no";
    j[h.test] = a.yes;
    if (!a.certificate.empty()) j["certificate"] = a.certificate;
    detail::write_json(out, j);
    out << '\n';
  } else {
    out << (a.yes ? "yes" : "no") << '\n' << a.explanation;
  }
}

std::string entries(const std::vector<Rational>& v) {
  std::string s;
  for (const Rational& x : v) {
    if (!s.empty()) s += ' ';
    s += x.get_str();
  }
  return s;
}

std::string in_parentheses(const Vector& v) {
  return "(" + entries(std::vector<Rational>(v.begin(), v.end())) + ")";
}

Rational dot_rational(const Vector& a, const std::vector<Rational>& r) {
  Rational sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += Rational(a[i]) * r[i];
  return sum;
}

// The s > 0 with scaled = s r (scaled is r made a primitive integer vector); 1 for r = 0.
Rational scale_of(const Vector& scaled, const std::vector<Rational>& r) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (sgn(r[i]) != 0) return Rational(scaled[i]) / r[i];
  }
  return 1;
}

std::vector<Rational> divided(std::vector<Rational> v, const Rational& s) {
  for (Rational& x : v) x /= s;
  return v;
}

Json subset_certificate(const SubsetResult& s) {
  return {{"witness", detail::json_integers(s.witness)},
          {"separating", detail::json_integers(s.separating)}};
}

std::string not_subset_text(const std::string& a, const std::string& b, const SubsetResult& s) {
  return a + " is not contained in " + b + ": w = " + in_parentheses(s.witness) + " is in " + a +
         ", and the face vector a = " + in_parentheses(s.separating) + " of " + b +
         " has a . x <= 0 on " + b + " but a . w = " + dot(s.separating, s.witness).get_str() +
         " > 0\n";
}

}  // namespace

void write_nonzero_report(std::ostream& out, const DecisionHeader& h, const NonzeroResult& r,
                          ReportFormat format) {
  const std::string& file = h.names.front();
  Answer a;
  a.yes = r.nonzero;
  if (r.nonzero) {
    a.certificate["element"] = detail::json_integers(r.element);
    a.explanation = file + " holds the nonzero element " + in_parentheses(r.element) + '\n';
    write_answer(out, h, a, format);
    return;
  }
  Matrix all = r.rows.inequalities;
  all.insert(all.end(), r.rows.equalities.begin(), r.rows.equalities.end());
  const std::size_t row_rank = rank(all, r.rows.dim);
  a.certificate["gordan"] = {
      {"rows", detail::json_matrix(r.rows.inequalities)},
      {"multipliers", detail::json_integers(r.inequality_multipliers)},
      {"equality_rows", detail::json_matrix(r.rows.equalities)},
      {"equality_multipliers", detail::json_integers(r.equality_multipliers)},
      {"rank", row_rank}};
  std::ostringstream text;
  text << file << " is the cone {0}. Gordan's certificate: the face vectors a_i below have "
       << "rank " << row_rank << " = n and sum y_i a_i + sum z_j e_j = 0 with every y_i > 0, "
       << "so only x = 0 has a_i . x <= 0 and e_j . x = 0 for all of them:\n";
  for (std::size_t i = 0; i < r.rows.inequalities.size(); ++i) {
    text << "  y = " << r.inequality_multipliers[i].get_str()
         << "  a = " << in_parentheses(r.rows.inequalities[i]) << '\n';
  }
  for (std::size_t j = 0; j < r.rows.equalities.size(); ++j) {
    text << "  z = " << r.equality_multipliers[j].get_str()
         << "  e = " << in_parentheses(r.rows.equalities[j]) << '\n';
  }
  a.explanation = text.str();
  write_answer(out, h, a, format);
}

void write_contains_report(std::ostream& out, const DecisionHeader& h,
                           const std::vector<Rational>& r, const Vector& scaled,
                           const ElementResult& e, ReportFormat format) {
  const std::string& file = h.names.front();
  const std::string r_text = "r = (" + entries(r) + ")";
  Answer a;
  a.yes = e.contains;
  a.extra["vector"] = detail::json_rationals(r);
  if (!e.contains) {
    const Rational value = dot_rational(e.separating, r);
    a.certificate = {{"separating", detail::json_integers(e.separating)},
                     {"dot", detail::json_rational(value)}};
    a.explanation = r_text + " is not in " + file +
                    ": the face vector a = " + in_parentheses(e.separating) +
                    " has a . x <= 0 on " + file + " but a . r = " + value.get_str() + " > 0\n";
  } else if (e.generators.dim == 0) {  // decided on a face form: no generators
    a.certificate["satisfies_every_row"] = true;
    a.explanation = r_text + " satisfies every row of the face form of " + file + '\n';
  } else {
    // Coefficients for the given r, not the scaled one: r = scaled / s.
    const Rational s = scale_of(scaled, r);
    const std::vector<Rational> rays = divided(e.ray_coefficients, s);
    const std::vector<Rational> lines = divided(e.line_coefficients, s);
    a.certificate = {{"generators",
                      {{"rays", detail::json_matrix(e.generators.rays)},
                       {"lines", detail::json_matrix(e.generators.lines)}}},
                     {"ray_coefficients", detail::json_rationals(rays)},
                     {"line_coefficients", detail::json_rationals(lines)}};
    std::ostringstream text;
    text << r_text << " is in " << file
         << ": r = sum lambda_i u_i + sum mu_j l_j with every lambda_i >= 0, over the "
         << "generators of " << file << ":\n";
    for (std::size_t i = 0; i < rays.size(); ++i) {
      text << "  lambda = " << rays[i].get_str() << "  u = " << in_parentheses(e.generators.rays[i])
           << '\n';
    }
    for (std::size_t j = 0; j < lines.size(); ++j) {
      text << "  mu = " << lines[j].get_str() << "  l = " << in_parentheses(e.generators.lines[j])
           << '\n';
    }
    a.explanation = text.str();
  }
  write_answer(out, h, a, format);
}

void write_subset_report(std::ostream& out, const DecisionHeader& h, const SubsetResult& s,
                         ReportFormat format) {
  Answer a;
  a.yes = s.subset;
  if (s.subset) {
    a.explanation = h.names[0] + " is contained in " + h.names[1] + '\n';
  } else {
    a.certificate = subset_certificate(s);
    a.explanation = not_subset_text(h.names[0], h.names[1], s);
  }
  write_answer(out, h, a, format);
}

void write_equal_report(std::ostream& out, const DecisionHeader& h, const EqualResult& e,
                        ReportFormat format) {
  Answer a;
  a.yes = e.equal;
  if (e.equal) {
    a.explanation =
        h.names[0] + " and " + h.names[1] + " are the same cone: each contains the other\n";
  } else {
    a.certificate = subset_certificate(e.counterexample);
    a.certificate["a_not_in_b"] = e.a_not_in_b;
    a.explanation = e.a_not_in_b ? not_subset_text(h.names[0], h.names[1], e.counterexample)
                                 : not_subset_text(h.names[1], h.names[0], e.counterexample);
  }
  write_answer(out, h, a, format);
}

}  // namespace polycone::io
