#include "polycone/cone/cone_union.hpp"

#include <algorithm>
#include <string>
#include <unordered_set>

#include "polycone/cone/operations.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"

namespace polycone {

ConeUnion::ConeUnion(std::size_t dim, std::vector<Cone> pieces) : dim_(dim) {
  for (auto& p : pieces) add(std::move(p));
}

void ConeUnion::add(Cone piece) {
  if (piece.ambient_dim() != dim_)
    throw InputError("union: a piece in R^" + std::to_string(piece.ambient_dim()) +
                     " added to a union in R^" + std::to_string(dim_));
  pieces_.push_back(std::move(piece));
}

ConeUnion ConeUnion::united(const ConeUnion& other) const {
  ConeUnion u = *this;
  for (const auto& p : other.pieces_) u.add(p);
  return u;
}

ConeUnion ConeUnion::intersected(const Cone& c) const {
  ConeUnion u(dim_);
  for (const auto& p : pieces_) u.add(intersection(p, c));
  return u;
}

ConeUnion::ZeroResult ConeUnion::is_zero(Method method) const {
  ZeroResult r;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    NonzeroResult n = is_nonzero(pieces_[i], method);
    if (n.nonzero) {
      r.zero = false;
      r.nonzero_piece = i;
      r.certificate = std::move(n);
      return r;
    }
  }
  return r;
}

std::size_t ConeUnion::find_piece_containing(const Vector& x, Method method) const {
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    if (polycone::contains(pieces_[i], x, method).contains) return i;
  return npos;
}

bool ConeUnion::contains(const Vector& x, Method method) const {
  return find_piece_containing(x, method) != npos;
}

Cone ConeUnion::convex_hull() const {
  SpanForm s{dim_, {}, {}};
  for (const auto& p : pieces_) {
    const SpanForm& ps = p.stored_span() ? *p.stored_span() : p.span();
    s.rays.insert(s.rays.end(), ps.rays.begin(), ps.rays.end());
    s.lines.insert(s.lines.end(), ps.lines.begin(), ps.lines.end());
  }
  return Cone::from_span(std::move(s));
}

Cone ConeUnion::polar() const { return convex_hull().polar(); }  // eq. (30)-(31)

