// The options of cddlib's, cdd+'s and lrs's file formats (issue 26): each is honoured exactly
// (linearity and its synonyms, hull, lrs's nonnegative, maximize/minimize as an exact LP with
// its certificate), accepted because it changes no answer, or refused naming it and its line.
// LP answers are checked against cddlib: the optimum against the best vertex of cddlib's
// vertex enumeration, and each certificate by its definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/cdd_file.hpp"
#include "support/cdd_oracle.hpp"

namespace polycone {
namespace {

io::CddMatrix read(const std::string& text, bool allow_objective = false) {
  std::istringstream in(text);
  io::CddReadOptions options;
  options.allow_objective = allow_objective;
  return io::read_cdd(in, "t.ine", options);
}

// Reading `text` throws a ParseError at `line` whose fault contains `phrase`.
void expect_error(const std::string& text, std::size_t line, const std::string& phrase,
                  bool allow_objective = true) {
  try {
    read(text, allow_objective);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.fault().find(phrase), std::string::npos)
        << "fault: " << e.fault() << "\nexpected phrase: " << phrase;
  }
}

const std::string kSquareRows = "begin\n 2 3 integer\n 1 -1 0\n 1 0 -1\nend\n";

std::vector<Rational> row_of(std::initializer_list<int> entries) {
  std::vector<Rational> row;
  for (const int e : entries) row.emplace_back(e);
  return row;
}

// ---- options that change no answer ----

TEST(CddOptions, VerbosityOrderAndArithmeticOptionsChangeNothing) {
  const io::CddMatrix plain = read("H-representation\n" + kSquareRows);
  const io::CddMatrix with =
      read("name line\ndigits 100\nH-representation\n" + kSquareRows +
           "* a comment\nlexmin\nminindex\nrandom 7\ndebug 0 0\nverbose\ndynout_off\nlogfile_on\n"
           "zero_tolerance 1e-6\nnondegenerate\nstartingcobasis 1 2\ncache 10\nseed 3\n"
           "checkpoint 60\ndual_simplex\n");
  EXPECT_EQ(with.rows, plain.rows);
  EXPECT_EQ(with.representation, plain.representation);
  EXPECT_EQ(with.linearity, plain.linearity);
  EXPECT_EQ(with.objective, io::CddObjective::none);
}

TEST(CddOptions, LinearitySynonymsOfCddlib) {
  for (const std::string word : {"linearity", "equality", "partial_enum", "partial_enumeration"}) {
    const io::CddMatrix before = read(word + " 1 2\n" + kSquareRows);
    EXPECT_EQ(before.linearity, (std::vector<std::size_t>{1})) << word;
    const io::CddMatrix after = read(kSquareRows + word + " 1 1\n");
    EXPECT_EQ(after.linearity, (std::vector<std::size_t>{0})) << word;
  }
}

// ---- refused options ----

TEST(CddOptions, EveryRefusedOptionNamesItselfAndItsLine) {
  for (const std::string word :
       {"incidence",         "#incidence",    "input_incidence", "adjacency",     "#adjacency",
        "input_adjacency",   "postanalysis",  "printcobasis",    "printslack",    "allbases",
        "geometric",         "countonly",     "volume",          "triangulation", "voronoi",
        "find_interior",     "maxdepth",      "mindepth",        "maxoutput",     "maxcobases",
        "truncate",          "bound",         "estimates",       "restart",       "dualperturb",
        "strict_inequality", "redund",        "redund_list",     "project",       "eliminate",
        "extract",           "preprojection", "integervertices", "tope_listing"}) {
    // after end: line 8; the option's arguments do not matter
    expect_error("H-representation\n" + kSquareRows + "* options\n" + word + " 1 1\n", 8,
                 "option `" + word + "` is not supported (");
    // before begin, where cddlib and lrs skip it: refused too, not dropped
    expect_error("cube\n" + word + " 1 1\nH-representation\n" + kSquareRows, 2,
                 "option `" + word + "` is not supported before 'begin'");
  }
}

TEST(CddOptions, UnknownWordsAfterEndAreRefused) {
  expect_error(kSquareRows + "maximise\n 0 1 1\n", 6, "unknown option 'maximise' after 'end'");
  expect_error(kSquareRows + " 0 1 1\n", 6, "a number after 'end'");
  expect_error(kSquareRows + "V-representation\n", 6, "it belongs before 'begin'");
  expect_error(kSquareRows + "begin\n", 6, "a cdd file holds one matrix");
  // what follows "end" on its line is an option too, as cddlib reads it: never dropped
  expect_error("begin\n 2 3 integer\n 1 -1 0\n 1 0 -1\nend adjacency\n", 5,
               "option `adjacency` is not supported");
  EXPECT_EQ(read("begin\n 2 3 integer\n 1 -1 0\n 1 0 -1\nend maximize 0 1 1\n", true).objective,
            io::CddObjective::maximize);
  EXPECT_EQ(read("begin\n 2 3 integer\n 1 -1 0\n 1 0 -1\nend * a comment\n").rows.size(), 2u);
  // and lrs reads the keywords before "begin" as words: several may share a line
  const io::CddMatrix shared = read("V-representation hull\n" + kSquareRows);
  EXPECT_EQ(shared.representation, io::Representation::V);
  EXPECT_EQ(read("H-representation nonnegative\n" + kSquareRows).rows.size(), 4u);
  // free text before begin is the name and comments, as in cddlib and lrs
  EXPECT_EQ(read("The unit square\nNumber of rows 2\n" + kSquareRows).rows.size(), 2u);
}

// ---- nonnegative (lrs) ----

TEST(CddOptions, NonnegativeAddsTheRowsXiAtLeastZero) {
  // the example of issue 26: lrs gives the unit square
  const io::CddMatrix m = read("nonnegative\nH-representation\n" + kSquareRows);
  ASSERT_EQ(m.rows.size(), 4u);
  EXPECT_EQ(m.rows[2], row_of({0, 1, 0}));
  EXPECT_EQ(m.rows[3], row_of({0, 0, 1}));
  const SpanForm vertices = testing::cdd_span_form(io::face_form_of(m));
  std::set<std::vector<Integer>> points;
  for (const Vector& r : vertices.rays) {
    ASSERT_GT(r[0], 0);  // no ray: a polytope
    points.insert({r[1] / r[0], r[2] / r[0]});
  }
  EXPECT_TRUE(vertices.lines.empty());
  EXPECT_EQ(points, (std::set<std::vector<Integer>>{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
  // and polycone's conversion agrees
  const io::CddMatrix v = convert(m);
  EXPECT_EQ(v.rows.size(), 4u);
  for (const auto& row : v.rows) EXPECT_EQ(row[0], 1);
}

TEST(CddOptions, NonnegativeOnACone) {
  const io::CddMatrix m = read("nonnegative\nbegin\n 1 3 integer\n 0 1 -1\nend\n");
  ASSERT_EQ(m.rows.size(), 3u);
  EXPECT_EQ(m.rows[1], row_of({0, 1, 0}));
  EXPECT_EQ(m.rows[2], row_of({0, 0, 1}));
}

TEST(CddOptions, NonnegativeRefusals) {
  expect_error("V-representation\nnonnegative\nbegin\n 1 3 integer\n 1 0 0\nend\n", 2,
               "not supported for a V-representation");
  expect_error("nonnegative\nlinearity 1 1\n" + kSquareRows, 1, "not supported with `linearity`");
  expect_error("H-representation\n" + kSquareRows + "nonnegative\n", 7,
               "not supported after 'end'");
}

// ---- hull ----

TEST(CddOptions, HullMeansAVRepresentation) {
  EXPECT_EQ(read("hull\n" + kSquareRows).representation, io::Representation::V);
  EXPECT_EQ(read(kSquareRows + "hull\n").representation, io::Representation::V);
  EXPECT_EQ(read("V-representation\n" + kSquareRows + "hull\n").representation,
            io::Representation::V);
  expect_error("H-representation\nhull\n" + kSquareRows, 2, "conflicting representations");
}

// ---- maximize / minimize ----

TEST(CddOptions, ObjectiveIsReadExactlyAcrossLines) {
  const io::CddMatrix m =
      read("H-representation\n" + kSquareRows + "minimize\n 1/2\n 0.1 -3\n", true);
  EXPECT_EQ(m.objective, io::CddObjective::minimize);
  EXPECT_EQ(m.objective_line, 7u);
  ASSERT_EQ(m.objective_row.size(), 3u);
  EXPECT_EQ(m.objective_row[0], Rational(1, 2));
  EXPECT_EQ(m.objective_row[1], Rational(1, 10));
  EXPECT_EQ(m.objective_row[2], Rational(-3));
  // written after end, and read back the same
  std::istringstream back(io::to_cdd_string(m));
  const io::CddMatrix again = io::read_cdd(back, "back", io::CddReadOptions{true});
  EXPECT_EQ(again.objective, m.objective);
  EXPECT_EQ(again.objective_row, m.objective_row);
  EXPECT_EQ(again.rows, m.rows);
}

TEST(CddOptions, ObjectiveRefusals) {
  expect_error(kSquareRows + "maximize\n 0 1\n", 6, "needs the 3 numbers c_0 .. c_2");
  expect_error(kSquareRows + "maximize 0 1 1 1\n", 6, "found more: '1'");
  expect_error(kSquareRows + "maximize 0 x 1\n", 6, "'x' is not a number (option `maximize`");
  expect_error(kSquareRows + "maximize 0 1 1\nminimize 0 1 1\n", 7, "a second objective: line 6");
  expect_error("V-representation\n" + kSquareRows + "maximize 0 1 1\n", 7,
               "not supported for a V-representation");
  expect_error(kSquareRows + "lponly\n", 6, "needs `maximize` or `minimize`");
  // a reader that does not solve LPs refuses the objective instead of dropping it
  expect_error(kSquareRows + "maximize 0 1 1\n", 6, "`polycone convert FILE` solves it", false);
  EXPECT_EQ(read(kSquareRows + "maximize 0 1 1\nlponly\n", true).objective,
            io::CddObjective::maximize);
}

// ---- the LP, against cddlib ----

struct Oracle {
  lp::Status status = lp::Status::infeasible;
  Rational value;  // optimal
};

// The LP's answer from cddlib's vertex enumeration of the homogenized cone
// {(t, x) : t b_i + a_i . x >= 0, t >= 0}: a point of P is a generator with t > 0.
Oracle oracle(const io::CddMatrix& m) {
  const std::size_t n = m.cols;
  FaceForm face;
  face.dim = n;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    std::vector<Rational> negated;
    for (const Rational& x : m.rows[i]) negated.push_back(-x);
    Vector a = primitive_integer_vector(negated);
    const bool eq = std::find(m.linearity.begin(), m.linearity.end(), i) != m.linearity.end();
    (eq ? face.equalities : face.inequalities).push_back(a);
  }
  Vector t(n, Integer(0));
  t[0] = -1;
  face.inequalities.push_back(t);
  const SpanForm s = testing::cdd_span_form(face);
  const bool maximize = m.objective == io::CddObjective::maximize;
  const auto f_dir = [&](const Vector& r) {
    Rational v = 0;
    for (std::size_t j = 1; j < n; ++j) v += m.objective_row[j] * Rational(r[j]);
    return maximize ? v : -v;
  };
  Oracle o;
  bool any_point = false;
  for (const Vector& r : s.rays) any_point = any_point || r[0] > 0;
  if (!any_point) return o;
  for (const Vector& l : s.lines) {
    if (f_dir(l) != 0) {
      o.status = lp::Status::unbounded;
      return o;
    }
  }
  for (const Vector& r : s.rays) {
    if (r[0] == 0 && f_dir(r) > 0) {
      o.status = lp::Status::unbounded;
      return o;
    }
  }
  o.status = lp::Status::optimal;
  bool first = true;
  for (const Vector& r : s.rays) {
    if (r[0] <= 0) continue;
    Rational v = m.objective_row[0];
    for (std::size_t j = 1; j < n; ++j) v += m.objective_row[j] * Rational(r[j]) / Rational(r[0]);
    if (first || (maximize ? v > o.value : v < o.value)) o.value = v;
    first = false;
  }
  return o;
}

bool is_lin(const io::CddMatrix& m, std::size_t i) {
  return std::find(m.linearity.begin(), m.linearity.end(), i) != m.linearity.end();
}

Rational row_at(const io::CddMatrix& m, std::size_t i, const std::vector<Rational>& x) {
  Rational v = m.rows[i][0];
  for (std::size_t j = 1; j < m.cols; ++j) v += m.rows[i][j] * x[j - 1];
  return v;
}

// The certificate of each status, by its definition (cdd_cone.hpp).
void check_certificate(const io::CddMatrix& m, const io::CddLpResult& r) {
  const std::size_t d = m.cols - 1;
  const bool maximize = m.objective == io::CddObjective::maximize;
  const auto feasible = [&](const std::vector<Rational>& x) {
    ASSERT_EQ(x.size(), d);
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
      const Rational v = row_at(m, i, x);
      if (is_lin(m, i)) {
        EXPECT_EQ(v, 0) << "row " << i + 1;
      } else {
        EXPECT_GE(v, 0) << "row " << i + 1;
      }
    }
  };
  if (r.status == lp::Status::unbounded) {
    feasible(r.x);
    ASSERT_EQ(r.direction.size(), d);
    Rational gain = 0;
    for (std::size_t j = 0; j < d; ++j) gain += m.objective_row[j + 1] * r.direction[j];
    EXPECT_GT(maximize ? gain : -gain, 0);
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
      Rational v = 0;
      for (std::size_t j = 0; j < d; ++j) v += m.rows[i][j + 1] * r.direction[j];
      if (is_lin(m, i)) {
        EXPECT_EQ(v, 0);
      } else {
        EXPECT_GE(v, 0);
      }
    }
    return;
  }
  ASSERT_EQ(r.y.size(), m.rows.size());
  std::vector<Rational> combination(d, Rational(0));
  Rational rhs = 0;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    if (!is_lin(m, i)) {
      const bool sign_ok =
          r.status == lp::Status::infeasible || maximize ? r.y[i] >= 0 : r.y[i] <= 0;
      EXPECT_TRUE(sign_ok) << "row " << i + 1 << ": " << r.y[i];
    }
    rhs += r.y[i] * m.rows[i][0];
    for (std::size_t j = 0; j < d; ++j) combination[j] += r.y[i] * m.rows[i][j + 1];
  }
  if (r.status == lp::Status::infeasible) {
    for (const Rational& x : combination) EXPECT_EQ(x, 0);
    EXPECT_LT(rhs, 0);
    return;
  }
  feasible(r.x);
  Rational fx = m.objective_row[0];
  for (std::size_t j = 0; j < d; ++j) fx += m.objective_row[j + 1] * r.x[j];
  EXPECT_EQ(fx, r.value);
  for (std::size_t j = 0; j < d; ++j) EXPECT_EQ(combination[j], -m.objective_row[j + 1]);
  EXPECT_EQ(m.objective_row[0] + rhs, r.value);
}

