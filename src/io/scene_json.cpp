#include "polycone/io/scene_json.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <system_error>

#include "json_value.hpp"
#include "polycone/errors.hpp"

namespace polycone {
namespace {

using detail::JsonValue;
using Kind = JsonValue::Kind;

// Errors name the file and the JSON path: "scene.json: contacts[3].normal: ...".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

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
    const std::string text = v.kind == Kind::string ? detail::json_quoted(v.text) : v.text;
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
    for (std::size_t i = 0; i < k; ++i) out.push_back(number(v.items[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }

  // Rejects keys outside `allowed`, suggesting the closest one.
  void check_keys(const JsonValue& obj, const std::vector<std::string>& allowed,
                  const std::string& path) const {
    for (const auto& [key, value] : obj.members) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string best;
      std::size_t best_d = 3;  // suggest only close matches
      for (const auto& a : allowed) {
        const std::size_t d = distance(key, a);
        if (d < best_d) {
          best_d = d;
          best = a;
        }
      }
      fail(path.empty() ? key : path + "." + key,
           "unknown key '" + key + "'" + (best.empty() ? "" : "; did you mean '" + best + "'?"));
    }
  }

  static const JsonValue* find(const JsonValue& obj, const std::string& key) {
    for (const auto& [k, v] : obj.members)
      if (k == key) return &v;
    return nullptr;
  }

 private:
  static std::size_t distance(const std::string& a, const std::string& b) {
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

  std::string source_;
};

// `default_friction`: the scene's "friction", for a contact that gives none.
Contact read_contact(const Reader& r, const JsonValue& v, const std::string& path, Space space,
                     const std::optional<Rational>& default_friction) {
  r.expect(v, Kind::object, path, "an object");
  r.check_keys(v, {"name", "point", "normal", "normals", "combine", "friction", "friction_edges"},
               path);
  const std::size_t k = point_dim(space);
  const char* sname = space == Space::planar ? "planar" : "spatial";
  Contact c;
  if (const JsonValue* n = Reader::find(v, "name")) c.name = r.expect(*n, Kind::string, path + ".name", "a string").text;
  const JsonValue* point = Reader::find(v, "point");
  if (!point) r.fail(path, "missing key 'point'");
  c.point = r.numbers(*point, path + ".point", k, sname);
  const JsonValue* normal = Reader::find(v, "normal");
  const JsonValue* normals = Reader::find(v, "normals");
  if (normal && normals) r.fail(path, "give either 'normal' or 'normals', not both");
  if (!normal && !normals) r.fail(path, "missing key 'normal' (or 'normals')");
  if (normal) {
    c.normals.push_back(r.numbers(*normal, path + ".normal", k, sname));
  } else {
    r.expect(*normals, Kind::array, path + ".normals", "an array of normals");
    if (normals->items.empty()) r.fail(path + ".normals", "a contact needs at least one normal");
    for (std::size_t j = 0; j < normals->items.size(); ++j)
      c.normals.push_back(r.numbers(normals->items[j], path + ".normals[" + std::to_string(j) + "]", k, sname));
  }
  for (std::size_t j = 0; j < c.normals.size(); ++j) {
    if (std::all_of(c.normals[j].begin(), c.normals[j].end(), [](const Rational& x) { return x == 0; }))
      r.fail(path + (normal ? ".normal" : ".normals[" + std::to_string(j) + "]"), "the normal is zero");
  }
  if (const JsonValue* comb = Reader::find(v, "combine")) {
    const std::string s = r.expect(*comb, Kind::string, path + ".combine", "\"all\" or \"any\"").text;
    if (s == "all") c.combine = Combine::all;
    else if (s == "any") c.combine = Combine::any;
    else r.fail(path + ".combine", "expected \"all\" or \"any\", got \"" + s + "\"");
  }
  if (const JsonValue* f = Reader::find(v, "friction"))
    c.friction = r.friction(*f, path + ".friction");
  else
    c.friction = default_friction;
  if (const JsonValue* e = Reader::find(v, "friction_edges"))
    c.friction_edges = r.edge_count(*e, path + ".friction_edges");
  return c;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos)
    throw ParseError(source, 0, "binary file: not a JSON scene");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ParseError(source, 0, "empty file: expected a JSON scene");
  JsonValue root;
  detail::JsonError error;
  if (!detail::parse_json(text, root, error)) {
    throw InputError(source + (error.syntax ? ": invalid JSON: " : ": ") + error.located());
  }
  const Reader r(source);
  r.expect(root, Kind::object, "", "a JSON object");
  r.check_keys(
      root, {"polycone", "name", "space", "contacts", "friction", "friction_edges", "outline"}, "");
  const JsonValue* version = Reader::find(root, "polycone");
  if (!version) r.fail("", "missing key 'polycone' (the format version, 1)");
  if (version->kind == Kind::string)
    r.fail("polycone",
           "the format version must be the number 1, not the string " + Reader::shown(*version));
  if (version->kind != Kind::number)
    r.fail("polycone",
           std::string("the format version must be the number 1, got ") + version->kind_name());
  Rational version_number;
  if (!parse_rational(version->text, version_number) || version_number != 1)
    r.fail("polycone",
           "unsupported format version " + Reader::shown(*version) + " (this polycone reads 1)");
  Scene s;
  if (const JsonValue* n = Reader::find(root, "name")) s.name = r.expect(*n, Kind::string, "name", "a string").text;
  const JsonValue* space = Reader::find(root, "space");
  if (!space) r.fail("", "missing key 'space' (\"planar\" or \"spatial\")");
  const std::string sp = r.expect(*space, Kind::string, "space", "\"planar\" or \"spatial\"").text;
  if (sp == "planar") s.space = Space::planar;
  else if (sp == "spatial") s.space = Space::spatial;
  else r.fail("space", "expected \"planar\" or \"spatial\", got \"" + sp + "\"");
  if (const JsonValue* e = Reader::find(root, "friction_edges"))
    s.friction_edges = r.edge_count(*e, "friction_edges");
  std::optional<Rational> default_friction;
  if (const JsonValue* f = Reader::find(root, "friction"))
    default_friction = r.friction(*f, "friction");
  const JsonValue* contacts = Reader::find(root, "contacts");
  if (!contacts) r.fail("", "missing key 'contacts'");
  r.expect(*contacts, Kind::array, "contacts", "an array");
  for (std::size_t i = 0; i < contacts->items.size(); ++i)
    s.contacts.push_back(read_contact(r, contacts->items[i], "contacts[" + std::to_string(i) + "]",
                                      s.space, default_friction));
  if (const JsonValue* o = Reader::find(root, "outline")) {
    r.expect(*o, Kind::array, "outline", "an array of points");
    const char* sname = s.space == Space::planar ? "planar" : "spatial";
    for (std::size_t i = 0; i < o->items.size(); ++i)
      s.outline.push_back(r.numbers(o->items[i], "outline[" + std::to_string(i) + "]", point_dim(s.space), sname));
  }
  return s;
}

Scene read_scene(std::istream& in, const std::string& source) {
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw ParseError(source, 0, "read error");
  return parse_scene(text, source);
}

Scene read_scene_file(const std::string& path) {
  std::error_code ec;
  // An ifstream opens a directory on Linux and reads nothing from it: say what it is.
  if (std::filesystem::is_directory(path, ec))
    throw ParseError(path, 0, "cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw ParseError(path, 0, std::string("cannot open: ") + std::strerror(error));
  }
  return read_scene(in, path);
}

}  // namespace polycone
