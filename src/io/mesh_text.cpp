// OFF files, and the exact reading of mesh numbers.
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "mesh_readers.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::detail {

namespace {

template <class F>
Rational shortest(F x, const std::string& shown, const std::string& what) {
  if (!std::isfinite(x)) throw ParseError(shown, 0, what + ": not a finite number");
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest round trip
  Rational q;
  parse_rational(std::string(buf, r.ptr), q);
  return q;
}

// The next line that is not blank or a comment ('#' to the end of the line), split into words.
bool next_words(std::istream& in, std::size_t& line, std::vector<std::string>& words) {
  std::string text;
  while (std::getline(in, text)) {
    ++line;
    const auto hash = text.find('#');
    if (hash != std::string::npos) text.resize(hash);
    std::istringstream split(text);
    words.clear();
    for (std::string w; split >> w;) words.push_back(w);
    if (!words.empty()) return true;
  }
  return false;
}

std::size_t count(const std::string& word, const std::string& shown, std::size_t line,
                  const char* what) {
  std::size_t n = 0;
  const auto r = std::from_chars(word.data(), word.data() + word.size(), n);
  if (r.ec != std::errc() || r.ptr != word.data() + word.size())
    throw ParseError(shown, line, std::string("expected ") + what + ", got '" + word + "'");
  return n;
}

}  // namespace

Rational shortest_decimal(double x, const std::string& shown, const std::string& what) {
  return shortest(x, shown, what);
}
Rational shortest_decimal(float x, const std::string& shown, const std::string& what) {
  return shortest(x, shown, what);
}

MeshData read_off(std::istream& in, const std::string& shown) {
  std::size_t line = 0;
  std::vector<std::string> w;
  if (!next_words(in, line, w) || w[0] != "OFF")
    throw ParseError(shown, line, "an OFF file starts with the word OFF");
  w.erase(w.begin());
  if (w.empty() && !next_words(in, line, w))
    throw ParseError(shown, line, "missing the counts line");
  if (w.size() < 2) throw ParseError(shown, line, "expected the counts 'vertices faces [edges]'");
  const std::size_t nv = count(w[0], shown, line, "the number of vertices");
  const std::size_t nf = count(w[1], shown, line, "the number of faces");
  MeshData mesh;
  for (std::size_t i = 0; i < nv; ++i) {
    if (!next_words(in, line, w))
      throw ParseError(
          shown, line,
          "the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    if (w.size() < 3)
      throw ParseError(shown, line, "vertex " + std::to_string(i) + ": expected 3 numbers");
    geometry::Point p;
    for (std::size_t k = 0; k < 3; ++k) {
      Rational q;
      const NumberStatus s = parse_rational_status(w[k], q);
      if (s != NumberStatus::ok)
        throw ParseError(shown, line, "vertex " + std::to_string(i) + ": " + number_fault(s, w[k]));
      p.push_back(q);
    }
    mesh.vertices.push_back(p);
  }
  for (std::size_t f = 0; f < nf; ++f) {
    if (!next_words(in, line, w))
      throw ParseError(
          shown, line,
          "the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const std::size_t k = count(w[0], shown, line, "a face's vertex count");
    if (k > w.size() - 1)  // (not k + 1 > w.size(): a count of 2^64 - 1 would wrap)
      throw ParseError(
          shown, line,
          "face " + std::to_string(f) + ": expected " + std::to_string(k) + " vertex indices");
    std::vector<std::size_t> face;
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t v = count(w[j + 1], shown, line, "a vertex index");
      if (v >= nv)
        throw ParseError(shown, line,
                         "face " + std::to_string(f) + ": vertex index " + std::to_string(v) +
                             " is out of range (there are " + std::to_string(nv) + " vertices)");
      face.push_back(v);
    }
    mesh.faces.push_back(face);
  }
  return mesh;
}

}  // namespace polycone::detail
