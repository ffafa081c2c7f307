// Ear clipping of a simple polygon, exact (polygon.hpp).
#include <array>
#include <cstddef>
#include <vector>

#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/geometry/kernel.hpp"
#include "polycone/geometry/polygon.hpp"

namespace polycone::geometry {

using namespace kernel;

std::vector<std::array<std::size_t, 3>> triangulate(const Polygon& polygon) {
  const std::vector<Point2> v = typed<2>(polygon.vertices);
  std::vector<std::size_t> ring(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) ring[i] = i;
  std::vector<std::array<std::size_t, 3>> out;
  if (v.size() < 3) return out;
  out.reserve(v.size() - 2);
  // A simple counter-clockwise polygon has at least two ears (Meisters), so each pass finds
  // one; O(n^3) tests in the worst case, plenty for the parts of a scene.
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    bool clipped = false;
    for (std::size_t k = 0; k < n && !clipped; ++k) {
      check_time_limit("triangulating a polygon");
      const std::size_t a = ring[(k + n - 1) % n], b = ring[k], c = ring[(k + 1) % n];
      if (orientation(v[a], v[b], v[c]) <= 0) continue;  // reflex or straight: not an ear
      bool empty = true;
      for (std::size_t m = 0; m < n && empty; ++m) {
        const std::size_t p = ring[m];
        if (p == a || p == b || p == c) continue;
        // A vertex equal to a corner cannot occur (the polygon is simple, vertices
        // distinct); one on the triangle's boundary blocks the ear as well.
        if (in_closed_triangle(v[p], v[a], v[b], v[c])) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) throw InputError("triangulate: the polygon is not simple and counter-clockwise");
  }
  out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

}  // namespace polycone::geometry
