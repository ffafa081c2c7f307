#include "polycone/io/cdd_cone.hpp"

#include <algorithm>
#include <string>

#include "polycone/errors.hpp"

namespace polycone {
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

}  // namespace polycone

namespace polycone {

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

}  // namespace polycone
