// `polycone convert`: face form <-> span form of a cdd file (CONVENTIONS.md 4).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "benchmark.hpp"
#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "mpi_share.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/cone/float_verification.hpp"
#include "polycone/cone/subtree_search.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/cdd_file.hpp"

namespace polycone::cli {
namespace {

struct ConvertArgs {
  std::string file;
  std::string output;  // empty: stdout
  bool use_float = false;
  std::size_t max_rays = ConversionOptions{}.max_rays;
  bool benchmark = false;
  std::string method_name = "auto";
  ConversionMethod method = ConversionMethod::automatic;  // from method_name
  unsigned threads = 1;
};

// --float prints the double-precision answer only once it is verified exactly, in exact
// numbers (number type real when a double holds each exactly); when it cannot be, it says
// why on stderr and prints the exact answer (float_verification.hpp).
io::CddMatrix convert_float_verified(const ConvertArgs& args, const io::CddMatrix& input) {
  FloatOptions options;
  options.max_rays = args.max_rays;
  ConversionOptions exact;
  exact.max_rays = args.max_rays;
  exact.method = args.method;
  exact.threads = args.threads;
  FloatVerification check;
  io::CddMatrix out = polycone::io::convert_float_verified(input, options, exact, &check);
  if (!check.certified && !args.benchmark)
    std::cerr << "polycone: note: --float: printing the exact answer, the double-precision one "
                 "was not verified: "
              << check.failure << "\n";
  return out;
}

io::CddMatrix convert_unnamed(const ConvertArgs& args, const io::CddMatrix& input) {
  if (args.use_float) return convert_float_verified(args, input);
  ConversionOptions options;
  options.max_rays = args.max_rays;
  options.method = args.method;
  options.threads = args.threads;
  // Under mpirun: reverse search's tree shared among the ranks (mpi_convert.cpp).
  const std::unique_ptr<SubtreeDriver> driver = rank_subtree_driver();
  options.subtree_driver = driver.get();
  return convert(input, options);
}

// The library does not know which file a matrix came from; a message about the input
// (a V row with a negative first entry, say) must name it (CONVENTIONS.md 4, exit code 2).
io::CddMatrix convert_once(const ConvertArgs& args, const io::CddMatrix& input) {
  try {
    return convert_unnamed(args, input);
  } catch (const ParseError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(input_name(args.file) + ": " + e.what());
  }
}

// The output is written only once the conversion succeeded, and appears whole or not at
// all (output_file.hpp), so that a failed or interrupted run leaves an existing OUT untouched.
void write_result(const ConvertArgs& args, const io::CddMatrix& result) {
  OutputFile out(args.output);
  io::write_cdd(out.stream(), result);
  out.commit();
}

// A file with `maximize` or `minimize` is an LP, solved exactly and written as cddlib's scdd
// writes its answer (docs/FORMATS.md 4), instead of a conversion.
void solve_lp(const ConvertArgs& args, const io::CddMatrix& input) {
  const std::string where = input_name(args.file) + ":" + std::to_string(input.objective_line);
  const char* option = input.objective == io::CddObjective::maximize ? "maximize" : "minimize";
  if (args.benchmark || args.use_float) {
    throw InputError(where + ": option `" + option + "`: the file is an LP, which polycone " +
                     "solves exactly; " + (args.benchmark ? "--benchmark" : "--float") +
                     " is for conversions");
  }
  const io::CddLpResult result = io::solve_cdd_lp(input);
  std::ostringstream text;
  io::write_cdd_lp_result(text, input, result);
  write_output(args.output, text.str());
}

// What the conversion did, for --benchmark's note (the method chosen per instance).
std::string describe(const ConversionStats& st) {
  if (st.zero_by_lp) return "lp (the answer is {0} or the whole space, by Gordan's certificate)";
  if (st.simplicial) return "simplicial (independent rows: the answer in closed form)";
  if (st.reverse_search) {
    std::string s = "rs, " + std::to_string(st.bases) + " bases";
    if (st.redundant_rows_removed > 0)
      s = "redundancy removal (" + std::to_string(st.redundant_rows_removed) + " rows) + " + s;
    if (st.after_rays_limit) s += " (the dd's intermediate cones outgrew --max-rays)";
    return s;
  }
  std::string s = "dd";
  if (st.redundant_rows_removed > 0)
    s = "redundancy removal (" + std::to_string(st.redundant_rows_removed) + " rows) + dd";
  if (st.norm_order) s += " (rows by norm)";
  if (st.rival_order) s += " (rows as given, beside the first order)";
  return s + ", peak " + std::to_string(st.max_intermediate_rays) + " rays";
}

// Times the conversion alone, as the bench drivers do: reading the file, building the
// input cone, writing the output matrix and destroying the result are outside the timed
// region. Exact mode times to_span_form / to_face_form on the prebuilt cone; --float times
// convert_float whole (its conversion to doubles included).
// The input matrix is taken over: once the exact forms are built from it, it is released,
// so that the process holds what the drivers of the yardstick hold (input object, answer).
void print_benchmark(const ConvertArgs& args, io::CddMatrix input) {
  const bool h = input.representation == io::Representation::H;
  const bool hom = io::is_homogeneous(input);
  ConversionOptions options;
  options.max_rays = args.max_rays;
  options.method = args.method;
  options.threads = args.threads;
  ConversionStats stats;
  FaceForm face;
  SpanForm span;
  if (!args.use_float) {
    try {
      if (h)
        face = io::face_form_of(input);
      else
        span = io::span_form_of(input);
    } catch (const ParseError&) {
      throw;
    } catch (const InputError& e) {
      throw InputError(input_name(args.file) + ": " + e.what());
    }
    input.rows = {};
  }
  io::CddMatrix last;  // the first answer, for its counts
  const auto timed_conversion = [&](bool keep) {
    const auto start = std::chrono::steady_clock::now();
    double seconds = 0;
    if (args.use_float) {
      io::CddMatrix result = convert_once(args, input);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (keep) last = std::move(result);
    } else if (h) {
      SpanForm result = to_span_form(face, options, keep ? &stats : nullptr);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (keep) last = io::cdd_matrix_of(result, hom);
    } else {
      FaceForm result = to_face_form(span, options, keep ? &stats : nullptr);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (keep) last = io::cdd_matrix_of(result, hom);
    }
    return seconds;
  };
  const double first = timed_conversion(true);
  // `last` stays alive through the timing, as before: freeing it leaves a large free block
  // at the top of the heap, which malloc then returns to the system and maps again on
  // every repetition (page faults), a cost of the harness, not of the conversion.
  const OutputCounts counts = count_output(last);
  if (counts.n_vertices != 0) {
    std::cerr << "polycone: note: " << counts.n_vertices << " vertex rows in output\n";
  }
  if (!args.use_float) std::cerr << "polycone: note: method: " << describe(stats) << "\n";
  const BenchmarkTimes times = run_benchmark([&] { return timed_conversion(false); }, first,
                                             BenchmarkSettings::from_environment());
  const char* direction = h ? "HtoV" : "VtoH";
  std::cout << benchmark_line(args.file, direction, counts, times) << std::flush;
  if (!std::cout) throw OutputError("cannot write to the standard output");
}

// CLI::PositiveNumber would accept 2.5 and print the whole range of a double on error.
CLI::Validator positive_count() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || text.find_first_not_of('0') == std::string::npos) {
          return "expected a positive integer, found '" + text + "'";
        }
        return {};
      },
      "POSITIVE");
}

