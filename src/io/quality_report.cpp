// The report of `polycone quality` (quality_report.hpp).
#include "polycone/io/quality_report.hpp"

#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>

#include "report_documents.hpp"
#include "report_text.hpp"

namespace polycone::io {
namespace {

using detail::Json;

std::string shown(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

std::string doubles_text(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    if (!s.empty()) s += ' ';
    s += shown(x);
  }
  return "[" + s + "]";
}

using detail::rationals_text;

}  // namespace

QualityReport measure_quality(const Scene& scene, const QualityFrame& frame,
                              const AnalysisOptions& options) {
  QualityReport m;
  m.force_closure = force_closure(scene, options);
  QualityOptions qo;
  qo.frame = frame;
  qo.analysis = options;
  qo.edges = m.force_closure.contact_edges;
  m.quality = epsilon_quality(scene, qo);
  if (m.force_closure.determined && m.quality.closed != m.force_closure.closed)
    throw std::logic_error("the quality's hull and force closure disagree on closure");
  return m;
}

detail::Json quality_document(const Scene& scene, const QualityReport& r) {
  const ForceClosure& fc = r.force_closure;
  const GraspQuality& q = r.quality;
  Json doubles = Json::array();
  for (double x : q.weakest_direction) doubles.push_back(x);
  Json quality{{"epsilon", q.epsilon},
               {"closed", q.closed},
               {"epsilon_squared", detail::json_rational(q.epsilon_squared)},
               {"exact", q.exact},
               {"error_bound", q.error_bound},
               {"weakest_direction", doubles},
               {"weakest_facet", detail::json_rationals(q.weakest_facet)},
               {"weakest_choice", q.weakest_choice},
               {"centroid", detail::json_rationals(q.centroid)},
               {"torque_scale", q.torque_scale},
               {"torque_scale_squared", detail::json_rational(q.torque_scale_squared)},
               {"facets", q.facets},
               {"wrenches", q.wrenches},
               {"choices", q.choices},
               {"friction_edges", fc.contact_edges}};
  Json j{{"polycone", 1},
         {"name", scene.name},
         {"space", to_string(scene.space)},
         {"dof", dof(scene.space)}};
  j["force_closure"] = fc.determined ? Json(fc.closed) : Json(nullptr);
  j["force_closure_decided_by"] = fc.decided_by;
  j["quality"] = quality;
  return j;
}

void write_quality_json(std::ostream& out, const Scene& scene, const QualityReport& r) {
  detail::write_json(out, quality_document(scene, r), detail::JsonLayout::expanded);
  out << '\n';
}

void write_quality_text(std::ostream& out, const QualityReport& r) {
  const ForceClosure& fc = r.force_closure;
  const GraspQuality& q = r.quality;
  out << "force closure      " << (fc.determined ? (fc.closed ? "yes" : "no") : "undetermined")
      << "   (" << fc.decided_by << ")\n";
  out << "epsilon            " << shown(q.epsilon);
  if (q.closed)
    out << "   (epsilon^2 = " << q.epsilon_squared.get_str()
        << (q.exact ? ", exact)"
                    : ", of unit normals rounded to 2^-40; within about " + shown(q.error_bound) +
                          " of the true value)");
  out << "\n";
  if (q.closed) {
    out << "weakest direction  " << doubles_text(q.weakest_direction)
        << "   (unit, in [f; m / torque scale]; the wrench hardest to resist is its "
           "negative)\n";
    out << "hull               " << q.facets << " facets of " << q.wrenches << " unit wrenches\n";
  }
  if (!q.weakest_choice.empty()) {
    std::string c;
    for (std::size_t k : q.weakest_choice) {
      if (!c.empty()) c += ' ';
      c += std::to_string(k);
    }
    out << "weakest choice     (" << c << ") of the \"any\" contacts' normals, of " << q.choices
        << " computed\n";
  }
  out << "centroid           (" << rationals_text(q.centroid) << ")\n";
  out << "torque scale       " << shown(q.torque_scale) << "   (squared "
      << q.torque_scale_squared.get_str() << ")\n";
}

}  // namespace polycone::io
