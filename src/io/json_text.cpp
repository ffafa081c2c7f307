#include "polycone/io/json_text.hpp"

#include <algorithm>
#include <sstream>

#include "json_text.hpp"
#include "polycone/errors.hpp"

namespace polycone {
namespace detail {

void write_pretty_json(std::ostream& out, const nlohmann::ordered_json& j, int indent) {
  using json = nlohmann::ordered_json;
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_object() && !j.empty()) {
    out << "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      out << (first ? "" : ",\n") << inner << json(it.key()).dump() << ": ";
      write_pretty_json(out, it.value(), indent + 2);
      first = false;
    }
    out << '\n' << pad << '}';
  } else if (j.is_array() &&
             !std::all_of(j.begin(), j.end(), [](const json& x) { return x.is_primitive(); })) {
    out << "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out << (i == 0 ? "" : ",\n") << inner;
      write_pretty_json(out, j[i], indent + 2);
    }
    out << '\n' << pad << ']';
  } else {
    out << j.dump();
  }
}

}  // namespace detail

std::string pretty_json(const std::string& json_text) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("pretty_json: not JSON: ") + e.what());
  }
  std::ostringstream out;
  detail::write_pretty_json(out, j);
  return out.str();
}

}  // namespace polycone
