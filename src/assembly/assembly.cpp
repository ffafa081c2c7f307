#include "polycone/assembly/assembly.hpp"

#include <set>
#include <variant>

#include "polycone/core/errors.hpp"

namespace polycone::assembly {

std::string part_label(const Assembly& a, std::size_t i) {
  const std::string& name = a.parts[i].name;
  return "parts[" + std::to_string(i) + "]" + (name.empty() ? "" : " ('" + name + "')");
}

void validate(const Assembly& a) {
  if (a.parts.empty()) throw InputError("parts: an assembly needs at least one part");
  std::set<std::string> seen;
  const bool planar = a.space == Space::planar;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const Part& p = a.parts[i];
    if (p.name.empty()) throw InputError(part_label(a, i) + ": a part needs a name");
    if (!seen.insert(p.name).second)
      throw InputError(part_label(a, i) + ": another part has the name '" + p.name +
                       "'; names must be unique");
    if (p.shapes.empty()) throw InputError(part_label(a, i) + ": a part needs a shape");
    for (const geometry::Shape& s : p.shapes)
      if (std::holds_alternative<geometry::Polygon>(s.body) != planar)
        throw InputError(part_label(a, i) + ": must be " +
                         (planar ? "polygons (planar assembly)" : "polyhedra (spatial assembly)"));
  }
}

std::vector<std::string> names_of(const Assembly& a, const PartSet& set) {
  std::vector<std::string> out;
  out.reserve(set.size());
  for (std::size_t i : set) out.push_back(a.parts[i].name);
  return out;
}

std::string set_text(const Assembly& a, const PartSet& set) {
  std::string out;
  for (std::size_t i : set) out += (out.empty() ? "" : ", ") + a.parts[i].name;
  return "{" + out + "}";
}

PartSet all_parts(const Assembly& a) {
  PartSet all(a.parts.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

}  // namespace polycone::assembly
