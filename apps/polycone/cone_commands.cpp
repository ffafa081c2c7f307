// `polycone dual`, `intersect`, `sum`, `project` and `info`: the paper's constructions on
// cones given as homogeneous cdd files (section 3.4: DUAL, eq. 21-22, elimination).
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/info_report.hpp"

namespace polycone::cli {
namespace {

struct FormArgs {
  std::vector<std::string> files;
  std::string output;  // empty: stdout
  bool minimal = false;
};

void add_output_options(CLI::App* app, FormArgs& args) {
  app->add_option("-o,--output", args.output,
                  "Write the result to OUT instead of stdout (-: stdout)")
      ->option_text("OUT");
  app->add_flag("--minimal", args.minimal,
                "Write the minimal form (one vector per extreme ray or facet, plus a basis of "
                "the lines or equalities), computing it by conversion");
}

// Writes whichever form the cone stores (the raw result of the construction), or the
// minimal one; `face` says which form the command writes.
void write_result(const Cone& c, bool face, const FormArgs& args) {
  if (face) {
    write_cone_form(args.minimal || c.stored_face() == nullptr ? c.face() : *c.stored_face(),
                    args.output);
  } else {
    write_cone_form(args.minimal || c.stored_span() == nullptr ? c.span() : *c.stored_span(),
                    args.output);
  }
}

// ---- dual ----

int run_dual(const FormArgs& args) {
  check_outputs({{"-o", args.output}});
  const ConeFile in = read_cone_file(args.files.front());
  // DUAL: face{a}* = span{a} and span{u}* = face{u}, the same vectors (eq. 18-19).
  write_result(in.cone.polar(), in.representation == io::Representation::V, args);
  return kExitOk;
}

// ---- intersect, sum ----

int run_binary(const FormArgs& args, bool intersect) {
  require_stdin_once(args.files);
  check_outputs({{"-o", args.output}});
  const ConeFile a = read_cone_file(args.files[0]);
  const ConeFile b = read_cone_file(args.files[1]);
  require_same_dimension(a, b);
  if (intersect) {
    write_result(intersection(a.cone, b.cone), /*face=*/true, args);  // eq. (21)
  } else {
    write_result(convex_sum(a.cone, b.cone), /*face=*/false, args);  // eq. (22)
  }
  return kExitOk;
}

Command add_binary_command(CLI::App& parent, bool intersect) {
  auto args = std::make_shared<FormArgs>();
  CLI::App* app =
      intersect
          ? parent.add_subcommand("intersect",
                                  "The intersection A n B of two cones (eq. 21), written as "
                                  "an H file (face form): the rows of both.")
          : parent.add_subcommand("sum",
                                  "The convex sum A + B of two cones (eq. 22), written as a V "
                                  "file (span form): the vectors of both.");
  app->add_option("A B", args->files,
                  "The two cones, homogeneous cdd files of one dimension (one may be -, the "
                  "standard input)")
      ->required()
      ->expected(2);
  add_output_options(app, *args);
  return {app, [args, intersect] { return run_binary(*args, intersect); }};
}

// ---- project ----

struct ProjectArgs {
  FormArgs form;
  std::string coordinates;
  bool face = false;
};

// The 0-based indices of `text` (separated by blanks or commas), each in range and once.
std::vector<std::size_t> parse_coordinates(const std::string& text, const ConeFile& in) {
  const std::size_t dim = in.cone.ambient_dim();
  std::vector<std::size_t> coordinates;
  std::vector<bool> seen(dim, false);
  std::string item;
  const auto flush = [&] {
    if (item.empty()) return;
    if (item.find_first_not_of("0123456789") != std::string::npos || item.size() > 9) {
      throw InputError("--coords: '" + item +
                       "' is not a coordinate index (expected 0-based integers such as \"0 2\")");
    }
    const std::size_t k = std::stoul(item);
    if (k >= dim) {
      throw InputError(
          "--coords: coordinate " + item + " is out of range: " + in.path + " is a cone in R^" +
          std::to_string(dim) +
          (dim == 0 ? ", with no coordinates" : ", coordinates 0.." + std::to_string(dim - 1)));
    }
    if (seen[k]) throw InputError("--coords: coordinate " + item + " is repeated");
    seen[k] = true;
    coordinates.push_back(k);
    item.clear();
  };
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == ',') {
      flush();
    } else {
      item += c;
    }
  }
  flush();
  if (coordinates.empty()) throw InputError("--coords: expected at least one coordinate index");
  return coordinates;
}

int run_project(const ProjectArgs& args) {
  check_outputs({{"-o", args.form.output}});
  const ConeFile in = read_cone_file(args.form.files.front());
  const Cone image = projection(in.cone, parse_coordinates(args.coordinates, in));
  write_result(image, args.face, args.form);
  return kExitOk;
}

// ---- info ----

struct InfoArgs {
  std::string file;
  bool json = false;
};

int run_info(const InfoArgs& args) {
  const ConeFile in = read_cone_file(args.file);
  std::ostringstream out;
  if (args.json)
    io::write_info_json(out, in.path, in.cone);
  else
    io::write_info_text(out, in.path, in.cone);
  print_text(out.str());
  return kExitOk;
}

}  // namespace

Command add_dual_command(CLI::App& parent) {
  auto args = std::make_shared<FormArgs>();
  CLI::App* app = parent.add_subcommand(
      "dual",
      "The polar cone (DUAL): an H file face{a_i} becomes the V file span{a_i} and a V file "
      "becomes an H file, the same vectors, with no conversion.");
  app->add_option("FILE", args->files, "The cone, a homogeneous cdd file (-: the standard input)")
      ->required()
      ->expected(1);
  add_output_options(app, *args);
  return {app, [args] { return run_dual(*args); }};
}

Command add_intersect_command(CLI::App& parent) { return add_binary_command(parent, true); }

Command add_sum_command(CLI::App& parent) { return add_binary_command(parent, false); }

Command add_project_command(CLI::App& parent) {
  auto args = std::make_shared<ProjectArgs>();
  CLI::App* app = parent.add_subcommand(
      "project",
      "The image of a cone under x -> (x_k for k in --coords): elimination of the other "
      "variables, written as a V file (span form), or an H file with --face.");
  app->add_option("FILE", args->form.files,
                  "The cone, a homogeneous cdd file (-: the standard input)")
      ->required()
      ->expected(1);
  app->add_option("--coords", args->coordinates,
                  "The coordinates kept, 0-based indices of the cone (the cdd columns after "
                  "the first), in the order wanted, e.g. \"0 2 5\"")
      ->required();
  app->add_flag("--face", args->face, "Write the face form (an H file), computed by conversion");
  add_output_options(app, args->form);
  return {app, [args] { return run_project(*args); }};
}

Command add_info_command(CLI::App& parent) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* app = parent.add_subcommand(
      "info",
      "Dimension, lineality dimension, pointedness, numbers of extreme rays and facets, and a "
      "relative-interior point of a cone.");
  app->add_option("FILE", args->file, "The cone, a homogeneous cdd file (-: the standard input)")
      ->required();
  app->add_flag("--json", args->json, "Print a JSON object instead of text");
  return {app, [args] { return run_info(*args); }};
}

}  // namespace polycone::cli
