// Contacts from geometry: the paper's Fig. 5 as a polygon and four fixed points, in five
// lines, then a box in a room's corner. Prints the derived contacts and the verdicts; exits
// 1 if they are not the paper's (eq. 33-36) and the mechanics' answers.
#include <iostream>

#include "polycone/analysis/analyze.hpp"
#include "polycone/geometry/contacts.hpp"
#include "polycone/geometry/factories.hpp"

int main() {
  using namespace polycone::geometry;
  const Geometry fig5 = planar_fingers({{-2, 0}, {-1, 1}, {3, 1}, {3, -1}, {-1, -1}},
                                       {{1, 1}, {-2, 0}, {0, -1}, {2, -1}});
  const polycone::Scene scene = scene_of(fig5);
  const polycone::Analysis a = polycone::analyze(scene);
  for (const polycone::Contact& c : scene.contacts)
    std::cout << c.name << ": " << (c.kind ? polycone::to_string(*c.kind) : "") << ", "
              << c.normals.size() << " normal(s)\n";
  std::cout << "Fig. 5: form closure " << (a.form_closure.closed ? "yes" : "no") << ", accessible "
            << (a.accessible ? "yes" : "no") << "\n";
  bool ok = !a.form_closure.closed && a.accessible &&
            scene.contacts[1].kind == polycone::ContactKind::convex_vertex;

  Geometry corner;
  corner.space = polycone::Space::spatial;
  corner.object = box_shape(Point3{0, 0, 0}, Point3{1, 1, 1}, "box");
  corner.environment = {box_shape(Point3{-5, -5, -1}, Point3{5, 5, 0}, "floor"),
                        box_shape(Point3{-1, -5, 0}, Point3{0, 5, 5}, "wall x"),
                        box_shape(Point3{0, -1, 0}, Point3{5, 0, 5}, "wall y")};
  const polycone::Scene room = scene_of(corner);
  const polycone::Analysis b = polycone::analyze(room);
  std::cout << "box in a corner: " << room.contacts.size() << " contacts (4 per patch), accessible "
            << (b.accessible ? "yes" : "no") << "\n";
  ok = ok && room.contacts.size() == 12 && b.accessible && !b.form_closure.closed;
  return ok ? 0 : 1;
}
