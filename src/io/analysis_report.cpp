// The report of `polycone analyze` (analysis_report.hpp): its JSON document and its text.
#include "polycone/io/analysis_report.hpp"

#include <cstdio>
#include <ostream>
#include <sstream>

#include "report_documents.hpp"

namespace polycone::io {
namespace {

using json = detail::Json;

json number(const Integer& x) { return detail::json_integer(x); }

json vec(const Vector& v) { return detail::json_integers(v); }

json mat(const Matrix& m) { return detail::json_matrix(m); }

json cone(const Cone& c) { return detail::json_cone(c); }

json indices(const std::vector<std::size_t>& v) {
  json a = json::array();
  for (auto x : v) a.push_back(x);
  return a;
}

json names(const std::vector<std::string>& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(x);
  return a;
}

}  // namespace

detail::Json analysis_document(const Scene& scene, const Analysis& a) {
  json j;
  j["polycone"] = 1;
  j["name"] = scene.name;
  j["space"] = to_string(scene.space);
  j["dof"] = a.dof;
  j["axes"] = json{{"displacement", names(displacement_axes(scene.space))},
                   {"force", names(force_axes(scene.space))}};
  j["form_closure"] = a.form_closure.closed;
  j["accessible"] = a.accessible;
  j["detachable"] = a.accessible;
  json pieces = json::array();
  for (const auto& p : a.displacement_set.pieces) pieces.push_back(cone(p.cone));
  j["displacement_set"] = pieces;
  j["force_set"] = cone(a.force_set);
  j["pieces"] = json{{"total", number(a.displacement_set.pieces_total)},
                     {"examined", a.displacement_set.pieces_examined},
                     {"nonzero", a.displacement_set.pieces.size()},
                     {"form_closure_examined", a.form_closure.pieces_examined}};
  if (a.form_closure.closed) {
    json g = json::array();
    for (const auto& c : a.form_closure.certificates) {
      g.push_back(json{{"choice", indices(c.choice)},
                       {"rows", mat(c.certificate.rows.inequalities)},
                       {"multipliers", vec(c.certificate.inequality_multipliers)},
                       {"equality_rows", mat(c.certificate.rows.equalities)},
                       {"equality_multipliers", vec(c.certificate.equality_multipliers)}});
    }
    j["form_closure_certificate"] = json{{"gordan", g}};
  } else {
    j["form_closure_certificate"] = json{{"escape", vec(a.form_closure.escape)},
                                         {"choice", indices(a.form_closure.escape_choice)}};
  }
  json t = json::array();
  for (const auto& p : a.translational.pieces()) t.push_back(cone(p));
  j["translational_directions"] = t;
  j["translational_source"] = indices(a.translational_source);
  json uni = json::array();
  for (const auto& m : a.hybrid.position_unidirectional) uni.push_back(mat(m));
  json lin = json::array();
  for (const auto& m : a.hybrid.piece_lineality) lin.push_back(mat(m));
  json both = json::array();
  for (const auto& c : a.hybrid.position_both_senses.pieces())
    both.push_back(json{{"rays", mat(c.span().rays)}, {"lines", mat(c.span().lines)}});
  j["hybrid_control"] = json{{"position_both_senses", both},
                             {"position_bidirectional", mat(a.hybrid.position_bidirectional)},
                             {"position_unidirectional", uni},
                             {"piece_lineality", lin},
                             {"force_bidirectional", mat(a.hybrid.force_bidirectional)},
                             {"force_unidirectional", mat(a.hybrid.force_unidirectional)}};
  j["friction"] = a.has_friction;
  const ForceClosure& fc = a.force_closure;
  j["force_closure"] = fc.determined ? json(fc.closed) : json(nullptr);
  j["friction_model"] = fc.model == AnalysisOptions::FrictionModel::coulomb ? "coulomb" : "pyramid";
  j["force_closure_decided_by"] = fc.decided_by;
  j["friction_edges"] = fc.friction_edges;
  if (!fc.determined) j["force_closure_margin"] = fc.margin;
  if (!fc.determined) {
    j["force_closure_certificate"] = json::object();
  } else if (a.force_closure.closed) {
    json g = json::array();
    for (const auto& c : a.force_closure.certificates)
      g.push_back(json{{"choice", indices(c.choice)},
                       {"rows", mat(c.certificate.rows.inequalities)},
                       {"multipliers", vec(c.certificate.inequality_multipliers)}});
    json cert = json::object();
    if (a.force_closure.certificates.size() == 1)
      cert["multipliers"] = vec(a.force_closure.certificates[0].certificate.inequality_multipliers);
    cert["gordan"] = g;
    j["force_closure_certificate"] = cert;
  } else {
    j["force_closure_certificate"] =
        json{{"unbalanced_wrench", vec(a.force_closure.unbalanced_wrench)},
             {"choice", indices(a.force_closure.unbalanced_choice)}};
  }
  return j;
}

void write_analysis_json(std::ostream& out, const Scene& scene, const Analysis& a) {
  detail::write_json(out, analysis_document(scene, a));
  out << '\n';
}

std::vector<std::string> displacement_axes(Space space) {
  if (space == Space::planar) return {"dx", "dy", "dtheta"};
  return {"dx", "dy", "dz", "dthx", "dthy", "dthz"};
}

std::vector<std::string> force_axes(Space space) {
  if (space == Space::planar) return {"fx", "fy", "m"};
  return {"fx", "fy", "fz", "mx", "my", "mz"};
}

namespace {

// Integers longer than this many digits make a vector "long": the text report then shows it
// as decimals scaled to max-abs 1 (6 significant digits), unless exact output is asked for.
constexpr std::size_t kLongDigits = 12;

bool is_long(const Vector& v) {
  for (const auto& x : v)
    if (mpz_sizeinbase(x.get_mpz_t(), 10) > kLongDigits) return true;
  return false;
}

// v / max|v_i| as decimals with 6 significant digits.
std::vector<std::string> scaled_decimals(const Vector& v) {
  Integer m = 0;
  for (const auto& x : v)
    if (abs(x) > m) m = abs(x);
  std::vector<std::string> out;
  for (const auto& x : v) {
    const Rational q(x, m == 0 ? Integer(1) : m);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", q.get_d());
    out.emplace_back(buf);
  }
  return out;
}

std::string form_of(const std::vector<std::string>& coef, const std::vector<int>& signs,
                    const std::vector<std::string>& axes) {
  std::ostringstream o;
  bool first = true;
  for (std::size_t i = 0; i < coef.size() && i < axes.size(); ++i) {
    if (signs[i] == 0) continue;
    std::string m = coef[i];
    if (!m.empty() && m[0] == '-') m.erase(0, 1);
    if (first)
      o << (signs[i] < 0 ? "-" : "");
    else
      o << (signs[i] < 0 ? " - " : " + ");
    if (m != "1") o << m << " ";
    o << axes[i];
    first = false;
  }
  return first ? "0" : o.str();
}

}  // namespace

std::string linear_form(const Vector& v, const std::vector<std::string>& axes) {
  std::vector<std::string> coef;
  std::vector<int> signs;
  for (const auto& x : v) {
    coef.push_back(x.get_str());
    signs.push_back(sgn(x));
  }
  return form_of(coef, signs, axes);
}

namespace {

const char* yes_no(bool b) { return b ? "yes" : "no"; }

// "yes   (with friction: Coulomb cones, decided by inscribed pyramids of 16 edges)"
std::string force_closure_verdict(const ForceClosure& fc, bool friction) {
  if (!friction) return std::string(yes_no(fc.closed)) + "   (" + fc.decided_by + ")";
  std::ostringstream o;
  if (!fc.determined) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", fc.margin);
    o << "undetermined   (Coulomb cones: the inscribed pyramids do not close and the "
         "circumscribed ones do at "
      << fc.friction_edges << " edges; the grasp is within a relative change of mu of " << buf
      << " of the boundary)";
    return o.str();
  }
  o << yes_no(fc.closed) << "   (with friction: ";
  if (fc.friction_edges == 0) {
    o << fc.decided_by << ")";
  } else if (fc.model == AnalysisOptions::FrictionModel::pyramid) {
    o << "pyramid model, inscribed pyramids of " << fc.friction_edges << " edges)";
  } else {
    o << "Coulomb cones, decided by " << fc.decided_by;
    if (fc.decided_by.find("pyramids") != std::string::npos)
      o << " of " << fc.friction_edges << " edges";
    o << ")";
  }
  return o.str();
}

// How numbers are shown: exact integers, or decimals for long vectors.
struct Style {
  bool exact = false;
  bool shows_decimals(const Vector& v) const { return !exact && is_long(v); }
  // "[1 -2 3]", or "~[1 -0.5 0.333333]" (scaled decimals) for a long vector
  std::string bracket(const Vector& v) const {
    if (!shows_decimals(v)) return std::string("[").append(to_string(v)).append("]");
    std::string s = "~[";
    const auto d = scaled_decimals(v);
    for (std::size_t i = 0; i < d.size(); ++i) s.append(i ? " " : "").append(d[i]);
    return s.append("]");
  }
  // an integer, or "~1.23457e+40" when long
  std::string scalar(const Integer& x) const {
    if (exact || mpz_sizeinbase(x.get_mpz_t(), 10) <= kLongDigits) return x.get_str();
    char buf[32];
    std::snprintf(buf, sizeof buf, "~%.6g", x.get_d());
    return buf;
  }
  std::string form(const Vector& v, const std::vector<std::string>& axes) const {
    if (!shows_decimals(v)) return linear_form(v, axes);
    std::vector<int> signs;
    for (const auto& x : v) signs.push_back(sgn(x));
    return form_of(scaled_decimals(v), signs, axes);
  }
};

void write_span(std::ostream& out, const SpanForm& s, const std::vector<std::string>& axes,
                const std::string& indent, const Style& st) {
  if (s.rays.empty() && s.lines.empty()) {
    out << indent << "{0}\n";
    return;
  }
  for (const auto& r : s.rays)
    out << indent << "ray   " << st.bracket(r) << "   +(" << st.form(r, axes) << ")\n";
  for (const auto& l : s.lines)
    out << indent << "line  " << st.bracket(l) << "   +-(" << st.form(l, axes) << ")\n";
}

void write_face(std::ostream& out, const FaceForm& f, const std::vector<std::string>& axes,
                const std::string& indent, const Style& st) {
  if (f.inequalities.empty() && f.equalities.empty()) {
    out << indent << "(no constraint: the whole space)\n";
    return;
  }
  for (const auto& a : f.inequalities) out << indent << st.form(a, axes) << " <= 0\n";
  for (const auto& e : f.equalities) out << indent << st.form(e, axes) << " = 0\n";
}

// "+-(fy), +-(m)". Built with append: GCC 12 warns falsely (-Wrestrict) on chains of
// operator+ that start from a literal.
std::string basis_names(const Matrix& m, const std::vector<std::string>& axes, const char* sign,
                        const Style& st) {
  std::string s;
  for (const auto& v : m) {
    if (!s.empty()) s.append(", ");
    s.append(sign).append("(").append(st.form(v, axes)).append(")");
  }
  return s.empty() ? "none" : s;
}

std::string choice_text(const std::vector<std::size_t>& choice) {
  if (choice.empty()) return "";
  std::string s = " (\"any\" choices ";
  for (std::size_t i = 0; i < choice.size(); ++i)
    s.append(i ? "," : "").append(std::to_string(choice[i]));
  return s.append(")");
}

void write_gordan(std::ostream& out, const NonzeroResult& nz, const std::vector<std::string>& axes,
                  const std::string& indent, const Style& st) {
  for (std::size_t i = 0; i < nz.rows.inequalities.size(); ++i)
    out << indent << st.scalar(nz.inequality_multipliers[i]) << " x ("
        << st.form(nz.rows.inequalities[i], axes) << ")\n";
  for (std::size_t i = 0; i < nz.rows.equalities.size(); ++i)
    out << indent << st.scalar(nz.equality_multipliers[i]) << " x ("
        << st.form(nz.rows.equalities[i], axes) << ") (equality)\n";
}

}  // namespace