int convert_command(ConvertArgs& args) {
  args.method = args.method_name == "dd"   ? ConversionMethod::double_description
                : args.method_name == "rs" ? ConversionMethod::reverse_search
                                           : ConversionMethod::automatic;
  const Ranks ranks = mpi_ranks();
  if (ranks.size > 1 && args.benchmark)
    throw InputError(
        "--benchmark under mpirun: time the command instead (its repetitions "
        "would differ among the ranks)");
  check_outputs({{"-o", args.output}});
  io::CddReadOptions read_options;
  read_options.allow_objective = true;
  // Under mpirun the standard input reaches rank 0 only, which passes it on.
  io::CddMatrix input;
  if (ranks.size > 1 && args.file == "-") {
    std::istringstream text(broadcast_text(
        ranks.rank == 0 ? std::string(std::istreambuf_iterator<char>(std::cin), {}) : ""));
    input = io::read_cdd(text, kStdinName, read_options);
  } else {
    input = read_cdd_input(args.file, read_options);
  }
  if (input.objective != io::CddObjective::none) {
    if (ranks.rank == 0) solve_lp(args, input);
    return kExitOk;
  }
  if (args.benchmark) {
    print_benchmark(args, std::move(input));
  } else {
    const io::CddMatrix result = convert_once(args, input);
    if (ranks.rank == 0) write_result(args, result);  // the other ranks' answer is empty
  }
  return kExitOk;
}

// Under mpirun, rank 0 alone writes and reports; the others end quietly (an error of
// theirs in the shared search reaches rank 0, which reports it; one on the same input
// before it is rank 0's too).
int run_convert(ConvertArgs& args) {
  if (mpi_ranks().rank == 0) return convert_command(args);
  try {
    return convert_command(args);
  } catch (const std::exception&) {
    return kExitOk;
  }
}

}  // namespace

Command add_convert_command(CLI::App& parent) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* app = parent.add_subcommand(
      "convert",
      "Convert a cdd file between face form (H-representation, .ine) and span form "
      "(V-representation, .ext); the result is minimal and written in cdd format.");
  app->add_option("FILE", args->file,
                  "Input file in cddlib's .ine / .ext format; - reads the standard input")
      ->required();
  app->add_flag("--float", args->use_float,
                "Compute in double precision, and print the answer once verified exactly (else "
                "say why on stderr and print the exact answer)");
  CLI::Option* output = app->add_option("-o,--output", args->output,
                                        "Write the result to OUT instead of stdout (-: stdout)")
                            ->option_text("OUT");
  app->add_option("--max-rays", args->max_rays,
                  "Largest number of rays held at any step of the conversion; past it, stop "
                  "with exit code 3")
      ->capture_default_str()
      ->check(positive_count());
  app->add_option("--method", args->method_name,
                  "auto: exact LPs first where they pay (the cone {0} or the whole space at LP "
                  "cost, rows proved redundant dropped), then the double description, and "
                  "reverse search if its intermediate cones outgrow --max-rays; dd: the double "
                  "description alone; rs: reverse search alone (lrs's method: memory for the "
                  "answer only). All give the same answer")
      ->check(CLI::IsMember({"auto", "dd", "rs"}))
      ->option_text("auto|dd|rs (default auto)");
  app->add_option("--threads", args->threads,
                  "Threads for the conversion's adjacency tests (large steps only); the answer "
                  "is the same for every count")
      ->capture_default_str()
      ->check(CLI::Range(1u, 256u));
  app->add_flag("--benchmark", args->benchmark,
                "Time the conversion (env BENCH_TARGET, BENCH_LONG) and print one line "
                "'polycone FILE DIR N_OUT N_LIN MEDIAN_US MIN_US REPS' instead of the result")
      ->excludes(output);
  return {app, [args] { return run_convert(*args); }};
}

}  // namespace polycone::cli
