#pragma once
// Exact conversion between face and span form by the double description method
// (Motzkin et al.; Fukuda & Prodon), with combinatorial adjacency tests on zero sets, or by
// reverse search (Avis & Fukuda; ConversionMethod::reverse_search, src/cone/reverse_search.hpp).
//
// Arithmetic: integers throughout (fraction-free combination of rays, then division by
// the gcd). The computation first runs in checked 64-bit integers, then in checked
// 128-bit integers if an operation overflows, then in GMP; the answer is the same in
// every case, only the speed differs.
//
// Lineality: with fewer rows than half the dimension d, the lineality space (the kernel
// of the rows, of dimension d - r) is projected out before the method runs, in R^r on the
// rows restricted to r independent columns; and whenever it is larger than half the
// dimension its canonical basis and the rays' projections are computed from the rows'
// echelon form (O(m r d + (d - r) d) for m rows), never from d - r lines by elimination
// (cubic in d - r). So 10 rows in R^200 or one half-space in R^1999 cost about what their
// answer takes to write.
//
// Results are minimal and canonical:
//  - span form: one primitive integer ray per extreme ray, reduced orthogonally modulo
//    the lineality space, plus the reduced-row-echelon integer basis of the lineality
//    space; rays sorted lexicographically.
//  - face form: one primitive row per facet, reduced orthogonally modulo the implicit
//    equalities, plus the reduced-row-echelon integer basis of the equalities.
// So equal cones give identical bytes, on every run and machine.
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/cone/forms.hpp"

