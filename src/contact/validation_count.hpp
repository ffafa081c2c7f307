#pragma once
// Internal: how many times validate(const Scene&) ran on this thread. The analyses promise
// to validate a scene once, where it enters the library (not in each step); the tests read
// this count to hold them to it (tests/analysis/test_validate_once.cpp).
#include <cstddef>

namespace polycone::detail {

/// validate(const Scene&) calls on the calling thread so far.
std::size_t& scene_validations();

}  // namespace polycone::detail
