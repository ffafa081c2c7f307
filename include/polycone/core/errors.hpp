#pragma once
// Errors thrown by polycone.
//
// A caller's mistake (bad file, wrong dimension, NaN) throws InputError, derived from
// std::invalid_argument; the CLI maps it to exit code 2. A resource limit reached on a
// correct input throws LimitError; the CLI maps it to exit code 3. "Not closed" or
// "infeasible" is never an error: it is a value in a result.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace polycone {

/// Bad input: a wrong dimension, a non-finite number, a malformed file. Exit code 2.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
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
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The computation was asked to stop (request_stop(), time_limit.hpp: the CLI's Ctrl-C).
/// Nothing about the input is wrong and no answer was found. The CLI exits with 128 + the
/// signal's number (130 for Ctrl-C), as shells do.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace polycone
