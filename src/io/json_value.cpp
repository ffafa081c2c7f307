// A strict RFC 8259 parser that keeps numbers as text (why not nlohmann's: json_value.hpp).
//
// It is iterative: an explicit stack of open arrays and objects, at most kMaxJsonDepth
// deep. Faults are located by byte offset while parsing and turned into a line and column
// only when reported, so that a long single-line file costs linear time.
#include "json_value.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <utility>

namespace polycone::detail {

const char* JsonValue::kind_name() const {
  switch (kind) {
    case Kind::null:
      return "null";
    case Kind::boolean:
      return "a boolean";
    case Kind::number:
      return "a number";
    case Kind::string:
      return "a string";
    case Kind::array:
      return "an array";
    case Kind::object:
      return "an object";
  }
  return "?";
}

std::string JsonError::located() const {
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what;
}

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// Length of the UTF-8 sequence starting at s[i] (1 to 4), or 0 if it is not valid UTF-8
// (overlong forms, surrogates and code points above U+10FFFF included).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  if (static_cast<unsigned char>(s[i]) < 0x80) return 1;
  std::size_t bad = 0;
  return utf8_sequence(s, i, bad);
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

std::string hex4(unsigned value) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "%04X", value & 0xFFFFu);
  return buffer;
}

// Thrown inside the parser only, and turned into a JsonError by parse_json.
struct Fault {
  std::size_t offset;
  std::string what;
  bool syntax = true;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  JsonValue parse() {
    std::vector<Frame> stack;
    std::string key;  // the key of the value being read, when its parent is an object
    bool after_comma = false;
    for (;;) {
      // A value: a scalar, or the start of an array or object.
      JsonValue value;
      skip_space();
      const char c = pos_ < s_.size() ? s_[pos_] : '\0';
      if (c == '[' || c == '{') {
        if (stack.size() == kMaxJsonDepth) {
          throw Fault{pos_,
                      "arrays and objects nested more than " + std::to_string(kMaxJsonDepth) +
                          " deep, beyond the limit of polycone's JSON reader",
                      false};
        }
        ++pos_;
        Frame frame;
        frame.value.kind = c == '[' ? JsonValue::Kind::array : JsonValue::Kind::object;
        frame.key = std::exchange(key, {});  // the container's own key; its members read theirs
        stack.push_back(std::move(frame));
        skip_space();
        const char close = c == '[' ? ']' : '}';
        if (pos_ < s_.size() && s_[pos_] == close) {
          ++pos_;
          value = pop(stack, key);
        } else {
          if (c == '{') read_key(stack.back(), key, /*after_comma=*/false);
          after_comma = false;
          continue;
        }
      } else {
        value = read_scalar(after_comma);
      }
      // Store the value in its parent, then close every container that ends here.
      for (;;) {
        if (stack.empty()) {
          skip_space();
          if (pos_ < s_.size()) {
            throw Fault{pos_,
                        "unexpected " + found() + " after the JSON value (a file holds one value)"};
          }
          return value;
        }
        Frame& top = stack.back();
        const bool array = top.value.kind == JsonValue::Kind::array;
        if (array) {
          top.value.items.push_back(std::move(value));
        } else {
          top.value.members.push_back(JsonMember{std::exchange(key, {}), std::move(value)});
        }
        skip_space();
        const char close = array ? ']' : '}';
        if (pos_ < s_.size() && s_[pos_] == ',') {
          ++pos_;
          if (!array) read_key(top, key, /*after_comma=*/true);
          after_comma = true;
          break;
        }
        if (pos_ < s_.size() && s_[pos_] == close) {
          ++pos_;
          value = pop(stack, key);
          continue;
        }
        throw Fault{pos_, std::string("expected ',' or '") + close + "' after " +
                              (array ? "an array element" : "an object member") + ", found " +
                              found()};
      }
    }
  }

