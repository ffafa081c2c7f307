#pragma once
// The CLI's progress line: on stderr, only when stderr is a terminal, once the run has
// lasted one second. One line, rewritten in place with '\r' a few times a second by a
// reporter thread from the process budget's progress (budget.hpp): the stage, items done
// and expected, the percentage, the elapsed time. Anything the program writes to std::cout
// or std::cerr first erases the line (the reporter draws again only at the start of a
// line), and stop() erases it for good, so reports and messages read as without it.
// `--quiet` turns it off; when stderr is not a terminal nothing at all changes.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <streambuf>
#include <string>
#include <thread>

namespace polycone::cli {

class ProgressLine {
 public:
  ProgressLine();
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Starts the reporter when stderr is a terminal (and the line is not `quiet`).
  void start(bool quiet);
  /// Erases the line, stops the reporter and gives std::cout and std::cerr back their buffers.
  void stop();

  /// The text of the line for a stage with `done` of `expected` items (0: unknown) after
  /// `seconds`: "conversion 12/40 (30%) 3.2 s".
  static std::string text(const char* stage, unsigned long long done, unsigned long long expected,
                          double seconds);

 private:
  class Guard;  // the streambuf put in front of std::cout's and std::cerr's
  friend class Guard;

  void run();
  void erase_locked();

  std::mutex lock_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool shown_ = false;             // the line is on the terminal now
  std::size_t shown_width_ = 0;    // its length
  bool at_line_start_ = true;      // the last character written to a terminal was '\n'
  std::streambuf* err_ = nullptr;  // std::cerr's own buffer (the line is written to it)
  std::unique_ptr<Guard> out_guard_, err_guard_;
  std::streambuf* out_saved_ = nullptr;
  std::chrono::steady_clock::time_point started_;
  std::thread reporter_;
};

}  // namespace polycone::cli
