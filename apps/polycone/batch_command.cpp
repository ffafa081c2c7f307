// `polycone batch [FILE] [--threads N] [-o OUT]`: a stream of questions, one JSON object per
// line, answered by one JSON report per line, in order (docs/FORMATS.md section 11). The
// questions are io's (polycone/io/questions.hpp); this file reads the lines, answers them in
// parallel and writes the reports in order. Blank lines are skipped. The exit code is the
// largest of the lines' (0 when every line is answered).
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/core/errors.hpp"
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
  std::size_t threads = args.threads ? args.threads : std::thread::hardware_concurrency();
  threads = std::max<std::size_t>(threads, 1);
  std::ostringstream all;
  int code = kExitOk;
  std::size_t line_number = 0;
  // Chunks of lines: answered in parallel, written in order, so the memory stays bounded.
  constexpr std::size_t kChunk = 1024;
  std::string line;
  bool more = true;
  while (more) {
    std::vector<std::pair<std::size_t, std::string>> chunk;
    while (chunk.size() < kChunk && (more = static_cast<bool>(std::getline(*in, line)))) {
      ++line_number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      chunk.emplace_back(line_number, line);
    }
    std::vector<io::BatchLine> results(chunk.size());
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_lock;
    const auto work = [&] {
      try {
        for (std::size_t k = next++; k < chunk.size(); k = next++)
          results[k] = io::answer_batch_line(chunk[k].first, chunk[k].second, source, o);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_lock);
        if (!error) error = std::current_exception();
        next = chunk.size();
      }
    };
    const std::size_t t = std::min(threads, std::max<std::size_t>(chunk.size(), 1));
    std::vector<std::thread> pool;
    for (std::size_t i = 1; i < t; ++i) pool.emplace_back(work);
    work();
    for (std::thread& th : pool) th.join();
    if (error) std::rethrow_exception(error);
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
