// bench_contacts: contacts and relations between two large meshes (issue 28, item 3), and the
// self-intersection check of a large mesh; one run each, times in seconds.
//
//   two boxes: finely triangulated boxes (about 10^5 triangles each, grids that do not line
//     up), one resting on the other, offset: a face-face patch of thousands of triangles;
//   sphere on a plate: a noisy UV sphere (10^5 triangles) resting on its lowest vertex on a
//     triangulated plate (10^5 triangles);
//   self-intersection: the check of each mesh alone (make_polyhedron() runs it).
//
// usage: bench_contacts [SCALE]   (SCALE 1: about 10^5 triangles per mesh; 0.1: about 10^4)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "geometry/self_intersection.hpp"
#include "polycone/assembly/blocking.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/polyhedron.hpp"

using namespace polycone;
using geometry::Point;

namespace {

double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The box [lo, hi] with each side cut into an n x n grid of squares, two triangles each.
geometry::Polyhedron grid_box(const std::vector<Rational>& lo, const std::vector<Rational>& hi,
                              long n) {
  std::map<std::array<long, 3>, std::size_t> index;
  std::vector<Point> vertices;
  const auto vertex = [&](std::array<long, 3> g) {
    auto [it, fresh] = index.try_emplace(g, vertices.size());
    if (fresh) {
      Point p(3);
      for (int k = 0; k < 3; ++k) p[k] = lo[k] + (hi[k] - lo[k]) * Rational(g[k], n);
      vertices.push_back(p);
    }
    return it->second;
  };
  std::vector<std::vector<std::size_t>> faces;
  for (int a = 0; a < 3; ++a)
    for (long s : {0L, n}) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (long u = 0; u < n; ++u)
        for (long v = 0; v < n; ++v) {
          std::array<std::array<long, 3>, 4> q;
          const long uv[4][2] = {{u, v}, {u + 1, v}, {u + 1, v + 1}, {u, v + 1}};
          for (int i = 0; i < 4; ++i) {
            q[i][a] = s;
            q[i][b] = uv[i][0];
            q[i][c] = uv[i][1];
          }
          std::array<std::size_t, 4> id;
          for (int i = 0; i < 4; ++i) id[i] = vertex(q[i]);
          if (s == 0) std::swap(id[1], id[3]);
          faces.push_back({id[0], id[1], id[2]});
          faces.push_back({id[0], id[2], id[3]});
        }
    }
  return geometry::make_polyhedron(vertices, faces, "grid box");
}

// A UV sphere of `rings` x `segments`, radii 1 + noise / 100, its south pole (radius 1.02)
// the unique lowest point, moved so that the pole is at the origin.
geometry::Polyhedron noisy_sphere(long rings, long segments) {
  std::vector<Point> vertices;
  unsigned state = 12345;
  const auto noise = [&] {
    state = state * 1103515245u + 12345u;
    return static_cast<double>((state >> 8) % 1000) / 1000.0;  // [0, 1)
  };
  const auto at = [&](double theta, double phi, double r) {
    Point p{Rational(r * std::sin(theta) * std::cos(phi)),
            Rational(r * std::sin(theta) * std::sin(phi)), Rational(-r * std::cos(theta))};
    p[2] += Rational(102, 100);
    return p;
  };
  vertices.push_back({Rational(0), Rational(0), Rational(0)});  // south pole
  const double pi = std::acos(-1.0);
  for (long i = 1; i < rings; ++i)
    for (long j = 0; j < segments; ++j)
      vertices.push_back(at(pi * static_cast<double>(i) / static_cast<double>(rings),
                            2 * pi * static_cast<double>(j) / static_cast<double>(segments),
                            1 + noise() / 100));
  vertices.push_back({Rational(0), Rational(0), Rational(204, 100)});  // north pole
  const auto ring = [&](long i, long j) {
    return static_cast<std::size_t>(1 + (i - 1) * segments + (j % segments));
  };
  std::vector<std::vector<std::size_t>> faces;
  const std::size_t north = vertices.size() - 1;
  for (long j = 0; j < segments; ++j) {
    faces.push_back({0, ring(1, j + 1), ring(1, j)});
    faces.push_back({north, ring(rings - 1, j), ring(rings - 1, j + 1)});
    for (long i = 1; i + 1 < rings; ++i) {
      faces.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  }
  return geometry::make_polyhedron(vertices, faces, "noisy sphere");
}

void report(const char* what, std::size_t ta, std::size_t tb, double build, double contacts,
            std::size_t n_contacts, double relations) {
  std::printf(
      "%-16s %8zu %8zu triangles  meshes %6.2f s  contacts %6.2f s (%zu)  relations %6.2f s\n",
      what, ta, tb, build, contacts, n_contacts, relations);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  const long n = std::lround(91 * std::sqrt(scale));  // 12 n^2 triangles per box
  {
    geometry::Polyhedron a, b;
    const double build = seconds([&] {
      a = grid_box({0, 0, 0}, {10, 10, 10}, n);
      b = grid_box({3, 4, 10}, {13, 14, 20}, n + 1);
    });
    const geometry::Shape sa{"base", a}, sb{"top", b};
    std::vector<Contact> cs;
    const double t =
        seconds([&] { cs = geometry::contacts_between(sb, sa, "top", "base", "base"); });
    assembly::Assembly as;
    as.name = "two boxes";
    as.space = Space::spatial;
    as.parts = {{"base", {sa}, true}, {"top", {sb}, false}};
    double r = -1;  // -1: failed (the message is printed)
    try {
      r = seconds([&] { (void)assembly::pair_relations(as); });
    } catch (const std::exception& e) {
      std::printf("pair_relations: %s\n", e.what());
    }
    report("two boxes", a.triangles.size(), b.triangles.size(), build, t, cs.size(), r);
    const double si = seconds([&] { geometry::detail::check_self_intersections(a, "box"); });
    std::printf("self-intersection check of %zu triangles: %.2f s\n", a.triangles.size(), si);
  }
  {
    const long rings = std::lround(201 * std::sqrt(scale)),
               segments = std::lround(250 * std::sqrt(scale));
    geometry::Polyhedron s, p;
    const double build = seconds([&] {
      s = noisy_sphere(rings, segments);
      p = grid_box({-3, -3, -1}, {3, 3, 0}, n);
    });
    const geometry::Shape ss{"sphere", s}, sp{"plate", p};
    std::vector<Contact> cs;
    const double t =
        seconds([&] { cs = geometry::contacts_between(ss, sp, "sphere", "plate", "plate"); });
    report("sphere on plate", s.triangles.size(), p.triangles.size(), build, t, cs.size(), 0);
    const double si = seconds([&] { geometry::detail::check_self_intersections(s, "sphere"); });
    std::printf("self-intersection check of %zu triangles: %.2f s\n", s.triangles.size(), si);
  }
  return 0;
}
