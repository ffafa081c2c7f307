#pragma once
// Internal: collecting the contacts of the object with one fixed body.
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "polycone/contact/scene.hpp"
#include "polycone/geometry/locate.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry::detail {

/// Names for messages: "the object", "environment[0] ('table')".
struct Labels {
  std::string object = "the object";
  std::string other;
};

/// Gathers contact constraints at points. Single-normal constraints are grouped by their
/// normal and plane (n, n . x) and reduced to the corners of their convex hull, which give
/// the same constraints (see contacts.hpp); unions are kept one by one.
class Collector {
 public:
  Collector() = default;
  void add_single(const Point& x, const Point& normal, const std::string& kind);
  /// Creates the group of (normal, normal . x) if there is none yet, with no point: a patch
  /// whose points are all inside both faces (none a corner of the hull) still places its
  /// group in the order of the groups.
  void add_group(const Point& x, const Point& normal);
  /// Whether the group of this primitive normal and offset exists.
  bool has_group(const Point& primitive_normal, const Rational& offset) const {
    return group_index_.count({primitive_normal, offset}) > 0;
  }
  void add_any(const Point& x, const std::vector<Point>& normals, const std::string& kind);
  /// The contacts, named "<with> 1", "<with> 2", ...
  std::vector<Contact> contacts(const std::string& with) const;

 private:
  struct Group {
    Point normal;
    Rational offset;
    std::vector<Point> points;
    std::vector<std::string> kinds;
    std::map<Point, std::size_t> index;  ///< of points
  };
  std::vector<Group> groups_;
  std::map<std::pair<Point, Rational>, std::size_t> group_index_;  ///< of groups_
  std::vector<Contact> unions_;
  std::set<std::pair<Point, std::vector<Point>>> union_keys_;  ///< (point, sorted normals)
};

/// The constraint where the object (local form `a`) touches a fixed body (local form `b`)
/// at x, into the collector. @throws InputError when the two overlap there.
void resolve(Collector& out, const Point& x, const Local& a, const Local& b, const Labels& labels);

[[noreturn]] void overlap(const Labels& labels, const std::string& how);

/// The contacts of a planar object polygon with a fixed polygon.
void planar_touch(const Polygon& object, const Polygon& fixed, Collector& out,
                  const Labels& labels);
/// The contacts of a spatial object polyhedron with a fixed polyhedron.
void spatial_touch(const Polyhedron& object, const Polyhedron& fixed, Collector& out,
                   const Labels& labels);

}  // namespace polycone::geometry::detail
