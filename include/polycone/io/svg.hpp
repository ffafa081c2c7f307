#pragma once
// Deprecated: the SVG pictures moved to their own module; include
// "polycone/picture/svg.hpp" instead. This header will be removed in a later release.
#include "polycone/picture/svg.hpp"
