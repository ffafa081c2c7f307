#pragma once
// Internal: polycone's JSON layout on an nlohmann document (see polycone/io/json_text.hpp).
#include <nlohmann/json.hpp>
#include <ostream>

namespace polycone::detail {

void write_pretty_json(std::ostream& out, const nlohmann::ordered_json& j, int indent = 0);

}  // namespace polycone::detail
