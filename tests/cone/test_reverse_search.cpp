// Reverse search in pieces (src/cone/reverse_search.hpp: ReverseSearchTree;
// polycone/cone/subtree_search.hpp: SubtreeDriver): the tree cut into budgeted subtrees,
// explored in any order, gives one run's rays byte for byte, visits every node once, and
// the counts are the closed forms' (the cube's 2^d vertices, the cross polytope's 2d, the
// product of simplices' (a+1)(b+1), Gale's count of the cyclic polytope's facets).
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <optional>
#include <random>
#include <stdexcept>

#include "cone/exact_rows.hpp"
#include "cone/reverse_search.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/cone/subtree_search.hpp"
#include "polycone/core/errors.hpp"
#include "support/families.hpp"
#include "support/random_cones.hpp"

namespace polycone {
namespace {

using detail::Int128;
using detail::ReverseSearchLimits;
using detail::ReverseSearchStats;
using detail::ReverseSearchTree;
using detail::Rows;

template <class T>
Rows<T> rows_of(const FaceForm& f) {
  return detail::prepare<T>(detail::RowsRef{f.dim, f.inequalities, f.equalities}, RowOrder::lex_min,
                            /*project_always=*/true);
}

// The tree in pieces of `budget`, the frontier as a queue (fifo) or a stack: the merged
// rays, and the pieces' counts.
template <class T>
struct Split {
  detail::DDResult<T> rays;
  std::size_t pieces = 0, bases = 0;
};

template <class T>
Split<T> split(const Rows<T>& rows, const SubtreeBudget& budget, bool fifo) {
  Split<T> out;
  ReverseSearchTree<T> tree(rows, ReverseSearchLimits{1000000});
  std::vector<std::vector<T>> found;
  if (!tree.empty()) {
    std::deque<SearchBasis> work{tree.root()};
    while (!work.empty()) {
      SearchBasis b = fifo ? work.front() : work.back();
      if (fifo)
        work.pop_front();
      else
        work.pop_back();
      detail::SubtreeRays<T> piece = tree.explore(b, budget);
      ++out.pieces;
      out.bases += piece.stats.bases;
      found.push_back(std::move(piece.rays));
      for (SearchBasis& f : piece.frontier) work.push_back(std::move(f));
    }
  }
  std::vector<const std::vector<T>*> refs;
  refs.reserve(found.size());
  for (const auto& f : found) refs.push_back(&f);
  out.rays = detail::merge_pieces<T>(rows.dd_dim, refs);
  return out;
}

// Every cut of the tree against one run: the same rays, every node visited once; and the
// tree really cut (more than one piece) where it has more nodes than the budget.
template <class T>
void expect_pieces_equal_one_run(const FaceForm& f) {
  const Rows<T> rows = rows_of<T>(f);
  ReverseSearchStats one;
  const detail::DDResult<T> whole =
      detail::reverse_search<T>(rows, ReverseSearchLimits{1000000}, &one);
  for (const SubtreeBudget budget : {SubtreeBudget{1, 0}, SubtreeBudget{3, 0}, SubtreeBudget{0, 1},
                                     SubtreeBudget{0, 2}, SubtreeBudget{5, 2}}) {
    for (const bool fifo : {true, false}) {
      SCOPED_TRACE(::testing::Message() << "budget " << budget.max_bases << " nodes, depth "
                                        << budget.max_depth << (fifo ? ", fifo" : ", lifo"));
      const Split<T> s = split<T>(rows, budget, fifo);
      EXPECT_EQ(s.rays.rays, whole.rays);
      EXPECT_EQ(s.bases, one.bases) << "each node visited once";
      if (budget.max_bases == 1) {
        EXPECT_EQ(s.pieces, one.bases) << "one piece per node";
      }
      if (budget.max_bases != 0 && one.bases > budget.max_bases) {
        EXPECT_GT(s.pieces, 1u);
      }
    }
  }
}

TEST(ReverseSearchPieces, EqualOneRunOnTheClosedFormFamilies) {
  using namespace families;
  for (std::size_t d = 2; d <= 5; ++d) {
    const FaceForm cube = homogenized_face(cube_h(d));
    EXPECT_EQ(
        detail::reverse_search<std::int64_t>(rows_of<std::int64_t>(cube), {1000000}).ray_count(),
        std::size_t(1) << d);
    expect_pieces_equal_one_run<std::int64_t>(cube);
    const FaceForm cross = homogenized_face(cross_h(d));  // each vertex in 2^(d-1) facets
    EXPECT_EQ(split<std::int64_t>(rows_of<std::int64_t>(cross), {2, 0}, true).rays.ray_count(),
              2 * d);
    expect_pieces_equal_one_run<std::int64_t>(cross);
    expect_pieces_equal_one_run<mpz_class>(cross);
  }
  const FaceForm p = homogenized_face(product_of_simplices_h(3, 3));
  EXPECT_EQ(split<Int128>(rows_of<Int128>(p), {2, 0}, false).rays.ray_count(), 16u);
  expect_pieces_equal_one_run<Int128>(p);
  // the facets of C(10, 4): the rows are the polytope's vertices (its polar)
  const SpanForm cyc = homogenized_span(cyclic_v(10, 4));
  const FaceForm polar{cyc.dim, cyc.rays, {}};
  EXPECT_EQ(Integer(static_cast<long>(
                split<std::int64_t>(rows_of<std::int64_t>(polar), {3, 0}, true).rays.ray_count())),
            cyclic_facets(10, 4));
  expect_pieces_equal_one_run<std::int64_t>(polar);
}

TEST(ReverseSearchPieces, EqualOneRunOnRandomDegenerateCones) {
  std::mt19937_64 rng(3203);
  for (int c = 0; c < 40; ++c) {
    testing::RandomConeSpec s;
    s.dim = 3 + c % 4;
    s.rows = s.dim + 2 + rng() % (2 * s.dim);
    s.max_abs = 1 + c % 4;
    s.degenerate = c % 2 == 0;
    s.equalities = c % 5 == 3 ? 1 : 0;
    SCOPED_TRACE(::testing::Message() << "case " << c);
    FaceForm f = testing::random_face_form(rng, s);
    for (auto& a : f.inequalities) a[0] = -1 - static_cast<long>(rng() % 5);
    expect_pieces_equal_one_run<std::int64_t>(f);
  }
}

TEST(ReverseSearchPieces, AStartThatIsNotABasisIsRefused) {
  const Rows<std::int64_t> rows = rows_of<std::int64_t>(
      families::homogenized_face(families::cube_h(3)));  // 6 slacks, 3 cobasic
  ReverseSearchTree<std::int64_t> tree(rows, ReverseSearchLimits{1000});
  ASSERT_EQ(tree.root().size(), 3u);
  EXPECT_THROW(tree.explore(SearchBasis{0, 1}), std::invalid_argument);     // too few
  EXPECT_THROW(tree.explore(SearchBasis{2, 1, 0}), std::invalid_argument);  // not increasing
  EXPECT_THROW(tree.explore(SearchBasis{0, 1, 9}), std::invalid_argument);  // no such slack
  // x_i <= 1 and -x_i <= 1 for the same i are parallel: never both cobasic. The rows'
  // order is lex_min's, so find such a pair by trying: some 3-subset must be singular.
  int singular = 0;
  for (std::uint32_t a = 0; a < 6; ++a)
    for (std::uint32_t b = a + 1; b < 6; ++b)
      for (std::uint32_t c = b + 1; c < 6; ++c) {
        try {
          tree.explore(SearchBasis{a, b, c});
        } catch (const std::invalid_argument&) {
          ++singular;
        }
      }
  // of the C(6, 3) = 20 triples, those with both facets of some axis: 3 axes x 4 = 12
  EXPECT_EQ(singular, 12);
}

// A driver as a process pool would be: pieces of at most `max_bases` nodes, from a queue,
// each explored by one of `workers` clones of the search in turn.
class QueueDriver : public SubtreeDriver {
 public:
  QueueDriver(std::size_t max_bases, std::size_t workers)
      : max_bases_(max_bases), workers_(workers) {}
  std::vector<SubtreePiece> run(SubtreeSearch& search) override {
    ++runs;
    std::vector<std::unique_ptr<SubtreeSearch>> clones;
    for (std::size_t w = 0; w < workers_; ++w) clones.push_back(search.clone());
    std::vector<SubtreePiece> out;
    std::deque<SearchBasis> work{search.root()};
    for (std::size_t k = 0; !work.empty(); ++k) {
      SubtreePiece p = clones[k % workers_]->explore(work.front(), SubtreeBudget{max_bases_, 0});
      work.pop_front();
      for (const SearchBasis& f : p.frontier) work.push_back(f);
      out.push_back(std::move(p));
    }
    pieces = out.size();
    // in any order: the last piece first
    std::reverse(out.begin(), out.end());
    return out;
  }
  int runs = 0;
  std::size_t pieces = 0;

