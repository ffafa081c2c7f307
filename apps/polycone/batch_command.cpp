// `polycone batch [FILE] [--threads N] [-o OUT]`: a stream of questions, one JSON object per
// line, answered by one JSON report per line, in order (docs/FORMATS.md section 11). The
// questions are io's (polycone/io/questions.hpp); this file reads the lines, answers them in
// parallel and writes the reports in order. Blank lines are skipped. The exit code is the
// largest of the lines' (0 when every line is answered).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "option_spelling.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/core/parallel.hpp"
#include "polycone/io/questions.hpp"

namespace polycone::cli {
namespace {

struct BatchArgs {
  std::string file = "-";
  std::string output;
  std::size_t threads = 0;
  std::size_t max_pieces = AnalysisOptions{}.max_pieces;
};

int run_batch(const BatchArgs& args) {
  check_outputs({{"-o", args.output}});
  std::ifstream file;
  std::istream* in = &std::cin;
  const std::string source = args.file == "-" ? kStdinName : args.file;
  if (args.file != "-") {
    std::error_code ec;
    if (std::filesystem::is_directory(args.file, ec))
      throw ParseError(args.file, 0, "cannot read: is a directory");
    file.open(args.file, std::ios::binary);
    if (!file) {
      const int error = errno;
      throw ParseError(args.file, 0, std::string("cannot open: ") + std::strerror(error));
    }
    in = &file;
  }
  AnalysisOptions o;
  o.max_pieces = args.max_pieces;
  std::ostringstream all;
  int code = kExitOk;
  std::size_t line_number = 0;
  // Chunks of lines: answered in parallel, written in order, so the memory stays bounded.
  constexpr std::size_t kChunk = 1024;
  std::string line;
  bool more = true;
  const ProgressStage progress("batch: lines");  // lines answered (budget.hpp), of unknown
  while (more) {
    std::vector<std::pair<std::size_t, std::string>> chunk;
    while (chunk.size() < kChunk && (more = static_cast<bool>(std::getline(*in, line)))) {
      ++line_number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      chunk.emplace_back(line_number, line);
    }
    std::vector<io::BatchLine> results(chunk.size());
    parallel_for(chunk.size(), args.threads, [&](std::size_t k, std::size_t) {
      results[k] = io::answer_batch_line(chunk[k].first, chunk[k].second, source, o, cli_spelling);
      progress.add();
    });
    for (const io::BatchLine& r : results) {
      all << r.text << '\n';
      code = std::max(code, r.exit);
    }
    if (args.output.empty() || args.output == "-") {  // stream to stdout chunk by chunk
      std::cout << all.str() << std::flush;
      all.str("");
    }
  }
  if (!args.output.empty() && args.output != "-") write_output(args.output, all.str());
  return code;
}

}  // namespace

Command add_batch_command(CLI::App& parent) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* app = parent.add_subcommand(
      "batch",
      "Answer a stream of questions, one JSON object per line (a scene, or {\"question\": "
      "\"analyze|form_closure|force_closure|quality|resists|grasp|assembly\", ...}), with one "
      "JSON report per line, in order; lines are answered in parallel.");
  app->add_option("FILE", args->file, "JSON lines (-, the default: the standard input)");
  app->add_option("-o,--output", args->output, "Write the reports to OUT (-: stdout)")
      ->option_text("OUT");
  app->add_option("--threads", args->threads, "Worker threads (0, the default: one per core)")
      ->check(CLI::Range(std::size_t(0), std::size_t(1024)));
  add_max_pieces_option(app, args->max_pieces,
                        "Largest number of partial pieces of one line's \"any\" contacts");
  return {app, [args] { return run_batch(*args); }};
}

}  // namespace polycone::cli
