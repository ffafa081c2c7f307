#include "polycone/core/errors.hpp"

#include <exception>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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

// A key is marked "\x02key\x03", or "\x02key\x1fargument\x03" with an argument.
constexpr char kOpen = '\x02';
constexpr char kArgument = '\x1f';
constexpr char kClose = '\x03';

}  // namespace

std::string option_key(std::string_view key, std::string_view argument) {
  std::string out(1, kOpen);
  out += key;
  if (!argument.empty()) {
    out += kArgument;
    out += argument;
  }
  out += kClose;
  return out;
}

std::string cpp_spelling(std::string_view key, std::string_view argument) {
  std::string out(key);
  if (!argument.empty()) {
    out += '=';
    out += argument;
  }
  return out;
}

std::vector<std::string> OptionKeys::option_keys() const {
  std::vector<std::string> keys;
  for (std::size_t at = marked_.find(kOpen); at != std::string::npos;
       at = marked_.find(kOpen, at + 1)) {
    const std::size_t end = marked_.find_first_of(std::string{kArgument, kClose}, at + 1);
    if (end == std::string::npos) break;
    keys.push_back(marked_.substr(at + 1, end - at - 1));
  }
  return keys;
}

std::string OptionKeys::spelt(const OptionSpelling& spelling) const {
  std::string out;
  std::size_t from = 0;
  for (std::size_t at = marked_.find(kOpen); at != std::string::npos;
       at = marked_.find(kOpen, from)) {
    const std::size_t close = marked_.find(kClose, at + 1);
    if (close == std::string::npos) break;
    out.append(marked_, from, at - from);
    const std::string_view token = std::string_view(marked_).substr(at + 1, close - at - 1);
    const std::size_t split = token.find(kArgument);
    out += split == std::string_view::npos
               ? spelling(token, {})
               : spelling(token.substr(0, split), token.substr(split + 1));
    from = close + 1;
  }
  out.append(marked_, from, std::string::npos);
  return out;
}

std::string OptionKeys::cpp_message(const std::string& marked) {
  if (marked.find(kOpen) == std::string::npos) return marked;
  return OptionKeys(marked).spelt(cpp_spelling);
}

std::string spelt_message(const std::exception& e, const OptionSpelling& spelling) {
  if (const auto* keyed = dynamic_cast<const OptionKeys*>(&e)) return keyed->spelt(spelling);
  return e.what();
}

ParseError::ParseError(std::string file, std::size_t line, const std::string& what)
    : InputError(located_message(file, line, what)),
      file_(std::move(file)),
      line_(line),
      fault_(cpp_message(what)) {}

}  // namespace polycone
