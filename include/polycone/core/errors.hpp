#pragma once
// Errors thrown by polycone.
//
// A caller's mistake (bad file, wrong dimension, NaN) throws InputError, derived from
// std::invalid_argument; the CLI maps it to exit code 2. A resource limit reached on a
// correct input throws LimitError; the CLI maps it to exit code 3. "Not closed" or
// "infeasible" is never an error: it is a value in a result.
//
// Option keys: a message that names an option (a limit to raise, a bad argument) marks it
// with option_key("max_modes"), the name of the C++ options field. The error keeps the
// marked message: what() spells each key the C++ way (`max_modes`, `fingers=5`), and each
// front end spells them its own way with spelt() (the CLI `--max-modes`, Python
// `max_modes=`); option_keys() lists them.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace polycone {

/// The option `key` (a C++ options field's name) marked inside an error message, with the
/// value or placeholder `argument` the message gives it ("" for none).
std::string option_key(std::string_view key, std::string_view argument = {});

/// How a front end spells an option key and its argument.
using OptionSpelling = std::function<std::string(std::string_view key, std::string_view argument)>;

/// The C++ spelling: `key`, or `key=argument`.
std::string cpp_spelling(std::string_view key, std::string_view argument);

/// A message with marked option keys (the base of InputError and LimitError).
class OptionKeys {
 public:
  /// The keys the message marks, in order.
  std::vector<std::string> option_keys() const;
  /// The message with each key spelt by `spelling`.
  std::string spelt(const OptionSpelling& spelling) const;
  /// The message as marked (to build another error's message from this one's).
  const std::string& marked_message() const noexcept { return marked_; }

 protected:
  explicit OptionKeys(std::string marked) : marked_(std::move(marked)) {}
  static std::string cpp_message(const std::string& marked);

 private:
  std::string marked_;
};

/// The message of `e` spelt by `spelling` when it carries option keys, else e.what().
std::string spelt_message(const std::exception& e, const OptionSpelling& spelling);

/// Bad input: a wrong dimension, a non-finite number, a malformed file. Exit code 2.
class InputError : public std::invalid_argument, public OptionKeys {
 public:
  explicit InputError(const std::string& message)
      : std::invalid_argument(cpp_message(message)), OptionKeys(message) {}
  explicit InputError(const char* message) : InputError(std::string(message)) {}
};

/// A malformed file. The message reads "FILE:LINE: what is wrong" (LINE omitted when 0).
class ParseError : public InputError {
 public:
  ParseError(std::string file, std::size_t line, const std::string& what);
  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  /// The fault alone, without the "FILE:LINE: " prefix.
  const std::string& fault() const noexcept { return fault_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string fault_;
};

/// A documented resource limit was reached (for example the number of rays held during a
/// conversion). The input was fine; the answer is too big to compute here. Exit code 3.
class LimitError : public std::runtime_error, public OptionKeys {
 public:
  explicit LimitError(const std::string& message)
      : std::runtime_error(cpp_message(message)), OptionKeys(message) {}
  explicit LimitError(const char* message) : LimitError(std::string(message)) {}
};

/// The computation was asked to stop (request_stop(), budget.hpp: the CLI's Ctrl-C).
/// Nothing about the input is wrong and no answer was found. The CLI exits with 128 + the
/// signal's number (130 for Ctrl-C), as shells do.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace polycone
