#include "polycone/cone/cone.hpp"

#include <utility>

namespace polycone {

Cone Cone::from_face(FaceForm face) {
  validate(face);
  Cone c;
  c.dim_ = face.dim;
  c.face_ = std::move(face);
  return c;
}

Cone Cone::from_span(SpanForm span) {
  validate(span);
  Cone c;
  c.dim_ = span.dim;
  c.span_ = std::move(span);
  return c;
}

Cone Cone::zero(std::size_t dim) {
  Cone c = from_span(SpanForm{dim, {}, {}});
  c.span_minimal_ = true;
  return c;
}

Cone Cone::whole_space(std::size_t dim) {
  Cone c = from_face(FaceForm{dim, {}, {}});
  c.face_minimal_ = true;
  return c;
}

// face -> span gives the minimal span form whatever the face form holds, and span -> face
// the minimal face form: so a form is made minimal through the other one.
const SpanForm& Cone::span() const {
  if (span_ && span_minimal_) return *span_;
  if (!face_) {
    face_ = to_face_form(*span_, options_);
    face_minimal_ = true;
  }
  span_ = to_span_form(*face_, options_);
  span_minimal_ = true;
  return *span_;
}

const FaceForm& Cone::face() const {
  if (face_ && face_minimal_) return *face_;
  if (!span_) {
    span_ = to_span_form(*face_, options_);
    span_minimal_ = true;
  }
  face_ = to_face_form(*span_, options_);
  face_minimal_ = true;
  return *face_;
}

Cone Cone::polar() const {
  Cone p;
  p.dim_ = dim_;
  p.options_ = options_;
  if (span_) p.face_ = FaceForm{dim_, span_->rays, span_->lines};
  if (face_) p.span_ = SpanForm{dim_, face_->inequalities, face_->equalities};
  p.face_minimal_ = span_minimal_;
  p.span_minimal_ = face_minimal_;
  return p;
}

bool Cone::ok() const {
  auto rows_ok = [&](const Matrix& m) {
    for (const auto& r : m)
      if (r.size() != dim_) return false;
    return true;
  };
  if (face_ && (face_->dim != dim_ || !rows_ok(face_->inequalities) || !rows_ok(face_->equalities)))
    return false;
  if (span_ && (span_->dim != dim_ || !rows_ok(span_->rays) || !rows_ok(span_->lines)))
    return false;
  if (face_ && span_) {
    for (const auto& a : face_->inequalities) {
      for (const auto& r : span_->rays)
        if (dot(a, r) > 0) return false;
      for (const auto& l : span_->lines)
        if (dot(a, l) != 0) return false;
    }
    for (const auto& e : face_->equalities) {
      for (const auto& r : span_->rays)
        if (dot(e, r) != 0) return false;
      for (const auto& l : span_->lines)
        if (dot(e, l) != 0) return false;
    }
  }
  return true;
}

}  // namespace polycone
