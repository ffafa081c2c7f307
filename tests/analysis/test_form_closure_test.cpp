// is_form_closed / form_closed_batch (the fast yes/no) against the exact conversion and
// against form_closure's classical answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "polycone/analysis/displacements.hpp"
#include "polycone/analysis/form_closure_test.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone {
namespace {

Scene from_example(const std::string& name) {
  return io::load_scene_file(std::string(POLYCONE_SOURCE_DIR) + "/examples/scenes/" + name);
}

bool closed_by_conversion(const Matrix& rows, std::size_t n) {
  const SpanForm s = to_span_form(FaceForm{n, rows, {}});
  return s.rays.empty() && s.lines.empty();
}

// n + 1 rows: n random ones and minus a combination of them with coefficients of random
// signs (all positive: closed when the n rows are independent). Some with entries past
// 2^26 (the double elimination gives way to the exact path), some rank-deficient.
Matrix dependent_rows(std::mt19937_64& rng, std::size_t n, int k) {
  const long range = k % 5 == 0 ? 100000000L : 6;
  std::uniform_int_distribution<long> u(-range, range);
  Matrix rows;
  for (std::size_t i = 0; i < n; ++i) {
    Vector v(n);
    for (auto& x : v) x = u(rng);
    rows.push_back(v);
  }
  if (k % 7 == 3) rows[1] = rows[0];  // rank < n
  Vector last(n, Integer(0));
  for (std::size_t i = 0; i < n; ++i) {
    long c = 1 + static_cast<long>(rng() % 4);
    if (k % 3 == 1 && i == rng() % n) c = -c;  // one coefficient of the wrong sign: open
    if (k % 11 == 4 && i == 0) c = 0;          // a zero coefficient: open
    for (std::size_t j = 0; j < n; ++j) last[j] -= c * rows[i][j];
  }
  rows.push_back(last);
  std::shuffle(rows.begin(), rows.end(), rng);
  return rows;
}

TEST(FormClosureTest, AgreesWithTheExactConversionOnDependentSets) {
  std::mt19937_64 rng(2026);
  int closed = 0, open = 0;
  for (int k = 0; k < 1500; ++k) {
    const std::size_t n = k % 2 ? 6 : 3;
    const Matrix rows = dependent_rows(rng, n, k);
    const bool expected = closed_by_conversion(rows, n);
    ASSERT_EQ(is_form_closed(rows, n), expected) << "case " << k;
    (expected ? closed : open)++;
  }
  EXPECT_GT(closed, 300);
  EXPECT_GT(open, 300);
}

TEST(FormClosureTest, OtherRowCountsAndBatches) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<long> u(-3, 3);
  std::vector<Matrix> sets;
  for (int k = 0; k < 400; ++k) {
    const std::size_t n = k % 2 ? 6 : 3;
    Matrix rows(rng() % (2 * n + 3));
    for (auto& r : rows) {
      r.resize(n);
      for (auto& x : r) x = u(rng);
    }
    if (k % 4 == 0) sets.push_back(dependent_rows(rng, n, k));
    sets.push_back(rows);
    EXPECT_EQ(is_form_closed(rows, n), closed_by_conversion(rows, n)) << "case " << k;
  }
  // one batch per dimension gives the single answers
  for (std::size_t n : {3u, 6u}) {
    std::vector<Matrix> same;
    for (const auto& s : sets)
      if (!s.empty() && s[0].size() == n) same.push_back(s);
    const std::vector<bool> batch = form_closed_batch(same, n);
    ASSERT_EQ(batch.size(), same.size());
    int closed = 0;
    for (std::size_t i = 0; i < same.size(); ++i) {
      EXPECT_EQ(batch[i], closed_by_conversion(same[i], n)) << i;
      closed += batch[i];
    }
    EXPECT_GT(closed, 10);
  }
}

TEST(FormClosureTest, ClassicalScenes) {
  const Scene cube = from_example("cube_7_contacts.json");
  EXPECT_TRUE(is_form_closed(cube));
  for (std::size_t r = 0; r < cube.contacts.size(); ++r) {
    Scene t = cube;
    t.contacts.erase(t.contacts.begin() + static_cast<long>(r));
    EXPECT_FALSE(is_form_closed(t)) << "without contact " << r;
  }
  const Scene square = from_example("square_4_contacts.json");
  EXPECT_TRUE(is_form_closed(square));
  // scenes with "any" contacts go through form_closure's tree
  for (const char* name : {"fig5.json", "block_in_corner.json", "peg_in_hole.json"}) {
    const Scene s = from_example(name);
    EXPECT_EQ(is_form_closed(s), form_closure(s).closed) << name;
  }
}

TEST(FormClosureTest, RowsOfTheWrongLengthAreAnError) {
  EXPECT_THROW(is_form_closed(Matrix{{1, 0, 0}, {0, 1}}, 3), InputError);
}

}  // namespace
}  // namespace polycone
