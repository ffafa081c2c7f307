// The one JSON writer (json_writer.hpp): exact numbers, the string escape, and the layouts,
// for nlohmann documents and for JsonValue trees (json_value.hpp) alike.
#include "json_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "json_value.hpp"

namespace polycone::detail {

Json json_integer(const Integer& x) {
  if (x.fits_slong_p()) return Json(x.get_si());
  return Json(x.get_str());
}

Json json_rational(const Rational& q) {
  if (q.get_den() == 1) return json_integer(q.get_num());
  return Json(q.get_str());
}

Json json_integers(const Vector& v) {
  Json a = Json::array();
  for (const auto& x : v) a.push_back(json_integer(x));
  return a;
}

Json json_rationals(const std::vector<Rational>& v) {
  Json a = Json::array();
  for (const auto& x : v) a.push_back(json_rational(x));
  return a;
}

Json json_matrix(const Matrix& m) {
  Json a = Json::array();
  for (const auto& v : m) a.push_back(json_integers(v));
  return a;
}

Json json_cone(const Cone& c) {
  return Json{{"rays", json_matrix(c.span().rays)},
              {"lines", json_matrix(c.span().lines)},
              {"faces", json_matrix(c.face().inequalities)},
              {"equalities", json_matrix(c.face().equalities)}};
}

namespace {}  // namespace

std::string json_quoted(std::string_view s) {
  std::string out = "\"";
  out.reserve(s.size() + 2);
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x80) {
      std::size_t bad = 0;
      const std::size_t n = utf8_sequence(s, i, bad);
      if (n == 0) {
        out += "\xEF\xBF\xBD";  // U+FFFD, as nlohmann's error_handler_t::replace writes it
        i += bad;
      } else {
        out.append(s.substr(i, n));
        i += n;
      }
      continue;
    }
    ++i;
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (byte < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", byte);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

namespace {

// The layout, once, over two kinds of trees: an nlohmann document and a JsonValue.
struct NlohmannTree {
  using Node = Json;
  static bool is_object(const Node& v) { return v.is_object(); }
  static bool is_array(const Node& v) { return v.is_array(); }
  static bool is_scalar(const Node& v) { return !v.is_object() && !v.is_array(); }
  static std::size_t size(const Node& v) { return v.size(); }
  template <class F>
  static void members(const Node& v, F&& f) {
    for (auto it = v.begin(); it != v.end(); ++it) f(it.key(), it.value());
  }
  template <class F>
  static void items(const Node& v, F&& f) {
    for (const Node& x : v) f(x);
  }
  static void scalar(std::string& out, const Node& v) {
    switch (v.type()) {
      case Json::value_t::string:
        out += json_quoted(v.get_ref<const std::string&>());
        return;
      case Json::value_t::null:
        out += "null";
        return;
      case Json::value_t::boolean:
        out += v.get<bool>() ? "true" : "false";
        return;
      case Json::value_t::number_integer:
      case Json::value_t::number_unsigned:
      case Json::value_t::number_float:
        out += v.dump();  // nlohmann's number formatting: machine numbers only
        return;
      default:
        throw std::logic_error("write_json: a binary or discarded JSON value");
    }
  }
};

struct JsonValueTree {
  using Node = JsonValue;
  using Kind = Node::Kind;
  static bool is_object(const Node& v) { return v.kind == Kind::object; }
  static bool is_array(const Node& v) { return v.kind == Kind::array; }
  static bool is_scalar(const Node& v) { return !is_object(v) && !is_array(v); }
  static std::size_t size(const Node& v) {
    return v.kind == Kind::object ? v.members.size() : v.items.size();
  }
  template <class F>
  static void members(const Node& v, F&& f) {
    for (const auto& m : v.members) f(m.first, m.second);
  }
  template <class F>
  static void items(const Node& v, F&& f) {
    for (const Node& x : v.items) f(x);
  }
  static void scalar(std::string& out, const Node& v) {
    switch (v.kind) {
      case Kind::null:
        out += "null";
        return;
      case Kind::boolean:
        out += v.boolean ? "true" : "false";
        return;
      case Kind::number:
        out += v.text;  // its spelling, exactly as read
        return;
      case Kind::string:
        out += json_quoted(v.text);
        return;
      case Kind::array:
      case Kind::object:
        return;
    }
  }
};

void new_line(std::string& out, JsonLayout layout, int indent) {
  if (layout == JsonLayout::one_line) return;
  out += '\n';
  out.append(static_cast<std::size_t>(indent), ' ');
}

// The recursion is bounded: documents are built by the library, JsonValues come from
// parse_json (at most kMaxJsonDepth deep).
template <class Tree>
void lay_out(std::string& out, const typename Tree::Node& v, JsonLayout layout, int indent) {
  if (Tree::is_object(v)) {
    if (Tree::size(v) == 0) {
      out += "{}";
      return;
    }
    out += '{';
    bool first = true;
    Tree::members(v, [&](const std::string& key, const typename Tree::Node& value) {
      if (!first) out += ',';
      first = false;
      new_line(out, layout, indent + 2);
      out += json_quoted(key);
      out += layout == JsonLayout::one_line ? ":" : ": ";
      lay_out<Tree>(out, value, layout, indent + 2);
    });
    new_line(out, layout, indent);
    out += '}';
    return;
  }
  if (Tree::is_array(v)) {
    if (Tree::size(v) == 0) {
      out += "[]";
      return;
    }
    bool spread = layout == JsonLayout::expanded;
    if (layout == JsonLayout::polycone)
      Tree::items(v, [&](const typename Tree::Node& x) { spread = spread || !Tree::is_scalar(x); });
    out += '[';
    bool first = true;
    Tree::items(v, [&](const typename Tree::Node& x) {
      if (!first) out += ',';
      first = false;
      if (spread) new_line(out, layout, indent + 2);
      lay_out<Tree>(out, x, layout, indent + 2);
    });
    if (spread) new_line(out, layout, indent);
    out += ']';
    return;
  }
  Tree::scalar(out, v);
}

}  // namespace

void write_json(std::string& out, const Json& j, JsonLayout layout, int indent) {
  lay_out<NlohmannTree>(out, j, layout, indent);
}

void write_json(std::ostream& out, const Json& j, JsonLayout layout) {
  std::string text;
  write_json(text, j, layout);
  out << text;
}

std::string json_string(const Json& j, JsonLayout layout) {
  std::string text;
  write_json(text, j, layout);
  return text;
}

void write_pretty_json(std::string& out, const JsonValue& value, int indent) {
  lay_out<JsonValueTree>(out, value, JsonLayout::polycone, indent);
}

}  // namespace polycone::detail
