// The report of `polycone info` (info_report.hpp).
#include "polycone/io/info_report.hpp"

#include <ostream>

#include "json_writer.hpp"
#include "polycone/cone/operations.hpp"

namespace polycone::io {

void write_info_json(std::ostream& out, const std::string& file, const Cone& c) {
  using detail::Json;
  const SpanForm& span = c.span();
  const FaceForm& face = c.face();
  const std::size_t lineality = lineality_space(c).size();
  const Json j{{"file", file},
               {"ambient_dimension", c.ambient_dim()},
               {"dimension", dimension(c)},
               {"lineality_dimension", lineality},
               {"pointed", lineality == 0},
               {"extreme_rays", span.rays.size()},
               {"facets", face.inequalities.size()},
               {"implicit_equalities", face.equalities.size()},
               {"relative_interior_point", detail::json_integers(relative_interior_point(c))},
               {"cone", detail::json_cone(c)}};
  detail::write_json(out, j);
  out << '\n';
}

void write_info_text(std::ostream& out, const std::string& file, const Cone& c) {
  const std::size_t lineality = lineality_space(c).size();
  const Vector interior = relative_interior_point(c);
  std::string point;
  for (const Integer& x : interior) {
    if (!point.empty()) point += ' ';
    point += x.get_str();
  }
  out << file << ": a cone in R^" << c.ambient_dim() << '\n'
      << "dimension: " << dimension(c) << '\n'
      << "lineality dimension: " << lineality << '\n'
      << "pointed: " << (lineality == 0 ? "yes" : "no") << '\n'
      << "extreme rays: " << c.span().rays.size()
      << (lineality == 0 ? "" : " (modulo the lineality space)") << '\n'
      << "facets: " << c.face().inequalities.size() << '\n'
      << "implicit equalities: " << c.face().equalities.size() << '\n'
      << "relative interior point: " << (point.empty() ? "(empty)" : point) << '\n';
}

}  // namespace polycone::io
