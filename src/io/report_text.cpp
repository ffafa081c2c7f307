#include <ostream>
#include <sstream>

#include "polycone/io/report.hpp"

namespace polycone {

std::vector<std::string> displacement_axes(Space space) {
  if (space == Space::planar) return {"dx", "dy", "dtheta"};
  return {"dx", "dy", "dz", "dthx", "dthy", "dthz"};
}

std::vector<std::string> force_axes(Space space) {
  if (space == Space::planar) return {"fx", "fy", "m"};
  return {"fx", "fy", "fz", "mx", "my", "mz"};
}

std::string linear_form(const Vector& v, const std::vector<std::string>& axes) {
  std::ostringstream o;
  bool first = true;
  for (std::size_t i = 0; i < v.size() && i < axes.size(); ++i) {
    if (v[i] == 0) continue;
    const Integer m = abs(v[i]);
    if (first) o << (v[i] < 0 ? "-" : "");
    else o << (v[i] < 0 ? " - " : " + ");
    if (m != 1) o << m.get_str() << " ";
    o << axes[i];
    first = false;
  }
  return first ? "0" : o.str();
}

namespace {

const char* yes_no(bool b) { return b ? "yes" : "no"; }

std::string bracket(const Vector& v) { return std::string("[").append(to_string(v)).append("]"); }

void write_span(std::ostream& out, const SpanForm& s, const std::vector<std::string>& axes,
                const std::string& indent) {
  if (s.rays.empty() && s.lines.empty()) {
    out << indent << "{0}\n";
    return;
  }
  for (const auto& r : s.rays) out << indent << "ray   " << bracket(r) << "   +(" << linear_form(r, axes) << ")\n";
  for (const auto& l : s.lines) out << indent << "line  " << bracket(l) << "   +-(" << linear_form(l, axes) << ")\n";
}

void write_face(std::ostream& out, const FaceForm& f, const std::vector<std::string>& axes,
                const std::string& indent) {
  if (f.inequalities.empty() && f.equalities.empty()) {
    out << indent << "(no constraint: the whole space)\n";
    return;
  }
  for (const auto& a : f.inequalities) out << indent << linear_form(a, axes) << " <= 0\n";
  for (const auto& e : f.equalities) out << indent << linear_form(e, axes) << " = 0\n";
}

// "+-(fy), +-(m)". Built with append: GCC 12 warns falsely (-Wrestrict) on chains of
// operator+ that start from a literal.
std::string basis_names(const Matrix& m, const std::vector<std::string>& axes, const char* sign) {
  std::string s;
  for (const auto& v : m) {
    if (!s.empty()) s.append(", ");
    s.append(sign).append("(").append(linear_form(v, axes)).append(")");
  }
  return s.empty() ? "none" : s;
}

}  // namespace

void write_report_text(std::ostream& out, const Scene& scene, const Analysis& a) {
  const auto dq = displacement_axes(scene.space);
  const auto fp = force_axes(scene.space);
  std::vector<std::string> tq(dq.begin(), dq.begin() + (scene.space == Space::planar ? 2 : 3));
  out << "scene " << (scene.name.empty() ? "(unnamed)" : scene.name) << ": "
      << (scene.space == Space::planar ? "planar" : "spatial") << ", " << a.dof << " dof, "
      << scene.contacts.size() << " contacts\n\n";
  out << "form closure       " << yes_no(a.form_closure.closed);
  if (!a.form_closure.closed)
    out << "   escape dq = " << bracket(a.form_closure.escape) << " = " << linear_form(a.form_closure.escape, dq);
  out << "\naccessible         " << yes_no(a.accessible) << "   (and detachable: the same test, eq. 9)\n";
  out << "force closure      " << yes_no(a.force_closure.closed)
      << (a.has_friction ? "   (with friction)" : "   (frictionless)") << "\n";
  out << "pieces             " << a.displacement_set.pieces_total << " in all, "
      << a.displacement_set.pieces_examined << " examined (partial pieces that are {0} are cut), "
      << a.displacement_set.pieces.size() << " nonzero after simplification\n\n";

  out << "Admissible displacements A (" << dq.front();
  for (std::size_t i = 1; i < dq.size(); ++i) out << " " << dq[i];
  out << "):\n";
  if (a.displacement_set.pieces.empty()) out << "  A = {0}\n";
  for (std::size_t i = 0; i < a.displacement_set.pieces.size(); ++i) {
    out << "  A" << i + 1 << ":\n";
    write_span(out, a.displacement_set.pieces[i].cone.span(), dq, "    ");
  }
  out << "Translational directions (no rotation):\n";
  if (a.translational.pieces().empty()) out << "    none\n";
  for (const auto& p : a.translational.pieces()) write_span(out, p.span(), tq, "    ");

  out << "\nAdmissible force set F = (A1 + ... + AN)* (" << fp.front();
  for (std::size_t i = 1; i < fp.size(); ++i) out << " " << fp[i];
  out << "):\n  face form:\n";
  write_face(out, a.force_set.face(), fp, "    ");
  out << "  span form:\n";
  write_span(out, a.force_set.span(), fp, "    ");

  out << "\nHybrid position/force control:\n";
  out << "  position, both senses: " << basis_names(a.hybrid.position_bidirectional, dq, "+-") << "\n";
  Matrix one_sense;
  for (const auto& m : a.hybrid.position_unidirectional) one_sense.insert(one_sense.end(), m.begin(), m.end());
  out << "  position, one sense:   " << basis_names(one_sense, dq, "+") << "\n";
  out << "  force, both senses:    " << basis_names(a.hybrid.force_bidirectional, fp, "+-") << "\n";
  out << "  force, one sense:      " << basis_names(a.hybrid.force_unidirectional, fp, "+") << "\n";
}

}  // namespace polycone
