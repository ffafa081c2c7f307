// `polycone quality SCENE [--json] [-o OUT]`: the Ferrari-Canny epsilon of the scene's grasp
// (CONVENTIONS.md 6, analysis/quality.hpp), beside the exact force-closure verdict it must
// agree with. A report, not a yes/no test: exit code 0 whether or not the grasp closes.
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/analysis/quality.hpp"

namespace polycone::cli {
namespace {

struct QualityArgs {
  std::string file;
  std::string output;
  bool json = false;
  std::string friction_model = "coulomb";
  AnalysisOptions options;
};

std::string shown(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

Json json_doubles(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(x);
  return a;
}

std::string doubles_text(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + shown(x);
  return "[" + s + "]";
}

// The verdict first (the Coulomb model may refine the pyramids), then the hull of the
// pyramids that decided it, whose own exact verdict must be the same.
struct Measured {
  ForceClosure fc;
  GraspQuality q;
};

Measured measure(const Scene& scene, const AnalysisOptions& options) {
  Measured m;
  m.fc = force_closure(scene, options);
  QualityOptions qo;
  qo.analysis = options;
  qo.edges = m.fc.contact_edges;
  m.q = epsilon_quality(scene, qo);
  if (m.fc.determined && m.q.closed != m.fc.closed)
    throw std::logic_error("the quality's hull and force closure disagree on closure");
  return m;
}

Json report_json(const Scene& scene, const Measured& m) {
  const ForceClosure& fc = m.fc;
  const GraspQuality& q = m.q;
  Json quality{{"epsilon", q.epsilon},
               {"closed", q.closed},
               {"epsilon_squared", json_number(q.epsilon_squared)},
               {"exact", q.exact},
               {"error_bound", q.error_bound},
               {"weakest_direction", json_doubles(q.weakest_direction)},
               {"weakest_facet", json_vector(q.weakest_facet)},
               {"weakest_choice", q.weakest_choice},
               {"centroid", json_vector(q.centroid)},
               {"torque_scale", q.torque_scale},
               {"torque_scale_squared", json_number(q.torque_scale_squared)},
               {"facets", q.facets},
               {"wrenches", q.wrenches},
               {"choices", q.choices},
               {"friction_edges", fc.contact_edges}};
  Json j{{"polycone", 1},
         {"name", scene.name},
         {"space", scene.space == Space::planar ? "planar" : "spatial"},
         {"dof", dof(scene.space)}};
  j["force_closure"] = fc.determined ? Json(fc.closed) : Json(nullptr);
  j["force_closure_decided_by"] = fc.decided_by;
  j["quality"] = quality;
  return j;
}

int run_quality(QualityArgs& args) {
  check_outputs({{"-o", args.output}});
  const Scene scene = io::scene_with_contacts(read_scene_input(args.file));
  args.options.friction_model = args.friction_model == "pyramid"
                                    ? AnalysisOptions::FrictionModel::pyramid
                                    : AnalysisOptions::FrictionModel::coulomb;
  const Measured m = measure(scene, args.options);
  const ForceClosure& fc = m.fc;
  const GraspQuality& q = m.q;
  std::ostringstream out;
  if (args.json) {
    out << report_json(scene, m).dump(2) << '\n';
  } else {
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
      for (std::size_t k : q.weakest_choice) c += (c.empty() ? "" : " ") + std::to_string(k);
      out << "weakest choice     (" << c << ") of the \"any\" contacts' normals, of " << q.choices
          << " computed\n";
    }
    out << "centroid           (" << to_text(q.centroid) << ")\n";
    out << "torque scale       " << shown(q.torque_scale) << "   (squared "
        << q.torque_scale_squared.get_str() << ")\n";
  }
  write_output(args.output, out.str());
  return kExitOk;
}

}  // namespace

Json quality_json(const Scene& scene, const AnalysisOptions& options) {
  return report_json(scene, measure(scene, options));
}

Command add_quality_command(CLI::App& parent) {
  auto args = std::make_shared<QualityArgs>();
  CLI::App* app = parent.add_subcommand(
      "quality",
      "The Ferrari-Canny epsilon of a scene's grasp: the radius of the largest ball about the "
      "origin inside the convex hull of the contacts' unit wrenches (moments about the "
      "centroid divided by the torque scale), from the exact hull; 0 when not force-closed.");
  app->add_option("SCENE", args->file,
                  "Scene file (JSON, \"polycone\": 1); - reads the standard input")
      ->required();
  app->add_flag("--json", args->json, "Write a JSON report instead of the text one");
  app->add_option("-o,--output", args->output, "Write to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_option("--friction-model", args->friction_model,
                  "Spatial friction: coulomb (the pyramids refined until force closure is "
                  "decided for the true cones) or pyramid (the scene's inscribed pyramids)")
      ->capture_default_str()
      ->check(CLI::IsMember({"coulomb", "pyramid"}));
  app->add_option("--max-friction-edges", args->options.max_friction_edges,
                  "Coulomb model: the most pyramid edges per contact the refinement may use")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(3), std::size_t(1) << 16));
  add_max_pieces_option(app, args->options.max_pieces,
                        "Largest number of choices of the \"any\" contacts' normals (one hull "
                        "each); past it, stop with exit code 3");
  return {app, [args] { return run_quality(*args); }};
}

}  // namespace polycone::cli