 private:
  std::size_t max_bases_, workers_;
};

TEST(ReverseSearchPieces, ADriverGivesTheSameAnswerBothWays) {
  using namespace families;
  ConversionOptions rs;
  rs.method = ConversionMethod::reverse_search;
  for (const FaceForm& f : {homogenized_face(cube_h(4)), homogenized_face(cross_h(4)),
                            homogenized_face(product_of_simplices_h(2, 3))}) {
    QueueDriver driver(2, 3);
    ConversionOptions split_rs = rs;
    split_rs.subtree_driver = &driver;
    ConversionStats one, pieces;
    const SpanForm a = to_span_form(f, rs, &one);
    const SpanForm b = to_span_form(f, split_rs, &pieces);
    EXPECT_EQ(a.rays, b.rays);
    EXPECT_EQ(a.lines, b.lines);
    EXPECT_EQ(driver.runs, 1);
    EXPECT_GT(driver.pieces, 1u);
    EXPECT_TRUE(pieces.reverse_search);
    EXPECT_EQ(pieces.bases, one.bases);
    // and the polar way (span -> face), against the double description
    const SpanForm s{f.dim, f.inequalities, f.equalities};
    ConversionOptions dd;
    dd.method = ConversionMethod::double_description;
    const FaceForm back = to_face_form(s, split_rs);
    const FaceForm back_dd = to_face_form(s, dd);
    EXPECT_EQ(back.inequalities, back_dd.inequalities);
    EXPECT_EQ(back.equalities, back_dd.equalities);
    EXPECT_EQ(driver.runs, 2);
  }
  // {0}: no tree, the driver is not called
  QueueDriver driver(2, 1);
  ConversionOptions split_rs = rs;
  split_rs.subtree_driver = &driver;
  const FaceForm zero{2,
                      {{Integer(1), Integer(0)},
                       {Integer(-1), Integer(0)},
                       {Integer(0), Integer(1)},
                       {Integer(0), Integer(-1)}},
                      {}};
  EXPECT_TRUE(to_span_form(zero, split_rs).rays.empty());
  EXPECT_EQ(driver.runs, 0);
}

TEST(ReverseSearchPieces, PiecesThatOverflowAreExploredInWiderIntegers) {
  // entries near 2^40 (as ReverseSearch.LargeEntriesEscalateToWiderIntegers): pieces leave
  // 64 bits; the answer is the GMP run's
  std::mt19937_64 rng(8808);
  int wide = 0;
  for (int c = 0; c < 12; ++c) {
    testing::RandomConeSpec s;
    s.dim = 4 + c % 3;
    s.rows = 8 + rng() % 8;
    s.max_abs = 1 << 20;
    FaceForm f = testing::random_face_form(rng, s);
    for (auto& a : f.inequalities) a[0] = -(Integer(1) << 40) - static_cast<long>(rng() % 1000);
    ConversionOptions o;
    o.method = ConversionMethod::reverse_search;
    o.gmp_only = true;
    const SpanForm slow = to_span_form(f, o);
    o.gmp_only = false;
    QueueDriver driver(2, 2);
    o.subtree_driver = &driver;
    ConversionStats st;
    EXPECT_EQ(to_span_form(f, o, &st).rays, slow.rays) << "case " << c;
    wide += st.arithmetic != ArithmeticUsed::int64;
  }
  EXPECT_GT(wide, 0);  // some piece overflowed
}

// Work stealing as mpi_convert.cpp does it, in one process: each job explored whole, its
// walk asked every `every`-th poll to give a part away (SubtreeSplit), the parts given
// away explored as jobs in turn (a stack: the last given first), by `workers` clones.
class StealDriver : public SubtreeDriver, SubtreeSplit {
 public:
  StealDriver(std::size_t every, std::size_t workers) : every_(every), workers_(workers) {}
  std::vector<SubtreePiece> run(SubtreeSearch& search) override {
    std::vector<std::unique_ptr<SubtreeSearch>> clones;
    for (std::size_t w = 0; w < workers_; ++w) clones.push_back(search.clone());
    std::vector<SubtreePiece> out;
    jobs_ = {SearchJob{search.root(), std::nullopt}};
    for (std::size_t k = 0; !jobs_.empty(); ++k) {
      const SearchJob job = jobs_.back();
      jobs_.pop_back();
      out.push_back(clones[k % workers_]->explore(job, {}, this));
      EXPECT_TRUE(out.back().frontier.empty());  // no budget: nothing left
    }
    return out;
  }
  bool wanted() override {
    if (asked_) {  // given once at this poll
      asked_ = false;
      return false;
    }
    asked_ = ++polls_ % every_ == 0;
    return asked_;
  }
  void give(std::optional<SearchJob> job) override {
    if (!job) {
      ++none;
      return;
    }
    EXPECT_TRUE(job->from.has_value());
    ++given;
    jobs_.push_back(std::move(*job));
  }
  std::size_t given = 0, none = 0;

