#pragma once
// An output that appears whole or not at all: a file is written under a temporary name in
// its folder and renamed onto OUT only when the run has finished, so that a failure, a
// limit or Ctrl-C while a large answer is written leaves OUT as it was (FORMATS.md 6).
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>

namespace polycone::cli {

/// An output file that cannot be opened or written (exit code 2: the user can fix the path).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  /// OUT: a path, or "" / "-" for the standard output (written as it comes: a stream has no
  /// rename, so a stop requested before is refused here with Interrupted).
  /// A regular file, or one that does not exist yet, goes through a temporary file
  /// ".NAME.polycone-PID-N" beside it; a device or a FIFO (`-o /dev/null`) is written in
  /// place. A symbolic link is followed, and its target replaced.
  /// @throws OutputError "OUT: cannot open for writing: reason".
  explicit OutputFile(const std::string& path);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Removes the temporary file unless commit() succeeded.
  ~OutputFile();

  /// Where to write: the temporary file (or the device), or std::cout.
  std::ostream& stream();

  /// Finishes: @throws Interrupted when a stop was requested (Ctrl-C, SIGTERM) while the
  /// answer was written, removing the temporary file; OutputError when writing failed.
  /// Otherwise renames the temporary file onto OUT (or flushes the standard output).
  void commit();

 private:
  std::string path_;       ///< OUT as given
  std::string target_;     ///< the file replaced (a link's target)
  std::string temporary_;  ///< empty: written in place, or to stdout
  bool to_stdout_ = false;
  bool committed_ = false;
  std::ofstream file_;
};

/// Whether OUT names the standard output: "" or "-".
inline bool is_stdout(const std::string& path) { return path.empty() || path == "-"; }

/// Writes text to OUT through an OutputFile (stdout for "" or "-").
void write_output(const std::string& path, const std::string& text);

}  // namespace polycone::cli
