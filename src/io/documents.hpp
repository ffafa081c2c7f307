#pragma once
// Internal (not installed): the document readers on JSON already parsed, for batch's
// questions (questions.cpp), which parse each line once. Each is its file's parse_* after
// parse_document; scene_from_json is in scene_reader.hpp.
#include <string>

#include "json_value.hpp"
#include "polycone/io/assembly_file.hpp"
#include "polycone/io/fixture_scene_file.hpp"
#include "polycone/io/synthesis_scene_file.hpp"

namespace polycone::io {

SynthesisScene synthesis_scene_from_json(const detail::JsonValue& root, const std::string& source);
FixtureScene fixture_scene_from_json(const detail::JsonValue& root, const std::string& source);
assembly::Assembly assembly_from_json(const detail::JsonValue& root, const std::string& source);

}  // namespace polycone::io
