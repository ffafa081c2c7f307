#pragma once
// Shapes for contacts from geometry (CONVENTIONS.md 5): planar polygons, spatial closed
// polyhedral surfaces (boxes, inline polyhedra, meshes), fingers, and a scene's geometry.
//
// Every coordinate is an exact rational. A shape is held in the scene's frame (its pose
// already applied) and in a canonical orientation: a polygon counter-clockwise, a
// polyhedron's triangles counter-clockwise seen from outside, so that normals computed from
// them point out of the body.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "polycone/contact/scene.hpp"
#include "polycone/numeric/integer.hpp"

namespace polycone::geometry {

/// A point or a direction: 2 coordinates (planar) or 3 (spatial).
using Point = std::vector<Rational>;

/// A simple polygon, counter-clockwise, with no two equal vertices and no straight vertex
/// (three consecutive vertices on a line): make_polygon() builds one from any input.
struct Polygon {
  std::vector<Point> vertices;
};

/// A closed, manifold, consistently oriented polyhedral surface, triangulated, with its
/// coplanar adjacent triangles merged into faces: make_polyhedron() builds one.
struct Polyhedron {
  std::vector<Point> vertices;
  /// Vertex indices, counter-clockwise seen from outside.
  std::vector<std::array<std::size_t, 3>> triangles;
  /// The face (a maximal set of coplanar, edge-connected triangles) of each triangle.
  std::vector<std::size_t> face_of;
  /// The outward normal of each face, a primitive integer vector.
  std::vector<Point> face_normals;
  /// The input face (polygon of the file or of "faces") each triangle comes from, for messages.
  std::vector<std::size_t> source_face;
};

/// A named body: a polygon (planar scenes) or a polyhedron (spatial scenes).
struct Shape {
  std::string name;
  std::variant<Polygon, Polyhedron> body;
};

/// A fixed point touching the object's boundary: a fingertip or a fixture locator.
struct Finger {
  std::string name;
  Point point;
};

/// The geometry of a scene: the moving object, the fingers and the fixed environment.
struct Geometry {
  Space space = Space::planar;
  std::optional<Shape> object;
  std::vector<Finger> fingers;
  std::vector<Shape> environment;
  /// Fingers closer than this to the object's boundary are moved onto it (0: exact).
  Rational tolerance = 0;
};

}  // namespace polycone::geometry
