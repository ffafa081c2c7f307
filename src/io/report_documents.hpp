#pragma once
// Internal (not installed): the JSON documents of the reports, for the writers of their own files
// (*_report.cpp, which lay them out in polycone's layout) and for batch's questions
// (questions.cpp, which writes each on one line).
#include <string>
#include <vector>

#include "json_writer.hpp"
#include "polycone/analysis/analyze.hpp"
#include "polycone/analysis/resists.hpp"
#include "polycone/assembly/plan.hpp"
#include "polycone/io/assembly_report.hpp"
#include "polycone/io/fixtures_report.hpp"
#include "polycone/io/grasps_report.hpp"
#include "polycone/io/quality_report.hpp"
#include "polycone/synthesis/grasp_regions.hpp"

namespace polycone::io {

using detail::Json;

Json analysis_document(const Scene& scene, const Analysis& a);
Json quality_document(const Scene& scene, const QualityReport& r);
Json resists_document(const Resistance& r, const std::vector<Rational>& wrench,
                      const std::string& file);
Json grasps_document(const SynthesisScene& s, const synthesis::GraspSynthesis& g,
                     const std::vector<synthesis::GraspRegions>& regions = {});
Json fixtures_document(const FixtureScene& s, const synthesis::FixtureSynthesis& f);
Json assembly_document(const assembly::Assembly& a, const assembly::AssemblyPlan& plan,
                       const AssemblyReportOptions& options);

}  // namespace polycone::io
