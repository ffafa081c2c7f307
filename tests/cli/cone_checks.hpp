#pragma once
// Helpers of test_cli_ops: reading back the cone files and the JSON certificates of the
// cone subcommands, exactly (numbers are integers or "p/q" strings).
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_cli.hpp"

namespace polycone {

using Json = nlohmann::json;
using RVector = std::vector<Rational>;

inline CliRun ops(const std::vector<std::string>& args) { return run_cli(args, kData / "cones"); }

// A temporary file name for one test; removed when it goes out of scope.
struct TempFile {
  explicit TempFile(const std::string& name)
      : path(fs::temp_directory_path() / ("polycone_test_cli_ops_" + name)) {
    fs::remove(path);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() { fs::remove(path); }
  fs::path path;
};

inline io::CddMatrix cone_file(const std::string& name) {
  return parse(slurp(kData / "cones" / name));
}

inline Json json_of(const CliRun& run) {
  const Json j = Json::parse(run.out, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(j.is_discarded()) << run.out;
  return j;
}

// A JSON number of the output: an integer, or an exact string "p/q" or "-12".
inline Rational rational_of(const Json& x) {
  if (x.is_number_integer()) return Rational(x.get<long>());
  Rational r;
  EXPECT_TRUE(x.is_string() && parse_rational(x.get<std::string>(), r)) << x.dump();
  return r;
}

inline RVector vector_of(const Json& a) {
  RVector v;
  for (const Json& x : a) v.push_back(rational_of(x));
  return v;
}

inline std::vector<RVector> matrix_of(const Json& a) {
  std::vector<RVector> m;
  for (const Json& row : a) m.push_back(vector_of(row));
  return m;
}

inline Rational dot(const RVector& a, const RVector& b) {
  EXPECT_EQ(a.size(), b.size());
  Rational sum = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) sum += a[i] * b[i];
  return sum;
}

inline RVector vec(std::initializer_list<int> entries) { return row_of(entries); }

// The face vectors a of a homogeneous H file (row `0 -a`), with a flag for equalities.
inline std::vector<RVector> face_vectors(const io::CddMatrix& h, bool equalities) {
  std::vector<RVector> out;
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    const bool lin = std::find(h.linearity.begin(), h.linearity.end(), i) != h.linearity.end();
    if (lin != equalities) continue;
    RVector a;
    for (std::size_t j = 1; j < h.rows[i].size(); ++j) a.push_back(-h.rows[i][j]);
    out.push_back(a);
  }
  return out;
}

// Is x in the cone of the H file `name`?
inline bool satisfies(const std::string& name, const RVector& x) {
  const io::CddMatrix h = cone_file(name);
  for (const RVector& a : face_vectors(h, false)) {
    if (sgn(dot(a, x)) > 0) return false;
  }
  for (const RVector& e : face_vectors(h, true)) {
    if (sgn(dot(e, x)) != 0) return false;
  }
  return true;
}

// The vectors u of a homogeneous V file (rows `0 u`), rays and lines alike.
inline std::vector<RVector> generators(const io::CddMatrix& v) {
  std::vector<RVector> out;
  for (const std::vector<Rational>& row : v.rows) out.emplace_back(row.begin() + 1, row.end());
  return out;
}

inline std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace polycone