namespace polycone {

class SubtreeDriver;  // polycone/cone/subtree_search.hpp

/// Order in which the double description method inserts the rows.
enum class RowOrder {
  lex_min,    ///< cddlib's default: its row c = -a lexicographically smallest first
  max_index,  ///< rows in the order given, from the first
  /// the primitive integer rows by ascending sum of absolute values, ties in lex_min order
  /// (Normaliz orders generators by degree so); `automatic` turns to it where lex_min's
  /// intermediate cones grow large (bench/RESULTS.md section 22)
  min_norm,
};

/// How a conversion is computed (every method gives the same canonical answer).
enum class ConversionMethod {
  automatic,           ///< LP steps where they pay, then the DD or reverse search (below)
  double_description,  ///< the double description method alone
  reverse_search,      ///< Avis and Fukuda's reverse search alone (lrs's method)
};

/// Which integer width the conversion finished in (all give the same answer).
enum class ArithmeticUsed { int64, int128, gmp };

struct ConversionOptions {
  RowOrder order = RowOrder::lex_min;
  /// Largest number of rays held at any step of the computation. Intermediate cones can
  /// be much larger than the answer; past this a LimitError is thrown, long before memory
  /// runs out (a million rays of dimension 20 over 64 constraints take about 0.5 GB).
  std::size_t max_rays = 1'000'000;
  /// Force GMP from the start (for tests of the fast paths).
  bool gmp_only = false;
  /// automatic: before the double description, answer {0} at LP cost and drop rows proved
  /// redundant by exact LP certificates, where cheap signals say it pays (many rows against
  /// the dimension). double_description: the method alone. Both give the same answer.
  ConversionMethod method = ConversionMethod::automatic;
  /// automatic: where the redundancy removal's signals fire, the double description first
  /// runs alone, holding at most this many rays, and the LPs run only if it stops there
  /// (0: 2 (m + d) for m rows in R^d, bench/RESULTS.md section 14). 1 makes the LPs run
  /// whenever their signals fire (for tests of the LP steps).
  std::size_t trial_rays = 0;
  /// Threads for one conversion: the adjacency tests of a large step are split among
  /// them. The answer is the same, to the byte, for every count.
  unsigned threads = 1;
  /// With threads > 1: the work of a double description step (in tests of one word of two
  /// zero sets, about 0.5 ns each) from which its loops are split over the threads. 0: the
  /// default, 1e5 (bench/RESULTS.md section 26), and then the GMP tier's loops stay on one
  /// thread (split, they did not run faster: section 27); a value given splits every
  /// tier's loops from it, and lower values split small conversions too (the tests of the
  /// split loops). The answer is the same for every value.
  double parallel_grain = 0;
  /// Reverse search (method reverse_search, or automatic's fallback) in pieces by this
  /// driver, e.g. over MPI ranks (polycone/cone/subtree_search.hpp); the same answer. Null:
  /// in this process. With a driver, the estimate of the answer's size does not run.
  SubtreeDriver* subtree_driver = nullptr;
};

struct ConversionStats {
  std::size_t max_intermediate_rays = 0;  ///< the peak number of rays held
  /// Loops of the double description run over threads (ConversionOptions::threads > 1:
  /// the large steps' products, pair searches, adjacency tests and new rays); 0 on one.
  std::size_t parallel_loops = 0;
  /// The double description's signs of a.r (a row, r a ray) that the GMP tier proved from
  /// the numbers' copies in doubles, without the exact product (src/cone/
  /// double_description.hpp, classify_by_approximations); 0 in the machine tiers.
  std::size_t signs_from_doubles = 0;
  ArithmeticUsed arithmetic = ArithmeticUsed::int64;
  /// The dimension the double description ran in: the ambient one, or the rank r of the
  /// rows when the lineality space was projected out first (fewer rows than half the
  /// dimension: the method then never holds the d - r lines).
  std::size_t double_description_dim = 0;
  /// The cone {0} (face -> span) or the whole space (span -> face) was proved by one LP
  /// with Gordan's certificate, and the double description did not run.
  bool zero_by_lp = false;
  /// Rows dropped before the double description, each proved redundant by an LP.
  std::size_t redundant_rows_removed = 0;
  /// LPs of those steps left out because a float screen foresaw their answer: a direction
  /// strictly inside every row (the cone is not {0}), or a witness that a row is not
  /// redundant. The screens prove nothing; a skipped LP could only have proved something
  /// that the double description then finds anyway, so the answer is the same.
  std::size_t lps_spared = 0;
  /// The answer came from reverse search (method reverse_search, or automatic's choice),
  /// which visited this many bases; max_intermediate_rays is then the answer's size.
  bool reverse_search = false;
  std::size_t bases = 0;
  /// Reverse search's random probes of its tree, for the estimate of the answer's size
  /// (where the answer may not fit in max_rays; src/cone/reverse_search.hpp).
  std::size_t probes = 0;
  /// automatic chose reverse search because the double description's intermediate cones
  /// outgrew max_rays before its last row.
  bool after_rays_limit = false;
  /// automatic ran the double description with the rows in RowOrder::min_norm, because in
  /// lex_min order its intermediate cones outgrew 4 (m + d) rays (m rows in R^d) before
  /// three fifths of the rows.
  bool norm_order = false;
  /// automatic's answer came from the rows in the order given (RowOrder::max_index), run
  /// beside the first order once that had done much work, and finished first.
  bool rival_order = false;
  /// automatic found the rows linearly independent (fewer than d of them) and gave the answer
  /// in closed form: one extreme ray -A^T (A A^T)^-1 e_i per inequality i beside the
  /// lineality space ker A (A: all the rows). No double description ran.
  bool simplicial = false;
};

/// Face form -> minimal span form.
/// Cost: output-sensitive in practice, worst case exponential in the dimension.
/// @throws InputError if a row has the wrong length. @throws LimitError past max_rays.
SpanForm to_span_form(const FaceForm& face, const ConversionOptions& options = {},
                      ConversionStats* stats = nullptr);

/// Span form -> minimal face form. By polarity: span{U} + lin{L} = face{W} with
/// equalities M exactly when face{U} with equalities L = span{W} + lin{M}.
FaceForm to_face_form(const SpanForm& span, const ConversionOptions& options = {},
                      ConversionStats* stats = nullptr);

/// The same conversions in double precision, for `--float`.
///
/// Tolerance: every input row is scaled to max-abs 1, and every ray and line to max-abs 1
/// when it is formed (each combination is rescaled); a dot product a . r of such scaled
/// vectors is treated as zero when |a . r| <= eps, an absolute bound (eps = 1e-9 by
/// default). For the unscaled vectors that is |a . r| <= eps * |a|_inf * |r|_inf, with no
/// factor of the dimension. The adjacency of two rays is then always tested
/// combinatorially (the exact paths' shortcut for simple rays needs exact zero sets). Like
/// any float code this may give a wrong answer on near-degenerate input; the exact default
/// never does.
struct FloatFaceForm {
  std::size_t dim = 0;
  std::vector<std::vector<double>> inequalities, equalities;
};
struct FloatSpanForm {
  std::size_t dim = 0;
  std::vector<std::vector<double>> rays, lines;
};
struct FloatOptions {
  double eps = 1e-9;
  std::size_t max_rays = 1'000'000;
};
FloatSpanForm to_span_form_float(const FloatFaceForm& face, const FloatOptions& options = {});
FloatFaceForm to_face_form_float(const FloatSpanForm& span, const FloatOptions& options = {});

}  // namespace polycone