 private:
  struct Frame {
    JsonValue value;
    std::string key;  // the key this container is stored under in its parent object
    std::unordered_map<std::string, std::size_t> key_offsets;  // an object's keys so far
  };

  static JsonValue pop(std::vector<Frame>& stack, std::string& key) {
    JsonValue value = std::move(stack.back().value);
    key = std::move(stack.back().key);
    stack.pop_back();
    return value;
  }

  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  }

  // What is at pos_, for messages: a word, a character, or the end of the file.
  std::string found() const {
    if (pos_ >= s_.size()) return "the end of the file";
    const char c = s_[pos_];
    if (is_letter(c)) {
      std::size_t end = pos_;
      while (end < s_.size() && end - pos_ < 24 && (is_letter(s_[end]) || is_digit(s_[end]))) ++end;
      return "'" + std::string(s_.substr(pos_, end - pos_)) + "'";
    }
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r') return "a line break";
    if (byte < 0x20 || byte == 0x7F) return "the control character U+" + hex4(byte);
    if (byte >= 0x80) {
      const std::size_t n = utf8_length(s_, pos_);
      if (n == 0) return "the byte 0x" + hex4(byte).substr(2) + ", which is not UTF-8";
      return "'" + std::string(s_.substr(pos_, n)) + "'";
    }
    return std::string("'") + c + "'";
  }

  // An object's key and its ':'; pos_ is after '{' (and blanks) or after ','.
  void read_key(Frame& object, std::string& key, bool after_comma) {
    skip_space();
    if (pos_ >= s_.size()) throw Fault{pos_, "the file ends inside an object: expected a key"};
    if (s_[pos_] != '"') {
      if (after_comma && s_[pos_] == '}') {
        throw Fault{pos_, "expected a key after ',', found '}' (JSON allows no trailing comma)"};
      }
      throw Fault{pos_, "expected a key (a string in double quotes), found " + found()};
    }
    const std::size_t offset = pos_;
    key = read_string();
    const auto [it, inserted] = object.key_offsets.emplace(key, offset);
    if (!inserted) {
      const JsonError first = locate(it->second, "");
      throw Fault{offset,
                  "duplicate key " + json_quoted(key) + " (first at line " +
                      std::to_string(first.line) + ", column " + std::to_string(first.column) + ")",
                  false};
    }
    skip_space();
    if (pos_ >= s_.size() || s_[pos_] != ':') {
      throw Fault{pos_, "expected ':' after the key " + json_quoted(key) + ", found " + found()};
    }
    ++pos_;
  }

  JsonValue read_scalar(bool after_comma) {
    JsonValue v;
    if (pos_ >= s_.size()) throw Fault{pos_, "unexpected end of the file: expected a value"};
    const char c = s_[pos_];
    if (c == '"') {
      v.kind = JsonValue::Kind::string;
      v.text = read_string();
      return v;
    }
    if (c == '-' || is_digit(c)) {
      v.kind = JsonValue::Kind::number;
      v.text = read_number();
      return v;
    }
    if (is_letter(c)) {
      std::size_t end = pos_;
      while (end < s_.size() && (is_letter(s_[end]) || is_digit(s_[end]))) ++end;
      const std::string_view word = s_.substr(pos_, end - pos_);
      if (word == "true" || word == "false") {
        v.kind = JsonValue::Kind::boolean;
        v.boolean = word == "true";
      } else if (word == "null") {
        v.kind = JsonValue::Kind::null;
      } else {
        std::string lower(word.substr(0, 8));
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](char ch) { return ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch; });
        if (lower == "nan" || lower == "inf" || lower == "infinity") {
          throw Fault{pos_, "unexpected " + found() +
                                ": JSON numbers are finite (write a number, or a string)"};
        }
        throw Fault{pos_, "unexpected " + found() +
                              ": expected a value (an object, array, string, number, true, "
                              "false or null)"};
      }
      pos_ = end;
      return v;
    }
    if ((c == ']' || c == '}') && after_comma) {
      throw Fault{pos_, "expected a value after ',', found '" + std::string(1, c) +
                            "' (JSON allows no trailing comma)"};
    }
    if (c == '\'') throw Fault{pos_, "JSON strings take double quotes, found '''"};
    if (c == '+') throw Fault{pos_, "a JSON number has no '+' sign"};
    if (c == '.') throw Fault{pos_, "a JSON number needs a digit before the '.'"};
    if (c == '/') throw Fault{pos_, "JSON has no comments, found '/'"};
    throw Fault{pos_, "expected a value, found " + found()};
  }

  // -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?, kept as text.
  std::string read_number() {
    const std::size_t start = pos_;
    if (s_[pos_] == '-') ++pos_;
    if (pos_ >= s_.size() || !is_digit(s_[pos_])) {
      throw Fault{pos_, "expected a digit after '-', found " + found()};
    }
    if (s_[pos_] == '0') {
      ++pos_;
      if (pos_ < s_.size() && is_digit(s_[pos_])) {
        throw Fault{start, "a JSON number has no leading zero (write 12, not 012)"};
      }
    } else {
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
    }
    if (pos_ < s_.size() && s_[pos_] == '.') {
      ++pos_;
      if (pos_ >= s_.size() || !is_digit(s_[pos_])) {
        throw Fault{pos_, "expected a digit after the decimal point, found " + found()};
      }
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
    }
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (pos_ >= s_.size() || !is_digit(s_[pos_])) {
        throw Fault{pos_, "expected a digit in the exponent, found " + found()};
      }
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
    }
    return std::string(s_.substr(start, pos_ - start));
  }

  unsigned read_hex4(std::size_t escape_offset) {
    unsigned value = 0;
    for (int k = 0; k < 4; ++k, ++pos_) {
      const char h = pos_ < s_.size() ? s_[pos_] : '\0';
      unsigned digit = 0;
      if (h >= '0' && h <= '9') {
        digit = static_cast<unsigned>(h - '0');
      } else if (h >= 'a' && h <= 'f') {
        digit = static_cast<unsigned>(h - 'a' + 10);
      } else if (h >= 'A' && h <= 'F') {
        digit = static_cast<unsigned>(h - 'A' + 10);
      } else {
        throw Fault{escape_offset, "\\u must be followed by 4 hexadecimal digits"};
      }
      value = value * 16 + digit;
    }
    return value;
  }

  // A string's value; pos_ is at its opening quote and ends after the closing one.
  std::string read_string() {
    const std::size_t open = pos_++;
    std::string out;
    for (;;) {
      const std::size_t run = pos_;
      while (pos_ < s_.size()) {
        const auto byte = static_cast<unsigned char>(s_[pos_]);
        if (byte < 0x20 || byte >= 0x80 || byte == '"' || byte == '\\') break;
        ++pos_;
      }
      out.append(s_.substr(run, pos_ - run));
      if (pos_ >= s_.size()) {
        throw Fault{open, "unterminated string: the file ends before its closing '\"'"};
      }
      const auto byte = static_cast<unsigned char>(s_[pos_]);
      if (byte == '"') {
        ++pos_;
        return out;
      }
      if (byte == '\\') {
        read_escape(out);
      } else if (byte == '\n' || byte == '\r') {
        throw Fault{open,
                    "unterminated string: the line ends before its closing '\"' (write "
                    "\\n for a line break inside a string)"};
      } else if (byte < 0x20) {
        throw Fault{pos_, "the control character U+" + hex4(byte) +
                              " must be escaped in a string (\\u" + hex4(byte) + ")"};
      } else {
        const std::size_t n = utf8_length(s_, pos_);
        if (n == 0) {
          throw Fault{pos_, "the byte 0x" + hex4(byte).substr(2) +
                                " in a string is not UTF-8 (JSON text is UTF-8)"};
        }
        out.append(s_.substr(pos_, n));
        pos_ += n;
      }
    }
  }

  // One escape sequence; pos_ is at its backslash.
  void read_escape(std::string& out) {
    const std::size_t escape = pos_++;
    const char e = pos_ < s_.size() ? s_[pos_] : '\0';
    ++pos_;
    switch (e) {
      case '"':
        out += '"';
        return;
      case '\\':
        out += '\\';
        return;
      case '/':
        out += '/';
        return;
      case 'b':
        out += '\b';
        return;
      case 'f':
        out += '\f';
        return;
      case 'n':
        out += '\n';
        return;
      case 'r':
        out += '\r';
        return;
      case 't':
        out += '\t';
        return;
      case 'u':
        break;
      default: {
        const char* const valid = " (valid: \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)";
        if (e > ' ' && e < 0x7F) {
          throw Fault{escape, std::string("invalid escape '\\") + e + "' in a string" + valid};
        }
        pos_ = escape + 1;
        throw Fault{escape, "invalid escape: '\\' followed by " + found() + valid};
      }
    }
    std::uint32_t cp = read_hex4(escape);
    if (cp >= 0xDC00 && cp <= 0xDFFF) {
      throw Fault{escape, "\\u" + hex4(cp) + " is a low surrogate without a high one before it"};
    }
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (s_.substr(pos_, 2) != "\\u") {
        throw Fault{escape, "\\u" + hex4(cp) +
                                " is a high surrogate: it must be followed by a low surrogate "
                                "\\uDC00 to \\uDFFF"};
      }
      const std::size_t second = pos_;
      pos_ += 2;
      const std::uint32_t low = read_hex4(second);
      if (low < 0xDC00 || low > 0xDFFF) {
        throw Fault{escape, "\\u" + hex4(cp) +
                                " is a high surrogate: it must be followed by a low surrogate "
                                "\\uDC00 to \\uDFFF, not \\u" +
                                hex4(low)};
      }
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(out, cp);
  }

 public:
  // The line and column of a byte offset: columns count code points, not bytes.
  JsonError locate(std::size_t offset, std::string what) const {
    offset = std::min(offset, s_.size());
    JsonError e;
    const std::string_view before = s_.substr(0, offset);
    e.line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t newline = before.rfind('\n');
    const std::size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
    e.column = 1 + static_cast<std::size_t>(std::count_if(
                       before.begin() + static_cast<std::ptrdiff_t>(line_start), before.end(),
                       [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
    e.what = std::move(what);
    return e;
  }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

}  // namespace

bool parse_json(std::string_view text, JsonValue& out, JsonError& error) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a byte order mark
  Parser parser(text);
  try {
    out = parser.parse();
    return true;
  } catch (const Fault& f) {
    error = parser.locate(f.offset, f.what);
    error.syntax = f.syntax;
    return false;
  }
}

// The length of the valid UTF-8 sequence at s[i] (2 to 4 bytes; s[i] >= 0x80), or 0 when it
// is invalid; then `bad` is the number of bytes that go into one U+FFFD: the lead byte alone
// when it can start no sequence, else the bytes before the first one that cannot continue
// it (that byte is read again as the start of the next sequence).
std::size_t utf8_sequence(std::string_view s, std::size_t i, std::size_t& bad) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t extra = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    extra = 1;
  } else if (c >= 0xE0 && c <= 0xEF) {
    extra = 2;
    if (c == 0xE0) low = 0xA0;
    if (c == 0xED) high = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    extra = 3;
    if (c == 0xF0) low = 0x90;
    if (c == 0xF4) high = 0x8F;
  } else {
    bad = 1;
    return 0;
  }
  for (std::size_t k = 1; k <= extra; ++k) {
    const bool ok = i + k < s.size() && byte(i + k) >= (k == 1 ? low : 0x80) &&
                    byte(i + k) <= (k == 1 ? high : 0xBF);
    if (!ok) {
      bad = k;
      return 0;
    }
  }
  return extra + 1;
}

}  // namespace polycone::detail
