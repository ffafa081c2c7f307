#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "polycone/core/budget.hpp"

namespace polycone::cli {

// In front of std::cout's or std::cerr's buffer: each write first erases the progress line,
// under the line's lock, so that the reporter never draws in the middle of it.
class ProgressLine::Guard : public std::streambuf {
 public:
  Guard(ProgressLine& line, std::streambuf* inner, bool terminal)
      : line_(line), inner_(inner), terminal_(terminal) {}

 protected:
  int overflow(int c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return sync() == 0 ? 0 : c;
    const std::lock_guard<std::mutex> lock(line_.lock_);
    line_.erase_locked();
    const int written = inner_->sputc(traits_type::to_char_type(c));
    if (terminal_) line_.at_line_start_ = traits_type::to_char_type(c) == '\n';
    return written;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n <= 0) return 0;
    const std::lock_guard<std::mutex> lock(line_.lock_);
    line_.erase_locked();
    const std::streamsize written = inner_->sputn(s, n);
    if (terminal_) line_.at_line_start_ = s[n - 1] == '\n';
    return written;
  }
  int sync() override { return inner_->pubsync(); }

 private:
  ProgressLine& line_;
  std::streambuf* inner_;
  bool terminal_;
};

std::string ProgressLine::text(const char* stage, unsigned long long done,
                               unsigned long long expected, double seconds) {
  std::string line = "polycone: ";
  line += stage != nullptr ? stage : "working";
  char numbers[96];
  if (stage == nullptr) {
    numbers[0] = '\0';
  } else if (expected > 0) {
    const unsigned long long shown = done < expected ? done : expected;
    std::snprintf(numbers, sizeof numbers, " %llu/%llu (%llu%%)", shown, expected,
                  shown * 100 / expected);
  } else {
    std::snprintf(numbers, sizeof numbers, " %llu", done);
  }
  line += numbers;
  char elapsed[48];
  std::snprintf(elapsed, sizeof elapsed, ", %.1f s", seconds);
  line += elapsed;
  return line;
}

ProgressLine::ProgressLine() = default;
ProgressLine::~ProgressLine() { stop(); }

void ProgressLine::start(bool quiet) {
  if (quiet || isatty(STDERR_FILENO) == 0) return;
  started_ = std::chrono::steady_clock::now();
  err_ = std::cerr.rdbuf();
  err_guard_ = std::make_unique<Guard>(*this, err_, true);
  std::cerr.rdbuf(err_guard_.get());
  if (isatty(STDOUT_FILENO) != 0) {
    out_saved_ = std::cout.rdbuf();
    out_guard_ = std::make_unique<Guard>(*this, out_saved_, true);
    std::cout.rdbuf(out_guard_.get());
  }
  reporter_ = std::thread([this] { run(); });
}

void ProgressLine::stop() {
  if (!reporter_.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(lock_);
    stopping_ = true;
  }
  wake_.notify_all();
  reporter_.join();
  std::cout.flush();
  const std::lock_guard<std::mutex> lock(lock_);
  erase_locked();
  if (out_guard_) std::cout.rdbuf(out_saved_);
  std::cerr.rdbuf(err_);
}

void ProgressLine::erase_locked() {
  if (!shown_) return;
  std::string blank = "\r";
  blank.append(shown_width_, ' ');
  blank += '\r';
  err_->sputn(blank.data(), static_cast<std::streamsize>(blank.size()));
  err_->pubsync();
  shown_ = false;
}

void ProgressLine::run() {
  using namespace std::chrono_literals;
  std::unique_lock<std::mutex> lock(lock_);
  while (!stopping_) {
    wake_.wait_for(lock, 250ms);
    if (stopping_) break;
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started_;
    if (elapsed < 1s || !at_line_start_) continue;
    const Progress p = Budget::process().progress();
    std::string line = "\r" + text(p.stage, p.done, p.expected, elapsed.count());
    const std::size_t width = line.size() - 1;
    if (width < shown_width_ && shown_) line.append(shown_width_ - width, ' ');
    err_->sputn(line.data(), static_cast<std::streamsize>(line.size()));
    err_->pubsync();
    shown_ = true;
    shown_width_ = std::max(width, shown_width_);
  }
}

}  // namespace polycone::cli