 private:
  std::size_t every_, workers_, polls_ = 0;
  bool asked_ = false;
  std::vector<SearchJob> jobs_;
};

TEST(ReverseSearchPieces, WalksThatGiveWorkAwayGiveOneRunsBytes) {
  using namespace families;
  ConversionOptions rs;
  rs.method = ConversionMethod::reverse_search;
  const SpanForm cyc = homogenized_span(cyclic_v(12, 4));
  for (const FaceForm& f :
       {homogenized_face(cube_h(6)), homogenized_face(cross_h(5)),
        homogenized_face(product_of_simplices_h(3, 4)), FaceForm{cyc.dim, cyc.rays, {}}}) {
    ConversionStats one;
    const SpanForm a = to_span_form(f, rs, &one);
    for (const std::size_t every : {1u, 2u, 7u, 1000000u}) {
      SCOPED_TRACE(::testing::Message() << "a part given away every " << every << " polls");
      StealDriver driver(every, 2);
      ConversionOptions steal = rs;
      steal.subtree_driver = &driver;
      ConversionStats st;
      EXPECT_EQ(to_span_form(f, steal, &st).rays, a.rays);
      EXPECT_EQ(st.bases, one.bases) << "each node visited once";
      if (every == 1000000u) {
        EXPECT_EQ(driver.given, 0u);
      } else {
        EXPECT_GT(driver.given, 0u);
      }
    }
  }
  // the cube's 2^d vertices and a cyclic polytope's facets (Gale's count), given away often
  StealDriver driver(3, 1);
  ConversionOptions steal = rs;
  steal.subtree_driver = &driver;
  EXPECT_EQ(to_span_form(homogenized_face(cube_h(7)), steal).rays.size(), 128u);
  EXPECT_EQ(Integer(static_cast<long>(to_face_form(cyc, steal).inequalities.size())),
            cyclic_facets(12, 4));
  EXPECT_GT(driver.given, 10u);
}

// Gives a part away at every `every`-th poll, keeping the parts.
class Giver : public SubtreeSplit {
 public:
  explicit Giver(std::size_t every) : every_(every) {}
  bool wanted() override {
    if (asked_) {
      asked_ = false;
      return false;
    }
    asked_ = ++polls_ % every_ == 0;
    return asked_;
  }
  void give(std::optional<SearchJob> job) override {
    if (job) parts.push_back(std::move(*job));
  }
  std::vector<SearchJob> parts;

