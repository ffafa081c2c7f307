#include "polycone/core/errors.hpp"

#include <string>
#include <utility>

namespace polycone {
namespace {

// "FILE:LINE: fault" as compilers print it, so editors can jump to the line; line 0 means
// the fault concerns the whole file (cannot open it, it is empty).
std::string located_message(const std::string& file, std::size_t line, const std::string& what) {
  std::string message = file;
  if (line != 0) {
    message += ':';
    message += std::to_string(line);
  }
  message += ": ";
  message += what;
  return message;
}

}  // namespace

ParseError::ParseError(std::string file, std::size_t line, const std::string& what)
    : InputError(located_message(file, line, what)),
      file_(std::move(file)),
      line_(line),
      fault_(what) {}

}  // namespace polycone
