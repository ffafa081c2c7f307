// Wavefront OBJ: our own reader of the polygonal statements, exact like the OFF reader.
//
// `v x y z` gives a vertex (the numbers read exactly from their text; further numbers, a
// weight or a colour, are checked and ignored), `f` (or the old `fo`) a face of any number
// of vertex references `i`, `i/t`, `i//n` or `i/t/n` (1-based, or negative: relative to the
// last vertex so far). Texture and normal statements, groups, objects, smoothing groups,
// materials, lines and points are skipped; free-form curves and surfaces are refused (they
// would be a body we cannot see). A line ending in a backslash continues on the next one.
#include <charconv>
#include <cstdint>
#include <sstream>
#include <string>

#include "mesh_readers.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::detail {

namespace {

bool one_of(const std::string& word, std::initializer_list<const char*> list) {
  for (const char* w : list)
    if (word == w) return true;
  return false;
}

// The next statement: a logical line (continued by a trailing backslash), without its
// comment, split into words; `line` is where it starts.
bool next_statement(std::istream& in, std::size_t& line, std::size_t& start,
                    std::vector<std::string>& words) {
  words.clear();
  std::string text;
  bool continued = false;
  while (std::getline(in, text)) {
    ++line;
    if ((line & 0xfff) == 0) check_time_limit("reading an OBJ file");
    if (!continued) start = line;
    const auto hash = text.find('#');
    if (hash != std::string::npos) text.resize(hash);
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t'))
      text.pop_back();
    continued = hash == std::string::npos && !text.empty() && text.back() == '\\';
    if (continued) text.pop_back();
    std::istringstream split(text);
    for (std::string w; split >> w;) words.push_back(w);
    if (!continued && !words.empty()) return true;
  }
  return !words.empty();
}

// A vertex reference's index part: a nonzero integer, 1-based or negative (relative).
// Returns the 0-based index, or throws.
std::size_t vertex_reference(const std::string& word, std::size_t defined, std::size_t face,
                             const std::string& shown, std::size_t line) {
  const std::string at = "face " + std::to_string(face) + ": ";
  const std::string index = word.substr(0, word.find('/'));
  std::int64_t i = 0;
  const char* first = index.data();
  const char* last = index.data() + index.size();
  const auto r = std::from_chars(first, last, i);
  if (index.empty() || r.ec != std::errc() || r.ptr != last)
    throw ParseError(
        shown, line,
        at + "'" + word + "' is not a vertex reference (an index, i/t, i//n or i/t/n)");
  if (i == 0) throw ParseError(shown, line, at + "vertex index 0 is not valid (OBJ counts from 1)");
  if (i < 0) {
    const std::uint64_t back = static_cast<std::uint64_t>(-(i + 1)) + 1;
    if (back > defined)
      throw ParseError(shown, line,
                       at + "vertex index " + index + " is before the first vertex (" +
                           std::to_string(defined) + " defined so far)");
    return defined - static_cast<std::size_t>(back);
  }
  return static_cast<std::size_t>(i - 1);
}

}  // namespace

MeshData read_obj(std::istream& in, const std::string& shown) {
  MeshData mesh;
  std::vector<std::size_t> face_lines;  // where each face was, for the range check at the end
  std::vector<std::string> w;
  std::size_t line = 0, start = 0;
  while (next_statement(in, line, start, w)) {
    const std::string& key = w[0];
    if (key == "v") {
      const std::string at = "vertex " + std::to_string(mesh.vertices.size() + 1) + ": ";
      if (w.size() < 4)
        throw ParseError(shown, start,
                         at + "expected 3 numbers (x y z), got " + std::to_string(w.size() - 1));
      geometry::Point p;
      for (std::size_t k = 1; k < w.size(); ++k) {
        Rational q;
        const NumberStatus s = parse_rational_status(w[k], q);
        if (s != NumberStatus::ok) throw ParseError(shown, start, at + number_fault(s, w[k]));
        if (k <= 3) p.push_back(q);
      }
      mesh.vertices.push_back(p);
    } else if (key == "f" || key == "fo") {
      const std::size_t f = mesh.faces.size();
      if (w.size() < 4)
        throw ParseError(shown, start,
                         "face " + std::to_string(f) + ": a face needs at least 3 vertices, got " +
                             std::to_string(w.size() - 1));
      std::vector<std::size_t> face;
      face.reserve(w.size() - 1);
      for (std::size_t k = 1; k < w.size(); ++k)
        face.push_back(vertex_reference(w[k], mesh.vertices.size(), f, shown, start));
      mesh.faces.push_back(std::move(face));
      face_lines.push_back(start);
    } else if (one_of(key, {"cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm",
                            "trim", "hole", "scrv", "sp", "end", "con"})) {
      throw ParseError(shown, start,
                       "'" + key +
                           "': free-form curves and surfaces are not supported (only polygons: "
                           "'v' and 'f')");
    } else if (!one_of(key, {"vt",     "vn",       "vp",       "g",          "o",         "s",
                             "mg",     "usemtl",   "mtllib",   "l",          "p",         "lod",
                             "bevel",  "c_interp", "d_interp", "shadow_obj", "trace_obj", "maplib",
                             "usemap", "ctech",    "stech"})) {
      throw ParseError(shown, start, "unknown OBJ statement '" + key + "'");
    }
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (const std::size_t v : mesh.faces[f])
      if (v >= mesh.vertices.size())
        throw ParseError(shown, face_lines[f],
                         "face " + std::to_string(f) + ": vertex index " + std::to_string(v + 1) +
                             " is out of range (there are " + std::to_string(mesh.vertices.size()) +
                             " vertices)");
  return mesh;
}

}  // namespace polycone::detail
