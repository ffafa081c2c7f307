#include "polycone/geometry/factories.hpp"

#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/polygon.hpp"
#include "polycone/geometry/polyhedron.hpp"

namespace polycone::geometry {

namespace {

template <std::size_t N>
Point exact_point(const std::array<double, N>& p) {
  Point out;
  for (double x : p) out.push_back(rational_from_double(x));
  return out;
}

template <std::size_t N>
Contact make_contact(const std::array<double, N>& point,
                     const std::vector<std::array<double, N>>& normals, Combine combine,
                     const std::string& name) {
  Contact c;
  c.name = name;
  c.point = exact_point(point);
  for (const auto& n : normals) c.normals.push_back(exact_point(n));
  c.combine = combine;
  return c;
}

std::string named(const std::string& name) {
  return name.empty() ? "shape" : "shape '" + name + "'";
}

}  // namespace

Point exact(const Point2& p) { return exact_point(p); }
Point exact(const Point3& p) { return exact_point(p); }

Contact point_contact(const Point2& point, const Point2& normal, const std::string& name) {
  return make_contact<2>(point, {normal}, Combine::all, name);
}
Contact point_contact(const Point3& point, const Point3& normal, const std::string& name) {
  return make_contact<3>(point, {normal}, Combine::all, name);
}
Contact edge_contact(const Point2& point, const std::vector<Point2>& normals, Combine combine,
                     const std::string& name) {
  return make_contact<2>(point, normals, combine, name);
}
Contact edge_contact(const Point3& point, const std::vector<Point3>& normals, Combine combine,
                     const std::string& name) {
  return make_contact<3>(point, normals, combine, name);
}

Shape polygon_shape(const std::vector<Point2>& vertices, const std::string& name) {
  std::vector<Point> v;
  v.reserve(vertices.size());
  for (const auto& p : vertices) v.push_back(exact(p));
  return Shape{name, make_polygon(v, named(name))};
}
Shape box_shape(const Point2& lo, const Point2& hi, const std::string& name) {
  return Shape{name, box_polygon(exact(lo), exact(hi), named(name))};
}
Shape box_shape(const Point3& lo, const Point3& hi, const std::string& name) {
  return Shape{name, box_polyhedron(exact(lo), exact(hi), named(name))};
}
Shape polyhedron_shape(const std::vector<Point3>& vertices,
                       const std::vector<std::vector<std::size_t>>& faces,
                       const std::string& name) {
  std::vector<Point> v;
  v.reserve(vertices.size());
  for (const auto& p : vertices) v.push_back(exact(p));
  return Shape{name, make_polyhedron(v, faces, named(name))};
}

Geometry planar_fingers(const std::vector<Point2>& polygon, const std::vector<Point2>& fingers) {
  Geometry g;
  g.space = Space::planar;
  g.object = polygon_shape(polygon, "object");
  for (std::size_t i = 0; i < fingers.size(); ++i)
    g.fingers.push_back({"F" + std::to_string(i + 1), exact(fingers[i])});
  return g;
}

Geometry spatial_fingers(const Shape& object, const std::vector<Point3>& fingers) {
  Geometry g;
  g.space = Space::spatial;
  g.object = object;
  for (std::size_t i = 0; i < fingers.size(); ++i)
    g.fingers.push_back({"F" + std::to_string(i + 1), exact(fingers[i])});
  return g;
}

Scene scene_of(const Geometry& geometry) {
  Scene s;
  s.space = geometry.space;
  return with_derived_contacts(s, geometry);
}

}  // namespace polycone::geometry
