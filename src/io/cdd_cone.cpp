#include "polycone/io/cdd_cone.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <string>

#include "polycone/core/errors.hpp"

namespace polycone::io {
namespace {

std::vector<Rational> negated(const std::vector<Rational>& v, std::size_t from) {
  std::vector<Rational> out;
  out.reserve(v.size() - from);
  for (std::size_t j = from; j < v.size(); ++j) out.push_back(-v[j]);
  return out;
}

std::vector<Rational> tail(const std::vector<Rational>& v, std::size_t from) {
  return std::vector<Rational>(v.begin() + static_cast<long>(from), v.end());
}

bool is_linearity(const CddMatrix& m, std::size_t i) {
  for (auto k : m.linearity)
    if (k == i) return true;
  return false;
}

std::vector<Rational> as_rational(const Vector& v) {
  return std::vector<Rational>(v.begin(), v.end());
}

}  // namespace

bool is_homogeneous(const CddMatrix& m) {
  for (const auto& r : m.rows)
    if (!r.empty() && r[0] != 0) return false;
  return true;
}

FaceForm face_form_of(const CddMatrix& m) {
  if (m.representation != Representation::H)
    throw InputError("expected an H-representation, got a V-representation");
  if (m.cols == 0) throw InputError("a cdd matrix needs at least one column");
  const bool hom = is_homogeneous(m);
  const std::size_t skip = hom ? 1 : 0;
  FaceForm f;
  f.dim = m.cols - skip;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    // row c means c . y >= 0, i.e. the face vector -c
    Vector a = primitive_integer_vector(negated(m.rows[i], skip));
    (is_linearity(m, i) ? f.equalities : f.inequalities).push_back(std::move(a));
  }
  if (!hom) {  // cddlib's homogenization adds y0 >= 0
    Vector y0(f.dim, Integer(0));
    y0[0] = -1;
    f.inequalities.push_back(std::move(y0));
  }
  return f;
}

SpanForm span_form_of(const CddMatrix& m) {
  if (m.representation != Representation::V)
    throw InputError("expected a V-representation, got an H-representation");
  if (m.cols == 0) throw InputError("a cdd matrix needs at least one column");
  const bool hom = is_homogeneous(m);
  const std::size_t skip = hom ? 1 : 0;
  SpanForm s;
  s.dim = m.cols - skip;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    const bool line = is_linearity(m, i);
    if (!hom) {
      if (line && m.rows[i][0] != 0)
        throw InputError("V-representation row " + std::to_string(i + 1) +
                         ": a line (linearity row) must have 0 in the first column");
      if (m.rows[i][0] < 0)
        throw InputError("V-representation row " + std::to_string(i + 1) +
                         ": the first column must be 0 (ray) or positive (point)");
    }
    Vector u = primitive_integer_vector(tail(m.rows[i], skip));
    (line ? s.lines : s.rays).push_back(std::move(u));
  }
  return s;
}

CddMatrix cdd_matrix_of(const FaceForm& f, bool homogeneous) {
  CddMatrix m;
  m.representation = Representation::H;
  m.number_type = NumberType::rational;
  m.cols = f.dim + (homogeneous ? 1 : 0);
  auto add = [&](const Vector& a) {
    std::vector<Rational> row;
    row.reserve(m.cols);
    if (homogeneous) row.emplace_back(0);
    for (const auto& x : a) row.emplace_back(-x);  // face vector a -> row -a
    m.rows.push_back(std::move(row));
  };
  for (const auto& a : f.inequalities) add(a);
  for (const auto& e : f.equalities) {
    m.linearity.push_back(m.rows.size());
    add(e);
  }
  return m;
}

CddMatrix cdd_matrix_of(const SpanForm& s, bool homogeneous) {
  CddMatrix m;
  m.representation = Representation::V;
  m.number_type = NumberType::rational;
  m.cols = s.dim + (homogeneous ? 1 : 0);
  if (homogeneous) {
    auto add = [&](const Vector& u) {
      std::vector<Rational> row{Rational(0)};
      for (const auto& x : u) row.emplace_back(x);
      m.rows.push_back(std::move(row));
    };
    for (const auto& u : s.rays) add(u);
    for (const auto& l : s.lines) {
      m.linearity.push_back(m.rows.size());
      add(l);
    }
    if (m.rows.empty()) {
      // {0}: cddlib writes the origin as a point, so the file is not read as empty
      std::vector<Rational> origin(m.cols, Rational(0));
      origin[0] = 1;
      m.rows.push_back(std::move(origin));
    }
    return m;
  }
  // A ray (t, v) of the homogenized cone with t > 0 is the point v / t.
  bool any_point = false;
  for (const auto& u : s.rays)
    if (!u.empty() && u[0] > 0) {
      std::vector<Rational> row = as_rational(u);
      const Rational t = row[0];
      for (auto& x : row) x /= t;
      m.rows.push_back(std::move(row));
      any_point = true;
    }
  if (!any_point) return m;  // no point: the polyhedron is empty
  for (const auto& u : s.rays)
    if (!u.empty() && u[0] == 0) m.rows.push_back(as_rational(u));
  for (const auto& l : s.lines) {
    m.linearity.push_back(m.rows.size());
    m.rows.push_back(as_rational(l));
  }
  return m;
}

