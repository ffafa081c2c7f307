#include "polycone/cone/cone_union.hpp"

#include <string>

#include "polycone/cone/operations.hpp"
#include "polycone/errors.hpp"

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

std::vector<std::size_t> ConeUnion::essential_pieces(Method method) const {
  std::vector<std::size_t> nonzero;
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    if (is_nonzero(pieces_[i], method).nonzero) nonzero.push_back(i);
  std::vector<std::size_t> kept;
  for (std::size_t a = 0; a < nonzero.size(); ++a) {
    bool redundant = false;
    for (std::size_t b = 0; b < nonzero.size() && !redundant; ++b) {
      if (a == b) continue;
      const Cone& pa = pieces_[nonzero[a]];
      const Cone& pb = pieces_[nonzero[b]];
      if (!is_subset(pa, pb, method).subset) continue;
      // pa is in pb: drop pa, unless they are equal and pa comes first
      redundant = !(b > a && is_subset(pb, pa, method).subset);
    }
    if (!redundant) kept.push_back(nonzero[a]);
  }
  return kept;
}

ConeUnion ConeUnion::simplified(Method method) const {
  ConeUnion u(dim_);
  for (auto i : essential_pieces(method)) u.add(pieces_[i]);
  return u;
}

}  // namespace polycone
