#pragma once
// A finite union of polyhedral convex cones (section 5): the admissible displacement set
// A = A_1 u ... u A_N of a body with convex-edge contacts is one. A union is not a cone
// in general, but its polar is: (X u Y)* = (X + Y)* (eq. 30-31).
#include <cstddef>
#include <vector>

#include "polycone/cone/cone.hpp"
#include "polycone/cone/decisions.hpp"

namespace polycone {

class ConeUnion {
 public:
  /// The empty union in R^dim (it contains no vector at all; its polar is R^dim).
  explicit ConeUnion(std::size_t dim) : dim_(dim) {}
  /// @throws InputError if a piece lives in another dimension.
  ConeUnion(std::size_t dim, std::vector<Cone> pieces);

  std::size_t ambient_dim() const noexcept { return dim_; }
  const std::vector<Cone>& pieces() const noexcept { return pieces_; }

  /// Adds a piece. @throws InputError on a different dimension.
  void add(Cone piece);
  /// X u Y.
  ConeUnion united(const ConeUnion& other) const;
  /// (A_1 u ... u A_N) n C = (A_1 n C) u ... u (A_N n C).
  ConeUnion intersected(const Cone& c) const;

  /// Is every piece {0}? Then `nonzero_piece` is npos; otherwise it names a piece with a
  /// nonzero element, given in `certificate`.
  struct ZeroResult {
    bool zero = true;
    std::size_t nonzero_piece = static_cast<std::size_t>(-1);
    NonzeroResult certificate;
  };
  ZeroResult is_zero(Method method = Method::automatic) const;

  /// Is x in some piece? Returns the index of the first piece holding it, or npos.
  std::size_t find_piece_containing(const Vector& x, Method method = Method::automatic) const;
  bool contains(const Vector& x, Method method = Method::automatic) const;

  /// The polar (A_1 u ... u A_N)* = (A_1 + ... + A_N)* (eq. 30-31), a cone.
  Cone polar() const;
  /// The smallest cone holding the union: A_1 + ... + A_N.
  Cone convex_hull() const;

  /// The same union with the {0} pieces dropped, and each piece contained in another
  /// dropped (of equal pieces the first is kept).
  ConeUnion simplified(Method method = Method::automatic) const;
  /// The indices of the pieces that simplified() keeps, in order.
  std::vector<std::size_t> essential_pieces(Method method = Method::automatic) const;

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  std::size_t dim_;
  std::vector<Cone> pieces_;
};

}  // namespace polycone