CddMatrix convert(const CddMatrix& in, const ConversionOptions& options, ConversionStats* stats) {
  const bool hom = is_homogeneous(in);
  if (in.representation == Representation::H)
    return cdd_matrix_of(to_span_form(face_form_of(in), options, stats), hom);
  return cdd_matrix_of(to_face_form(span_form_of(in), options, stats), hom);
}

namespace {

std::vector<std::vector<double>> to_double(const Matrix& m) {
  std::vector<std::vector<double>> out(m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    for (const auto& x : m[i]) out[i].push_back(x.get_d());
  return out;
}

CddMatrix float_matrix(Representation rep, std::size_t cols, bool homogeneous,
                       const std::vector<std::vector<double>>& rows,
                       const std::vector<std::vector<double>>& lin, bool negate_rows, double eps) {
  CddMatrix m;
  m.representation = rep;
  m.number_type = NumberType::real;
  m.cols = cols;
  auto add = [&](const std::vector<double>& v, bool negate, bool as_point) {
    std::vector<Rational> row;
    if (homogeneous) row.emplace_back(0);
    const double t = as_point ? v[0] : 1.0;
    for (double x : v) row.push_back(rational_from_double((negate ? -x : x) / t));
    if (!homogeneous && rep == Representation::V && !as_point) row[0] = 0;  // within eps of 0
    m.rows.push_back(std::move(row));
  };
  if (rep == Representation::V && !homogeneous) {
    // rays are scaled to max-abs 1: a first entry within eps of 0 is a ray, not a far point
    bool any_point = false;
    for (const auto& v : rows)
      if (v[0] > eps) {
        add(v, false, true);
        any_point = true;
      }
    if (!any_point) return m;
    for (const auto& v : rows)
      if (v[0] <= eps) add(v, false, false);
  } else {
    for (const auto& v : rows) add(v, negate_rows, false);
  }
  for (const auto& v : lin) {
    m.linearity.push_back(m.rows.size());
    add(v, negate_rows, false);
  }
  if (rep == Representation::V && homogeneous && m.rows.empty()) {
    std::vector<Rational> origin(cols, Rational(0));  // {0}, written as cddlib does
    origin[0] = 1;
    m.rows.push_back(std::move(origin));
  }
  return m;
}

}  // namespace

CddMatrix convert_float(const CddMatrix& in, const FloatOptions& options) {
  const bool hom = is_homogeneous(in);
  if (in.representation == Representation::H) {
    const FaceForm f = face_form_of(in);
    const FloatSpanForm s = to_span_form_float(
        FloatFaceForm{f.dim, to_double(f.inequalities), to_double(f.equalities)}, options);
    return float_matrix(Representation::V, in.cols, hom, s.rays, s.lines, false, options.eps);
  }
  const SpanForm s = span_form_of(in);
  const FloatFaceForm f =
      to_face_form_float(FloatSpanForm{s.dim, to_double(s.rays), to_double(s.lines)}, options);
  return float_matrix(Representation::H, in.cols, hom, f.inequalities, f.equalities, true,
                      options.eps);
}

}  // namespace polycone::io

namespace polycone::io {

CddMatrix convert_float_verified(const CddMatrix& in, const FloatOptions& options,
                                 const ConversionOptions& exact, FloatVerification* report) {
  CddMatrix out;
  if (in.representation == Representation::H)
    out = cdd_matrix_of(to_span_form_verified_float(face_form_of(in), options, exact, report),
                        is_homogeneous(in));
  else
    out = cdd_matrix_of(to_face_form_verified_float(span_form_of(in), options, exact, report),
                        is_homogeneous(in));
  // real prints a number as the nearest double: exact for integers up to 2^53 only
  const Integer exact_in_double = Integer(1) << 53;
  const bool doubles = std::all_of(out.rows.begin(), out.rows.end(), [&](const auto& row) {
    return std::all_of(row.begin(), row.end(), [&](const Rational& x) {
      return x.get_den() == 1 && abs(x.get_num()) <= exact_in_double;
    });
  });
  if (doubles) out.number_type = NumberType::real;
  return out;
}

}  // namespace polycone::io

