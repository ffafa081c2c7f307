// Sticking/sliding: the contacts' tangential rows and the cells of their arrangement inside
// a contacting mode (modes.hpp), by exact LPs.
#include <string>

#include "mode_region.hpp"
#include "polycone/analysis/modes.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/lp/simplex.hpp"

namespace polycone {

bool ContactSliding::sticking() const {
  for (int s : signs)
    if (s != 0) return false;
  return true;
}

Matrix tangential_rows(Space space, const Contact& contact, std::size_t normal) {
  if (normal >= contact.normals.size())
    throw InputError("tangential_rows: normal " + std::to_string(normal) + " of a contact with " +
                     std::to_string(contact.normals.size()));
  const std::vector<Rational>& n = contact.normals[normal];
  if (n.size() != point_dim(space))
    throw InputError("tangential_rows: the normal has " + std::to_string(n.size()) +
                     " numbers, expected " + std::to_string(point_dim(space)));
  if (space == Space::planar) return {contact_vector(space, contact.point, {-n[1], n[0]})};
  std::vector<Rational> t1 = {-n[1], n[0], Rational(0)};
  if (n[0] == 0 && n[1] == 0) t1 = {Rational(1), Rational(0), Rational(0)};
  const std::vector<Rational> t2 = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2],
                                    n[0] * t1[1] - n[1] * t1[0]};
  return {contact_vector(space, contact.point, t1), contact_vector(space, contact.point, t2)};
}

namespace detail {
namespace {

// The row [a, s_coefficient] of the LP over (dq, s).
lp::RVector lp_row(const Vector& a, int sign_of_a, int s_coefficient) {
  lp::RVector r;
  r.reserve(a.size() + 1);
  for (const Integer& x : a) r.emplace_back(sign_of_a < 0 ? Rational(-x) : Rational(x));
  r.emplace_back(s_coefficient);
  return r;
}

}  // namespace

std::optional<Vector> strict_point(const ModeRegion& region, const Matrix& rows,
                                   const std::vector<int>& signs) {
  lp::Problem p;
  p.num_vars = region.dof + 1;
  auto add = [&](lp::RVector row, bool equality, const Rational& bound = 0) {
    p.A.push_back(std::move(row));
    p.b.push_back(bound);
    p.equality.push_back(equality);
  };
  for (const Vector& e : region.zero) add(lp_row(e, 1, 0), true);
  for (const Vector& d : region.negative) add(lp_row(d, 1, 1), false);      // d.dq + s <= 0
  for (const Vector& g : region.nonnegative) add(lp_row(g, -1, 0), false);  // -g.dq <= 0
  for (std::size_t j = 0; j < signs.size(); ++j) {
    if (signs[j] == 0)
      add(lp_row(rows[j], 1, 0), true);
    else  // sign * r.dq >= s, i.e. -sign * r.dq + s <= 0
      add(lp_row(rows[j], -signs[j], 1), false);
  }
  lp::RVector cap(p.num_vars, Rational(0));
  cap.back() = 1;
  add(cap, false, 1);  // s <= 1
  p.c = cap;
  const lp::Solution sol = lp::solve(p);
  if (sol.status != lp::Status::optimal || sol.value <= 0) return std::nullopt;
  return primitive_integer_vector(std::vector<Rational>(sol.x.begin(), sol.x.end() - 1));
}

std::vector<SignCell> sign_cells(const ModeRegion& region, const Vector& witness,
                                 const Matrix& rows, std::size_t max_cells) {
  std::vector<SignCell> cells = {SignCell{{}, witness}};
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const Matrix prefix(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(j) + 1);
    std::vector<SignCell> next;
    for (const SignCell& cell : cells) {
      check_time_limit("the sticking/sliding modes");
      const int known = sgn(dot(rows[j], cell.witness));
      for (int sign : {0, 1, -1}) {
        std::vector<int> signs = cell.signs;
        signs.push_back(sign);
        if (sign == known) {
          next.push_back(SignCell{std::move(signs), cell.witness});
        } else if (auto point = strict_point(region, prefix, signs)) {
          next.push_back(SignCell{std::move(signs), std::move(*point)});
        }
      }
      if (next.size() > max_cells)
        throw LimitError("the sticking/sliding modes: one contacting mode has more than " +
                         std::to_string(max_cells) + " cells; raise the limit (" +
                         option_key("max_modes") + ") to go on");
    }
    cells = std::move(next);
  }
  return cells;
}

}  // namespace detail
}  // namespace polycone
