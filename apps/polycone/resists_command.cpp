// `polycone test resists SCENE --wrench "f m"`: do the scene's contacts resist the external
// wrench? Exit code 0 for yes, 1 for no (CONVENTIONS.md 4), with the certificate of
// analysis/resists.hpp: the contacts' multipliers, or a separating twist.
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "cone_io.hpp"
#include "exit_codes.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/resists_report.hpp"

namespace polycone::cli {
namespace {

std::size_t count_numbers(const std::string& text) {
  std::size_t count = 0;
  bool in_item = false;
  for (const char c : text) {
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == ',';
    if (!blank && !in_item) ++count;
    in_item = !blank;
  }
  return count;
}

}  // namespace

int run_resists_test(const ResistsArgs& args) {
  const Scene scene = io::scene_with_contacts(read_scene_input(args.scene));
  const std::string file = input_name(args.scene);
  const std::size_t n = dof(scene.space);
  const std::vector<Rational> w =
      parse_vector(args.wrench, count_numbers(args.wrench), "--wrench", file);
  if (w.size() != n)
    throw InputError("--wrench has " + std::to_string(w.size()) + " number" +
                     (w.size() == 1 ? "" : "s") + " but " + file + " is a " +
                     (scene.space == Space::planar
                          ? "planar scene: expected 3 (fx fy m)"
                          : "spatial scene: expected 6 (fx fy fz mx my mz)"));
  const Resistance r = resists(scene, w, args.options);
  std::ostringstream out;
  if (args.json)
    io::write_resists_json(out, r, w, file);
  else
    io::write_resists_text(out, scene, r, w);
  print_text(out.str());
  return r.resists ? kExitOk : kExitNo;
}

}  // namespace polycone::cli
