#include "output_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::cli {
namespace {

namespace fs = std::filesystem;

// ".NAME.polycone-PID-N" in NAME's folder: on the same file system, so rename() is atomic.
std::string temporary_beside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + target.filename().string() + ".polycone-" +
                           std::to_string(getpid()) + "-" + std::to_string(counter++);
  return (target.parent_path() / name).string();
}

void check_stop() {
  if (stop_requested())
    throw Interrupted("the output was interrupted before it was written whole; no answer");
}

}  // namespace

OutputFile::OutputFile(const std::string& path) : path_(path), to_stdout_(is_stdout(path)) {
  if (to_stdout_) {
    check_stop();  // a stream cannot be taken back: nothing is written after a stop
    return;
  }
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(target, ec)) {
    const fs::path resolved = fs::weakly_canonical(target, ec);
    if (!ec) target = resolved;
  }
  target_ = target.string();
  const fs::file_status status = fs::status(target, ec);
  const bool in_place = fs::exists(status) && !fs::is_regular_file(status);
  if (!in_place) temporary_ = temporary_beside(target);
  file_.open(in_place ? target_ : temporary_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    const int error = errno;
    temporary_.clear();  // nothing was created
    throw OutputError(path_ + ": cannot open for writing: " + std::strerror(error));
  }
  if (!temporary_.empty() && fs::exists(status))  // the replaced file's permissions stay
    fs::permissions(temporary_, status.permissions(), ec);
}

OutputFile::~OutputFile() {
  if (committed_ || temporary_.empty()) return;
  file_.close();
  std::remove(temporary_.c_str());
}

std::ostream& OutputFile::stream() { return to_stdout_ ? std::cout : file_; }

void OutputFile::commit() {
  if (to_stdout_) {
    std::cout.flush();
    if (!std::cout) throw OutputError("cannot write to the standard output");
    committed_ = true;
    return;
  }
  file_.close();
  if (!file_) throw OutputError(path_ + ": cannot write");
  check_stop();  // the destructor removes the temporary file
  if (!temporary_.empty() && std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    throw OutputError(path_ + ": cannot write: " + std::strerror(error));
  }
  committed_ = true;
}

void write_output(const std::string& path, const std::string& text) {
  OutputFile out(path);
  out.stream() << text;
  out.commit();
}

}  // namespace polycone::cli