TEST(CddLp, KnownAnswers) {
  const io::CddMatrix cube = read(
      "begin\n 6 4 integer\n 1 1 0 0\n 1 0 1 0\n 1 0 0 1\n 1 -1 0 0\n 1 0 -1 0\n 1 0 0 -1\n"
      "end\nmaximize\n 0 1 1 1\n",
      true);
  const io::CddLpResult r = io::solve_cdd_lp(cube);
  ASSERT_EQ(r.status, lp::Status::optimal);
  EXPECT_EQ(r.value, 3);
  EXPECT_EQ(r.x, (std::vector<Rational>{1, 1, 1}));
  check_certificate(cube, r);
  const io::CddMatrix infeasible =
      read("begin\n 2 2 integer\n -2 1\n 1 -1\nend\nminimize 0 1\n", true);
  const io::CddLpResult i = io::solve_cdd_lp(infeasible);
  EXPECT_EQ(i.status, lp::Status::infeasible);
  check_certificate(infeasible, i);
  // nonnegative's rows take part in the LP: min x + y over the square [0, 1]^2 is 0
  const io::CddMatrix square = read("nonnegative\n" + kSquareRows + "minimize 0 1 1\n", true);
  const io::CddLpResult s = io::solve_cdd_lp(square);
  ASSERT_EQ(s.status, lp::Status::optimal);
  EXPECT_EQ(s.value, 0);
  check_certificate(square, s);
}

