#pragma once
// Internal: reading a scene's JSON values with errors that name the file and the JSON path
// (scene_json.cpp, scene_geometry_json.cpp).
#include <algorithm>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "json_value.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/json_text.hpp"
#include "polycone/io/scene_json.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone::detail {

using Kind = JsonValue::Kind;

// Errors name the file and the JSON path: "scene.json: contacts[3].normal: ...".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(source_ + ": " + (path.empty() ? "" : path + ": ") + what);
  }

  const JsonValue& expect(const JsonValue& v, Kind kind, const std::string& path,
                          const char* wanted) const {
    if (v.kind != kind) fail(path, std::string("expected ") + wanted + ", got " + v.kind_name());
    return v;
  }

  Rational number(const JsonValue& v, const std::string& path) const {
    if (v.kind != Kind::number && v.kind != Kind::string)
      fail(path, std::string("expected a number, got ") + v.kind_name());
    Rational r;
    const NumberStatus status = parse_rational_status(v.text, r);
    if (status == NumberStatus::not_a_number || status == NumberStatus::not_finite)
      fail(path, number_fault(NumberStatus::not_finite, v.text) +
                     " (use an integer, a decimal or \"p/q\")");
    if (status != NumberStatus::ok) fail(path, number_fault(status, v.text));
    return r;
  }

  // The edges of a spatial friction pyramid: an integer from 3 to 1000.
  std::size_t edge_count(const JsonValue& v, const std::string& path) const {
    const Rational k = number(v, path);
    if (k.get_den() != 1 || k < 3 || k > 1000)
      fail(path, "expected an integer from 3 to 1000, got " + shown(v));
    return k.get_num().get_ui();
  }

  // A coefficient of friction mu >= 0.
  Rational friction(const JsonValue& v, const std::string& path) const {
    const Rational mu = number(v, path);
    if (mu < 0) fail(path, "must be >= 0, got " + shown(v));
    return mu;
  }

  // A scalar as written, shortened for messages.
  static std::string shown(const JsonValue& v) {
    const std::string text = v.kind == Kind::string ? json_quoted(v.text) : v.text;
    return text.size() > 40 ? text.substr(0, 40) + "..." : text;
  }

  std::vector<Rational> numbers(const JsonValue& v, const std::string& path, std::size_t k,
                                const char* space) const {
    if (v.kind != Kind::array)
      fail(path, "expected " + std::to_string(k) + " numbers for a " + space + " scene, got " +
                     v.kind_name());
    if (v.items.size() != k)
      fail(path, "expected " + std::to_string(k) + " numbers for a " + space + " scene, got " +
                     std::to_string(v.items.size()));
    std::vector<Rational> out;
    for (std::size_t i = 0; i < k; ++i)
      out.push_back(number(v.items[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }

  // Rejects keys outside `allowed`, suggesting the closest one.
  void check_keys(const JsonValue& obj, const std::vector<std::string>& allowed,
                  const std::string& path) const {
    for (const auto& [key, value] : obj.members) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      fail(path.empty() ? key : path + "." + key, io::unknown_key_message(key, allowed));
    }
  }

  static const JsonValue* find(const JsonValue& obj, const std::string& key) {
    for (const auto& [k, v] : obj.members)
      if (k == key) return &v;
    return nullptr;
  }

  // "polycone": 1, the format version, required.
  void check_format_version(const JsonValue& root) const {
    const JsonValue* version = find(root, "polycone");
    if (!version) fail("", "missing key 'polycone' (the format version, 1)");
    if (version->kind == Kind::string)
      fail("polycone",
           "the format version must be the number 1, not the string " + shown(*version));
    if (version->kind != Kind::number)
      fail("polycone",
           std::string("the format version must be the number 1, got ") + version->kind_name());
    Rational version_number;
    if (!parse_rational(version->text, version_number) || version_number != 1)
      fail("polycone",
           "unsupported format version " + shown(*version) + " (this polycone reads 1)");
  }

  // "space": "planar" or "spatial", required.
  Space space_of(const JsonValue& root) const {
    const JsonValue* space = find(root, "space");
    if (!space) fail("", "missing key 'space' (\"planar\" or \"spatial\")");
    const std::string sp = expect(*space, Kind::string, "space", "\"planar\" or \"spatial\"").text;
    if (sp == "planar") return Space::planar;
    if (sp == "spatial") return Space::spatial;
    fail("space", "expected \"planar\" or \"spatial\", got \"" + sp + "\"");
  }

 private:
  std::string source_;
};

/// Parses a whole file's text as one JSON document (`what`: "a JSON scene", for messages).
/// @throws ParseError for a binary or empty file; InputError "source: invalid JSON: ...".
JsonValue parse_document(const std::string& text, const std::string& source, const char* what);

/// The whole content of a file.
/// @throws ParseError "path: cannot open: <reason>", "path: cannot read: is a directory",
///   "path: read error".
std::string read_text_file(const std::string& path);

/// The whole content of a stream (`source` names it in messages).
/// @throws ParseError "source: read error".
std::string read_stream_text(std::istream& in, const std::string& source);

/// The folder mesh paths are relative to: the file's folder, "." for stdin.
std::string base_folder(const std::string& source);

}  // namespace polycone::detail

namespace polycone::io {

/// parse_scene on a document already parsed (batch's questions parse each line once).
SceneFile scene_from_json(const detail::JsonValue& root, const std::string& source);

}  // namespace polycone::io
