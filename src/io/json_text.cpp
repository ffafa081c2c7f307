// pretty_json, json_member_text and unknown_key_message (polycone/io/json_text.hpp), over
// the JsonValue parser and the one JSON writer.
#include "polycone/io/json_text.hpp"

#include <algorithm>
#include <ostream>

#include "json_value.hpp"
#include "json_writer.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::io {

std::string pretty_json(const std::string& json_text) {
  detail::JsonValue value;
  detail::JsonError error;
  if (!detail::parse_json(json_text, value, error)) {
    throw InputError("pretty_json: not JSON: " + error.located());
  }
  std::string out;
  detail::write_pretty_json(out, value);
  return out;
}

std::optional<std::string> json_member_text(const std::string& json_text, const std::string& key,
                                            std::vector<std::string>* items) {
  detail::JsonValue value;
  detail::JsonError error;
  if (!detail::parse_json(json_text, value, error))
    throw InputError("json_member_text: not JSON: " + error.located());
  if (value.kind != detail::JsonValue::Kind::object) return std::nullopt;
  for (const auto& m : value.members) {
    if (m.first != key) continue;
    if (items) {
      items->clear();
      for (const auto& v : m.second.items) items->push_back(v.text);
    }
    std::string out;
    detail::write_pretty_json(out, m.second);
    return out;
  }
  return std::nullopt;
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_d = 3;  // suggest only close matches
  for (const auto& a : allowed) {
    const std::size_t d = edit_distance(key, a);
    if (d < best_d) {
      best_d = d;
      best = a;
    }
  }
  return "unknown key '" + key + "'" + (best.empty() ? "" : "; did you mean '" + best + "'?");
}

std::string json_string(std::string_view s) { return detail::json_quoted(s); }

}  // namespace polycone::io
