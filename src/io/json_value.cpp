#include "json_value.hpp"

#include <nlohmann/json.hpp>

namespace polycone::detail {

const char* JsonValue::kind_name() const {
  switch (kind) {
    case Kind::null: return "null";
    case Kind::boolean: return "a boolean";
    case Kind::number: return "a number";
    case Kind::string: return "a string";
    case Kind::array: return "an array";
    case Kind::object: return "an object";
  }
  return "?";
}

namespace {

std::string line_column(const std::string& text, std::size_t position) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < position && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

class Builder {
 public:
  using json = nlohmann::json;
  Builder(const std::string& text, std::string& error) : text_(text), error_(error) {}

  bool null() { return put(JsonValue{}); }
  bool boolean(bool b) {
    JsonValue v;
    v.kind = JsonValue::Kind::boolean;
    v.boolean = b;
    return put(std::move(v));
  }
  bool number_integer(json::number_integer_t x) { return number(std::to_string(x)); }
  bool number_unsigned(json::number_unsigned_t x) { return number(std::to_string(x)); }
  bool number_float(json::number_float_t, const json::string_t& s) { return number(s); }
  bool string(json::string_t& s) {
    JsonValue v;
    v.kind = JsonValue::Kind::string;
    v.text = s;
    return put(std::move(v));
  }
  bool binary(json::binary_t&) { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) {
    JsonValue v;
    v.kind = JsonValue::Kind::object;
    open(std::move(v));
    return true;
  }
  bool key(json::string_t& k) {
    for (const auto& [name, value] : stack_.back().members)
      if (name == k) return fail("duplicate key '" + k + "'");
    pending_key_ = k;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) {
    JsonValue v;
    v.kind = JsonValue::Kind::array;
    open(std::move(v));
    return true;
  }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    std::string what = e.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at ...: "
    const std::size_t colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    error_ = line_column(text_, position > 0 ? position - 1 : 0) + ": " + what;
    return false;
  }

  JsonValue result() { return std::move(root_); }

 private:
  bool number(std::string s) {
    JsonValue v;
    v.kind = JsonValue::Kind::number;
    v.text = std::move(s);
    return put(std::move(v));
  }
  bool put(JsonValue v) {
    if (stack_.empty()) {
      root_ = std::move(v);
    } else if (stack_.back().kind == JsonValue::Kind::array) {
      stack_.back().items.push_back(std::move(v));
    } else {
      stack_.back().members.emplace_back(pending_key_, std::move(v));
    }
    return true;
  }
  // A container remembers the key it will be stored under in its parent: the keys met
  // inside it overwrite pending_key_.
  void open(JsonValue v) {
    saved_keys_.push_back(pending_key_);
    stack_.push_back(std::move(v));
  }
  bool close() {
    JsonValue v = std::move(stack_.back());
    stack_.pop_back();
    pending_key_ = std::move(saved_keys_.back());
    saved_keys_.pop_back();
    return put(std::move(v));
  }
  bool fail(const std::string& what) {
    error_ = what;
    return false;
  }

  const std::string& text_;
  std::string& error_;
  std::vector<JsonValue> stack_;
  std::vector<std::string> saved_keys_;
  std::string pending_key_;
  JsonValue root_;
};

}  // namespace

bool parse_json(const std::string& text, JsonValue& out, std::string& error) {
  Builder b(text, error);
  const bool ok = nlohmann::json::sax_parse(text, &b);
  if (!ok) {
    if (error.empty()) error = "invalid JSON";
    return false;
  }
  out = b.result();
  return true;
}

}  // namespace polycone::detail