namespace polycone::io {
namespace {

bool in_linearity(const CddMatrix& m, std::size_t i) {
  return std::find(m.linearity.begin(), m.linearity.end(), i) != m.linearity.end();
}

std::string number_text(const Rational& x) {
  Rational canonical = x;
  canonical.canonicalize();
  return canonical.get_str();
}

// An index right-aligned in 3 characters, as cddlib's "%3ld".
std::string index3(std::size_t index) {
  std::string text = std::to_string(index);
  if (text.size() < 3) text.insert(0, 3 - text.size(), ' ');
  return text;
}

// "  %3ld :  x", as cddlib lays out a solution's entries.
std::string entry_line(std::size_t index, const Rational& x) {
  return "  " + index3(index) + " :  " + number_text(x) + "\n";
}

}  // namespace

CddLpResult solve_cdd_lp(const CddMatrix& m) {
  if (m.representation != Representation::H)
    throw InputError("an LP needs an H-representation, got a V-representation");
  if (m.objective == CddObjective::none || m.objective_row.size() != m.cols || m.cols == 0)
    throw InputError("the matrix has no objective (maximize or minimize)");
  const bool maximize = m.objective == CddObjective::maximize;
  const std::size_t d = m.cols - 1;
  // b_i + a_i . x >= 0  <=>  -a_i . x <= b_i; minimize f <=> maximize -f.
  // (canonical: GMP compares p/q exactly only in lowest terms, and a matrix built by hand
  // may hold 4/2)
  const auto canonical = [](Rational x) {
    x.canonicalize();
    return x;
  };
  lp::Problem p;
  p.num_vars = d;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    lp::RVector a(d);
    for (std::size_t j = 0; j < d; ++j) a[j] = -canonical(m.rows[i][j + 1]);
    p.A.push_back(std::move(a));
    p.b.push_back(canonical(m.rows[i][0]));
    p.equality.push_back(in_linearity(m, i));
  }
  p.c.resize(d);
  for (std::size_t j = 0; j < d; ++j) {
    const Rational c = canonical(m.objective_row[j + 1]);
    p.c[j] = maximize ? c : Rational(-c);
  }
  const lp::Solution s = lp::solve(p);
  if (!lp::verify(p, s)) throw std::logic_error("solve_cdd_lp: the LP's certificate failed");
  CddLpResult r;
  r.status = s.status;
  const Rational c0 = canonical(m.objective_row[0]);
  switch (s.status) {
    case lp::Status::optimal:
      r.x = s.x;
      r.value = c0 + (maximize ? s.value : -s.value);
      r.y = s.y;
      if (!maximize)
        for (Rational& y : r.y) y = -y;
      break;
    case lp::Status::infeasible:
      r.y = s.y;
      break;
    case lp::Status::unbounded:
      r.x = s.x;
      r.direction = s.ray;
      break;
  }
  return r;
}

void write_cdd_lp_result(std::ostream& out, const CddMatrix& m, const CddLpResult& r) {
  const bool maximize = m.objective == CddObjective::maximize;
  std::string text = "* polycone LP result, in the layout of cddlib's\n";
  text += "* #constraints = " + std::to_string(m.rows.size()) + "\n";
  text += "* #variables   = " + std::to_string(m.cols - 1) + "\n";
  text += "* Algorithm: exact rational simplex, its certificate checked exactly\n";
  text += maximize ? "* maximization is chosen\n" : "* minimization is chosen\n";
  text += "* Objective function is\n";
  for (std::size_t j = 0; j < m.objective_row.size(); ++j) {
    const Rational& c = m.objective_row[j];
    if (j > 0 && sgn(c) >= 0) text += " +";
    text += " " + number_text(c);
    if (j > 0) text += " X[" + index3(j) + "]";
  }
  text += "\n";
  const auto entries = [&](const char* title, const std::vector<Rational>& v, bool all) {
    text += std::string("  ") + title + "\n";
    for (std::size_t i = 0; i < v.size(); ++i)
      if (all || sgn(v[i]) != 0) text += entry_line(i + 1, v[i]);
  };
  switch (r.status) {
    case lp::Status::optimal:
      text += "* LP status: a dual pair (x,y) of optimal solutions found.\n";
      text += "begin\n";
      entries("primal_solution", r.x, true);
      entries("dual_solution", r.y, false);
      text += "  optimal_value :  " + number_text(r.value) + "\nend\n";
      break;
    case lp::Status::infeasible:
      text += "* LP status: LP is inconsistent.\n";
      text += "* The positive combination of original inequalities with\n";
      text += "* the following coefficients will prove the inconsistency.\n";
      text += "begin\n";
      entries("dual_direction", r.y, false);
      text += "end\n";
      break;
    case lp::Status::unbounded:
      text += "* LP status: LP is dual inconsistent.\n";
      text += "* The feasible point primal_solution and the direction primal_direction\n";
      text += "* prove that the objective is unbounded.\n";
      text += "begin\n";
      entries("primal_solution", r.x, true);
      entries("primal_direction", r.direction, true);
      text += "end\n";
      break;
  }
  out << text;
}

}  // namespace polycone::io