namespace {

// A piece prepared for containment tests: its minimal span form (canonical, so equal
// pieces have equal generators), its dimension, and the rows of a face form, with machine
// copies of both when every entry fits in 31 bits (each product then fits in 62 bits, and
// the dot products are accumulated in 128 bits).
struct Prepared {
  const SpanForm* span = nullptr;
  Matrix rows;        // inequalities a.x <= 0
  Matrix equalities;  // e.x = 0
  std::size_t dim = 0;
  bool small = false;
  std::vector<long> small_gens;  // rays then lines, row-major
  std::size_t n_rays = 0, n_lines = 0;
  std::vector<long> small_rows;  // inequalities then equalities, row-major
  std::size_t n_ineq = 0, n_eq = 0;
};

bool fits31(const Integer& x) { return mpz_sizeinbase(x.get_mpz_t(), 2) <= 31; }

void append_small(const Matrix& m, std::vector<long>& out) {
  for (const auto& v : m)
    for (const auto& x : v) out.push_back(x.get_si());
}

bool all_fit(const Matrix& m) {
  for (const auto& v : m)
    for (const auto& x : v)
      if (!fits31(x)) return false;
  return true;
}

Prepared prepare(const Cone& c) {
  Prepared p;
  p.span = &c.span();
  // any face form will do: the stored one (often the rows it was built from) or the minimal one
  const FaceForm& f = c.stored_face() ? *c.stored_face() : c.face();
  p.rows = f.inequalities;
  p.equalities = f.equalities;
  Matrix gens = p.span->rays;
  gens.insert(gens.end(), p.span->lines.begin(), p.span->lines.end());
  p.dim = rank(gens, c.ambient_dim());
  p.n_rays = p.span->rays.size();
  p.n_lines = p.span->lines.size();
  p.n_ineq = p.rows.size();
  p.n_eq = p.equalities.size();
  p.small = all_fit(gens) && all_fit(p.rows) && all_fit(p.equalities);
  if (p.small) {
    append_small(gens, p.small_gens);
    append_small(p.rows, p.small_rows);
    append_small(p.equalities, p.small_rows);
  }
  return p;
}

__extension__ typedef __int128 Wide;  // GCC and Clang, on x86-64 and aarch64 alike

int sign_of_dot(const long* a, const long* b, std::size_t n) {
  Wide s = 0;
  for (std::size_t i = 0; i < n; ++i) s += static_cast<Wide>(a[i]) * b[i];
  return (s > 0) - (s < 0);
}

int sign_of_dot(const Vector& a, const Vector& b) {
  Integer s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return sgn(s);
}

// Is P contained in Q? Every ray of P satisfies Q's rows, every line of P is orthogonal to
// them (an inequality must hold for l and -l), and everything is orthogonal to Q's
// equalities. The first failing generator usually comes first: the test stops there.
bool contained(const Prepared& p, const Prepared& q, std::size_t d) {
  if (p.dim > q.dim) return false;
  if (p.small && q.small) {
    const long* gens = p.small_gens.data();
    const long* rows = q.small_rows.data();
    for (std::size_t g = 0; g < p.n_rays + p.n_lines; ++g) {
      const bool line = g >= p.n_rays;
      for (std::size_t r = 0; r < q.n_ineq + q.n_eq; ++r) {
        const int s = sign_of_dot(gens + g * d, rows + r * d, d);
        if (s > 0 || (s < 0 && (line || r >= q.n_ineq))) return false;
      }
    }
    return true;
  }
  auto holds = [&](const Vector& x, bool line) {
    for (const auto& a : q.rows) {
      const int s = sign_of_dot(a, x);
      if (s > 0 || (s < 0 && line)) return false;
    }
    for (const auto& e : q.equalities)
      if (sign_of_dot(e, x) != 0) return false;
    return true;
  };
  for (const auto& r : p.span->rays)
    if (!holds(r, false)) return false;
  for (const auto& l : p.span->lines)
    if (!holds(l, true)) return false;
  return true;
}

struct SpanHash {
  std::size_t operator()(const SpanForm* s) const {
    std::size_t h = s->rays.size() * 1000003u + s->lines.size();
    auto mix = [&](const Matrix& m) {
      for (const auto& v : m)
        for (const auto& x : v)
          h = h * 0x9E3779B97F4A7C15ull + static_cast<std::size_t>(x.get_si()) +
              mpz_size(x.get_mpz_t());
    };
    mix(s->rays);
    mix(s->lines);
    return h;
  }
};
struct SpanEqual {
  bool operator()(const SpanForm* a, const SpanForm* b) const {
    return a->rays == b->rays && a->lines == b->lines;
  }
};

}  // namespace

// The nonzero pieces, exact duplicates dropped by hashing their canonical span forms (of
// equal pieces the first is kept), then the maximal ones: taken in order of decreasing
// dimension, a piece is dropped when a kept piece contains it (a piece can only lie in one
// of at least its dimension); a kept piece of the same dimension that it contains is dropped
// in turn. Each containment test reads generators against rows, in machine integers where
// they fit. The cost is at most (pieces x kept pieces) tests; the time limit is checked.
std::vector<std::size_t> ConeUnion::essential_pieces(Method) const {
  std::vector<std::size_t> distinct;
  std::unordered_set<const SpanForm*, SpanHash, SpanEqual> seen;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const SpanForm& s = pieces_[i].span();
    if (s.rays.empty() && s.lines.empty()) continue;  // {0}
    if (seen.insert(&s).second) distinct.push_back(i);
  }
  std::vector<Prepared> prep(pieces_.size());
  for (auto i : distinct) prep[i] = prepare(pieces_[i]);
  std::vector<std::size_t> order = distinct;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return prep[a].dim > prep[b].dim; });
  std::vector<std::size_t> kept;
  std::size_t tests = 0;
  for (auto i : order) {
    bool redundant = false;
    for (auto k : kept) {
      if ((++tests & 255u) == 0) check_time_limit("the union's simplification");
      if (contained(prep[i], prep[k], dim_)) {
        redundant = true;
        break;
      }
    }
    if (redundant) continue;
    // kept pieces of the same dimension inside this one go
    std::erase_if(kept, [&](std::size_t k) {
      return prep[k].dim == prep[i].dim && contained(prep[k], prep[i], dim_);
    });
    kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

ConeUnion ConeUnion::simplified(Method method) const {
  ConeUnion u(dim_);
  for (auto i : essential_pieces(method)) u.add(pieces_[i]);
  return u;
}

}  // namespace polycone