void write_analysis_text(std::ostream& out, const Scene& scene, const Analysis& a,
                         const TextReportOptions& options) {
  const Style st{options.exact};
  const auto dq = displacement_axes(scene.space);
  const auto fp = force_axes(scene.space);
  std::vector<std::string> tq(dq.begin(), dq.begin() + (scene.space == Space::planar ? 2 : 3));
  out << "scene " << (scene.name.empty() ? "(unnamed)" : scene.name) << ": "
      << to_string(scene.space) << ", " << a.dof << " dof, " << scene.contacts.size()
      << " contacts\n\n";
  out << "form closure       " << yes_no(a.form_closure.closed);
  if (!a.form_closure.closed)
    out << "   escape dq = " << st.bracket(a.form_closure.escape) << " = "
        << st.form(a.form_closure.escape, dq);
  if (a.accessible)
    out << "\naccessible         yes   (and detachable: the same test, eq. 9)\n";
  else
    out << "\naccessible         no    (nor detachable: the same test, eq. 9)\n";
  out << "force closure      " << force_closure_verdict(a.force_closure, a.has_friction) << "\n";
  out << "pieces             " << a.displacement_set.pieces_total.get_str() << " in all, "
      << a.displacement_set.pieces_examined << " examined (partial pieces that are {0} are cut), "
      << a.displacement_set.pieces.size() << " nonzero after simplification\n\n";

  out << "Admissible displacements A (" << dq.front();
  for (std::size_t i = 1; i < dq.size(); ++i) out << " " << dq[i];
  out << "):\n";
  if (a.displacement_set.pieces.empty()) out << "  A = {0}\n";
  for (std::size_t i = 0; i < a.displacement_set.pieces.size(); ++i) {
    out << "  A" << i + 1 << ":\n";
    write_span(out, a.displacement_set.pieces[i].cone.span(), dq, "    ", st);
  }
  out << "Translational directions (no rotation):\n";
  if (a.translational.pieces().empty()) out << "  none\n";
  for (std::size_t i = 0; i < a.translational.pieces().size(); ++i) {
    if (i < a.translational_source.size())
      out << "  in A" << a.translational_source[i] + 1 << ":\n";
    write_span(out, a.translational.pieces()[i].span(), tq, "    ", st);
  }

  out << "\nAdmissible force set F = (A1 + ... + AN)* (" << fp.front();
  for (std::size_t i = 1; i < fp.size(); ++i) out << " " << fp[i];
  out << ")"
      << (a.has_friction ? ", frictionless (eq. 31 ignores friction; force closure above uses it)"
                         : "")
      << ":\n  face form:\n";
  write_face(out, a.force_set.face(), fp, "    ", st);
  out << "  span form:\n";
  write_span(out, a.force_set.span(), fp, "    ", st);

  out << "\nForce closure certificate:\n";
  if (!a.force_closure.determined) {
    out << "  none: the verdict is undetermined (raise --max-friction-edges)\n";
  } else if (a.force_closure.closed) {
    for (const auto& c : a.force_closure.certificates) {
      out << "  the contact wrenches positively span R^" << a.dof << choice_text(c.choice)
          << ": these positive multiples sum to 0\n";
      write_gordan(out, c.certificate, fp, "    ", st);
    }
  } else {
    out << "  unbalanced wrench " << st.bracket(a.force_closure.unbalanced_wrench) << " = "
        << st.form(a.force_closure.unbalanced_wrench, fp)
        << choice_text(a.force_closure.unbalanced_choice) << ": no contact force balances it\n";
  }

  out << "\nHybrid position/force control:\n";
  out << "  position, both senses (B = A n -A):";
  if (a.hybrid.position_both_senses.pieces().empty())
    out << " none\n";
  else
    out << "\n";
  for (std::size_t i = 0; i < a.hybrid.position_both_senses.pieces().size(); ++i) {
    out << "    B" << i + 1 << ":\n";
    write_span(out, a.hybrid.position_both_senses.pieces()[i].span(), dq, "      ", st);
  }
  out << "  position, one sense:";
  bool any_one = false;
  for (const auto& m : a.hybrid.position_unidirectional) any_one = any_one || !m.empty();
  if (!any_one) out << " none";
  out << "\n";
  for (std::size_t i = 0; i < a.hybrid.position_unidirectional.size(); ++i)
    if (!a.hybrid.position_unidirectional[i].empty())
      out << "    in A" << i + 1 << ": "
          << basis_names(a.hybrid.position_unidirectional[i], dq, "+", st) << "\n";
  out << "  largest linear subspace of each piece:";
  if (a.hybrid.piece_lineality.empty()) out << " none";
  out << "\n";
  for (std::size_t i = 0; i < a.hybrid.piece_lineality.size(); ++i)
    out << "    A" << i + 1 << ": " << basis_names(a.hybrid.piece_lineality[i], dq, "+-", st)
        << "\n";
  out << "  force, both senses:    " << basis_names(a.hybrid.force_bidirectional, fp, "+-", st)
      << "\n";
  out << "  force, one sense:      " << basis_names(a.hybrid.force_unidirectional, fp, "+", st)
      << "\n";
}

}  // namespace polycone::io
