#pragma once
// The scenes of bench_analysis, seeded and random (bench/py_random.hpp's stream):
//
//  - form closure: k = 4..12 frictionless contacts on the faces of a box, planar
//    ([-10,10] x [-6,6]) and spatial ([-10,10] x [-6,6] x [-4,4]), integer points on the
//    faces, normals the faces' outward normals. Kinds: "pinwheel" (a form-closed design:
//    4 planar / 7 spatial contacts whose wrenches have a strictly positive dependency, plus
//    k - 4 / k - 7 random contacts), "open" (random contacts on all faces but one: the body
//    escapes through it), "random" (random contacts on random faces: chance).
//  - analysis with k = 0..12 "any" contacts: "all" contacts, either a few on the bottom
//    (seed 0) or one short of form closure (seed 1: the planar pinwheel without its top
//    contact, or the spatial one without its seventh, one contact per face), and k contacts
//    at convex corners with the adjacent faces' normals.
//    Spatial: the box's 8 corners (3 normals each) first, then points on its 12 edges
//    (2 normals). Planar: a box has only 4 corners, so the body is the box with its corners
//    chamfered twice, a convex 12-gon, whose 12 corners have 2 normals each.
//  - contact wrench cones: k = 2..6 contacts with friction mu = 1/2 at random points of the
//    spatial box, friction pyramids of 4 and 8 edges: seed 0 all on the bottom face (the
//    body standing on the ground, the CWC of multi-contact balance), seed 1 on random faces
//    (a grasp; often force closed, and then the CWC is R^6, with no facet).
#include <cstddef>
#include <string>
#include <vector>

#include "polycone/contact/scene.hpp"

namespace polycone::bench {

struct SceneCase {
  std::string name;    ///< unique, e.g. "spatial_any05_s1"
  std::string family;  ///< sizes grow along a family (for --max-seconds)
  std::string kind;
  std::size_t size = 0;  ///< contacts, "any" contacts or CWC contacts
  Scene scene;
};

/// Form closure: the cases of one (space, number of contacts).
struct ClosureSet {
  Space space = Space::planar;
  std::size_t contacts = 0;
  std::vector<SceneCase> cases;
};

std::vector<ClosureSet> closure_sets(bool quick);
std::vector<SceneCase> any_scenes(bool quick);
std::vector<SceneCase> cwc_scenes(bool quick);

/// "planar" or "spatial".
const char* space_name(Space s);

}  // namespace polycone::bench
