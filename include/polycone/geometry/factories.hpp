#pragma once
// Building scenes from doubles and plain arrays, for robotics code: every double is read
// exactly (it is a dyadic rational), so nothing is rounded on the way in.
//
//   using namespace polycone::geometry;
//   const Geometry g = planar_fingers({{-2, 0}, {-1, 1}, {3, 1}, {3, -1}, {-1, -1}},
//                                     {{1, 1}, {-2, 0}, {0, -1}, {2, -1}});
//   const polycone::Scene scene = scene_of(g);           // the contacts, derived
//   const polycone::Analysis a = polycone::analyze(scene);
#include <array>
#include <string>
#include <vector>

#include "polycone/contact/scene.hpp"
#include "polycone/geometry/shape.hpp"

namespace polycone::geometry {

using Point2 = std::array<double, 2>;
using Point3 = std::array<double, 3>;

/// An exact point from doubles. @throws InputError for NaN or an infinity.
Point exact(const Point2& p);
Point exact(const Point3& p);

/// A contact at `point` with one normal (from the object into what it touches).
Contact point_contact(const Point2& point, const Point2& normal, const std::string& name = "");
Contact point_contact(const Point3& point, const Point3& normal, const std::string& name = "");
/// A contact with several normals: "any" on a convex edge or vertex, "all" in a concave one.
Contact edge_contact(const Point2& point, const std::vector<Point2>& normals, Combine combine,
                     const std::string& name = "");
Contact edge_contact(const Point3& point, const std::vector<Point3>& normals, Combine combine,
                     const std::string& name = "");

/// Shapes (validated as make_polygon and make_polyhedron do; `name` used in messages).
Shape polygon_shape(const std::vector<Point2>& vertices, const std::string& name = "");
Shape box_shape(const Point2& lo, const Point2& hi, const std::string& name = "");
Shape box_shape(const Point3& lo, const Point3& hi, const std::string& name = "");
Shape polyhedron_shape(const std::vector<Point3>& vertices,
                       const std::vector<std::vector<std::size_t>>& faces,
                       const std::string& name = "");

/// A planar object polygon touched by fingers (named F1, F2, ...).
Geometry planar_fingers(const std::vector<Point2>& polygon, const std::vector<Point2>& fingers);
/// A spatial object touched by fingers (named F1, F2, ...).
Geometry spatial_fingers(const Shape& object, const std::vector<Point3>& fingers);

/// A scene holding the geometry's derived contacts (derive_contacts) and its outlines.
Scene scene_of(const Geometry& geometry);

}  // namespace polycone::geometry