TEST(CddLp, RandomLpsAgreeWithCddlib) {
  std::mt19937_64 rng(2026);
  std::uniform_int_distribution<int> u(-4, 4);
  int counts[3] = {0, 0, 0};
  for (int k = 0; k < 300; ++k) {
    io::CddMatrix m;
    m.cols = 2 + rng() % 3;
    const std::size_t rows = rng() % 8;
    for (std::size_t i = 0; i < rows; ++i) {
      std::vector<Rational> row(m.cols);
      for (auto& x : row) x = u(rng);
      if (k % 4 == 0) row[0] = 0;  // degenerate: every row through the origin
      m.rows.push_back(row);
      if (rng() % 6 == 0) m.linearity.push_back(i);
    }
    m.objective = rng() % 2 == 0 ? io::CddObjective::maximize : io::CddObjective::minimize;
    m.objective_row.resize(m.cols);
    for (auto& x : m.objective_row) {
      x = Rational(u(rng), 1 + rng() % 3);
      x.canonicalize();
    }
    io::CddLpResult r;
    try {
      r = io::solve_cdd_lp(m);
    } catch (const std::exception& e) {
      FAIL() << e.what() << "\n" << io::to_cdd_string(m);
    }
    const Oracle o = oracle(m);
    ASSERT_EQ(r.status, o.status) << "case " << k << "\n" << io::to_cdd_string(m);
    if (r.status == lp::Status::optimal) {
      EXPECT_EQ(r.value, o.value) << io::to_cdd_string(m);
    }
    check_certificate(m, r);
    ++counts[static_cast<int>(r.status)];
  }
  for (const int c : counts) EXPECT_GE(c, 20);  // every status is exercised
}

TEST(CddLp, WrittenInCddlibsLayout) {
  const io::CddMatrix m = read("begin\n 2 2 integer\n -2 1\n 1 -1\nend\nminimize 0 1\n", true);
  std::ostringstream out;
  io::write_cdd_lp_result(out, m, io::solve_cdd_lp(m));
  const std::string text = out.str();
  EXPECT_NE(text.find("* minimization is chosen\n"), std::string::npos) << text;
  EXPECT_NE(text.find("* Objective function is\n 0 + 1 X[  1]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("* LP status: LP is inconsistent.\n"), std::string::npos) << text;
  // the two rows together read 0 >= 1: y = (1, 1)
  EXPECT_NE(text.find("begin\n  dual_direction\n    1 :  1\n    2 :  1\nend\n"), std::string::npos)
      << text;
}

}  // namespace
}  // namespace polycone
