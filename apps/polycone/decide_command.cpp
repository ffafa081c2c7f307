// `polycone test nonzero|contains|subset|equal`: the paper's decision procedures (section
// 4) with their certificates. Exit code 0 for "yes", 1 for "no" (CONVENTIONS.md 4).
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/io/decisions_report.hpp"

namespace polycone::cli {
namespace {

enum class Test { nonzero, contains, subset, equal, resists };

struct TestArgs {
  Test test = Test::nonzero;
  std::vector<std::string> files;
  std::string vector;  // contains only
  std::string method = "auto";
  bool json = false;
  ResistsArgs resists;  // resists only
  std::string friction_model = "coulomb";
};

const char* test_name(Test t) {
  switch (t) {
    case Test::nonzero:
      return "nonzero";
    case Test::contains:
      return "contains";
    case Test::subset:
      return "subset";
    case Test::equal:
      return "equal";
    case Test::resists:
      return "resists";
  }
  return "";
}

// Prints the report of the test (io/decisions_report.hpp) and returns its exit code.
template <class Write>
int print_report(const TestArgs& args, const std::vector<std::string>& names, bool yes,
                 Write&& write) {
  const io::DecisionHeader header{test_name(args.test), args.files, args.method, names};
  std::ostringstream out;
  write(out, header, args.json ? io::ReportFormat::json : io::ReportFormat::text);
  print_text(out.str());
  return yes ? kExitOk : kExitNo;
}

int run_test(TestArgs& args) {
  if (args.test == Test::resists) {
    args.resists.json = args.json;
    args.resists.options.friction_model = args.friction_model == "pyramid"
                                              ? AnalysisOptions::FrictionModel::pyramid
                                              : AnalysisOptions::FrictionModel::coulomb;
    return run_resists_test(args.resists);
  }
  const Method method = method_of(args.method);
  require_stdin_once(args.files);
  const ConeFile first = read_cone_file(args.files.front());
  switch (args.test) {
    case Test::nonzero: {
      const NonzeroResult r = is_nonzero(first.cone, method);
      return print_report(args, {first.path}, r.nonzero, [&](auto& out, const auto& h, auto f) {
        io::write_nonzero_report(out, h, r, f);
      });
    }
    case Test::contains: {
      const std::vector<Rational> r =
          parse_vector(args.vector, first.cone.ambient_dim(), "--vector", first.path);
      // Membership is invariant under positive scaling: decide it for a primitive integer r.
      const Vector scaled = primitive_integer_vector(r);
      const ElementResult e = contains(first.cone, scaled, method);
      return print_report(args, {first.path}, e.contains, [&](auto& out, const auto& h, auto f) {
        io::write_contains_report(out, h, r, scaled, e, f);
      });
    }
    case Test::subset:
    case Test::equal:
    case Test::resists:
      break;
  }
  const ConeFile second = read_cone_file(args.files.back());
  require_same_dimension(first, second);
  const std::vector<std::string> names = {first.path, second.path};
  if (args.test == Test::subset) {
    const SubsetResult r = is_subset(first.cone, second.cone, method);
    return print_report(args, names, r.subset, [&](auto& out, const auto& h, auto f) {
      io::write_subset_report(out, h, r, f);
    });
  }
  const EqualResult r = equals(first.cone, second.cone, method);
  return print_report(args, names, r.equal, [&](auto& out, const auto& h, auto f) {
    io::write_equal_report(out, h, r, f);
  });
}

CLI::App* add_test(CLI::App* parent, Test test, const std::string& description,
                   std::shared_ptr<TestArgs>& args) {
  CLI::App* app = parent->add_subcommand(test_name(test), description);
  const bool two = test == Test::subset || test == Test::equal;
  app->add_option(two ? "A B" : "FILE", args->files,
                  two ? "The two cones, homogeneous cdd files of one dimension (one may be "
                        "-, the standard input)"
                      : "The cone, a homogeneous cdd file (-: the standard input)")
      ->required()
      ->expected(two ? 2 : 1);
  app->add_option("--method", args->method,
                  "auto or lp: read the answer off the form the file gives where it can, else "
                  "solve a small exact LP; conversion: the paper's route, converting to the "
                  "form that answers")
      ->check(CLI::IsMember({"auto", "lp", "conversion"}))
      ->capture_default_str();
  app->add_flag("--json", args->json, "Print a JSON object instead of text");
  app->parse_complete_callback([args, test] { args->test = test; });
  return app;
}

}  // namespace

Command add_test_command(CLI::App& parent) {
  auto args = std::make_shared<TestArgs>();
  CLI::App* app = parent.add_subcommand(
      "test",
      "Decide a question about cones and print the answer with its certificate: exit code 0 "
      "for yes, 1 for no.");
  app->require_subcommand(1);
  add_test(app, Test::nonzero, "Does the cone hold an element other than 0? (NONZERO)", args);
  CLI::App* contains_app =
      add_test(app, Test::contains, "Is the vector given by --vector in the cone? (ELEMENT)", args);
  contains_app
      ->add_option("--vector", args->vector,
                   "The vector, one number per coordinate (integers, p/q or decimals), e.g. "
                   "\"1 -2 3/4\"")
      ->required();
  add_test(app, Test::subset, "Is the cone A contained in the cone B? (SUBSET)", args);
  add_test(app, Test::equal, "Are the cones A and B equal? (two SUBSET tests)", args);
  CLI::App* resists_app = app->add_subcommand(
      "resists",
      "Do the scene's contacts resist the external wrench given by --wrench (moments about the "
      "scene's origin)? Yes: the contact force multipliers; no: a separating twist");
  resists_app
      ->add_option("SCENE", args->resists.scene,
                   "Scene file (JSON, \"polycone\": 1); - reads the standard input")
      ->required();
  resists_app
      ->add_option("--wrench", args->resists.wrench,
                   "The applied wrench [f; m]: 3 numbers (fx fy m) for a planar scene, 6 (fx fy "
                   "fz mx my mz) for a spatial one, e.g. \"0 -1 0\"")
      ->required();
  resists_app->add_flag("--json", args->json, "Print a JSON object instead of text");
  resists_app
      ->add_option("--friction-model", args->friction_model,
                   "Spatial friction: coulomb (a no is refined until it holds for the true "
                   "cones) or pyramid (the inscribed pyramids alone)")
      ->capture_default_str()
      ->check(CLI::IsMember({"coulomb", "pyramid"}));
  resists_app
      ->add_option("--max-friction-edges", args->resists.options.max_friction_edges,
                   "Coulomb model: the most pyramid edges per contact the refinement may use")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(3), std::size_t(1) << 16));
  add_max_pieces_option(resists_app, args->resists.options.max_pieces,
                        "Largest number of choices of the \"any\" contacts' normals (one LP "
                        "each); past it, stop with exit code 3");
  resists_app->parse_complete_callback([args] { args->test = Test::resists; });
  return {app, [args] { return run_test(*args); }};
}

}  // namespace polycone::cli
