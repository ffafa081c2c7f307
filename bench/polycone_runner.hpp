#pragma once
// polycone's conversions, timed on a prebuilt FaceForm / SpanForm.
#include "instances.hpp"
#include "timing.hpp"
#include "tool_result.hpp"

namespace polycone::bench {

/// to_span_form / to_face_form with the default options (exact, lexmin row order).
ToolResult run_polycone(const Instance& instance, const TimingConfig& config);

/// to_span_form_float / to_face_form_float (the CLI's --float), default tolerance. The
/// double input is built from the integer rows before timing.
ToolResult run_polycone_float(const Instance& instance, const TimingConfig& config);

}  // namespace polycone::bench