 private:
  std::size_t every_, polls_ = 0;
  bool asked_ = false;
};

TEST(ReverseSearchPieces, AWalkGivenItsCutsSkipsWhatWasGivenAway) {
  // A piece explored again (as after an Overflow, in wider integers) with the cuts of its
  // first walk: the same nodes and rays, though it gives nothing away itself; and the
  // parts given away, explored, complete it to one run.
  using namespace families;
  const Rows<std::int64_t> rows = rows_of<std::int64_t>(homogenized_face(cube_h(6)));
  ReverseSearchStats one;
  const auto whole = detail::reverse_search<std::int64_t>(rows, {1000000}, &one);
  ASSERT_EQ(whole.ray_count(), 64u);
  ReverseSearchTree<std::int64_t> tree(rows, ReverseSearchLimits{1000000});
  for (const std::size_t every : {1u, 3u, 10u}) {
    SCOPED_TRACE(::testing::Message() << "every " << every);
    Giver giver(every);
    std::vector<detail::WalkCut> cuts;
    const SearchJob root{tree.root(), std::nullopt};
    const auto first = tree.explore(root, {}, &giver, &cuts);
    ASSERT_FALSE(cuts.empty());
    ASSERT_EQ(cuts.size(), giver.parts.size());
    EXPECT_LT(first.stats.bases, one.bases);
    std::vector<detail::WalkCut> again_cuts = cuts;
    const auto again = tree.explore(root, {}, nullptr, &again_cuts);
    EXPECT_EQ(again.stats.bases, first.stats.bases);
    EXPECT_EQ(again.rays, first.rays);
    EXPECT_EQ(again_cuts.size(), cuts.size());  // it gave nothing away
    // the parts, each explored whole: every node once in all
    std::size_t bases = first.stats.bases;
    std::vector<std::vector<std::int64_t>> found{first.rays};
    for (const SearchJob& part : giver.parts) {
      const auto p = tree.explore(part, {}, nullptr);
      bases += p.stats.bases;
      found.push_back(p.rays);
    }
    EXPECT_EQ(bases, one.bases);
    std::vector<const std::vector<std::int64_t>*> refs;
    refs.reserve(found.size());
    for (const auto& f : found) refs.push_back(&f);
    EXPECT_EQ(detail::merge_pieces<std::int64_t>(rows.dd_dim, refs).rays, whole.rays);
  }
}

template <class T>
void expect_threads_equal_one(const FaceForm& f) {
  const Rows<T> rows = rows_of<T>(f);
  ReverseSearchStats one;
  const auto whole = detail::reverse_search<T>(rows, {1000000}, &one);
  for (const unsigned threads : {2u, 3u}) {
    ReverseSearchLimits limits{1000000};
    limits.threads = threads;
    ReverseSearchStats many;
    EXPECT_EQ(detail::reverse_search<T>(rows, limits, &many).rays, whole.rays);
    EXPECT_EQ(many.bases, one.bases);
  }
}

TEST(ReverseSearchPieces, ThreadsGiveOneThreadsBytes) {
  // the 12-cube's 4096 vertices (one basis each: more than one round of pieces of 2000
  // bases), a cross polytope (degenerate), and C(16, 6)'s facets (Gale: 224)
  using namespace families;
  const SpanForm cyc = homogenized_span(cyclic_v(16, 6));
  expect_threads_equal_one<std::int64_t>(homogenized_face(cube_h(12)));
  expect_threads_equal_one<std::int64_t>(homogenized_face(cross_h(7)));
  expect_threads_equal_one<mpz_class>(FaceForm{cyc.dim, cyc.rays, {}});
  ConversionOptions two;
  two.method = ConversionMethod::reverse_search;
  two.threads = 2;
  EXPECT_EQ(Integer(static_cast<long>(to_face_form(cyc, two).inequalities.size())),
            cyclic_facets(16, 6));
  EXPECT_EQ(to_span_form(homogenized_face(cube_h(12)), two).rays.size(), 4096u);
}

TEST(ReverseSearchPieces, TheLimitIsOnTheWholeAnswer) {
  // the 6-cube's 64 vertices in pieces of 8 nodes with a limit of 63: a LimitError
  ConversionOptions o;
  o.method = ConversionMethod::reverse_search;
  o.max_rays = 63;
  QueueDriver driver(8, 1);
  o.subtree_driver = &driver;
  EXPECT_THROW(to_span_form(families::homogenized_face(families::cube_h(6)), o), LimitError);
  o.max_rays = 64;
  EXPECT_EQ(to_span_form(families::homogenized_face(families::cube_h(6)), o).rays.size(), 64u);
}

}  // namespace
}  // namespace polycone
