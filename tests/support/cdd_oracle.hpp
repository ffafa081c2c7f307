#pragma once
// cddlib (GMP rationals) as a test-only oracle. cddlib is GPL: this file and the library
// it links are used by tests and benchmarks only, never by polycone itself.
#include "polycone/cone/forms.hpp"

namespace polycone::testing {

/// The extreme rays and a lineality basis of face{rows} with equalities, by cddlib.
SpanForm cdd_span_form(const FaceForm& face);
/// The facets and a basis of the equalities of span{rays} + lin{lines}, by cddlib.
FaceForm cdd_face_form(const SpanForm& span);

}  // namespace polycone::testing
