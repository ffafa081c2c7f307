#pragma once
// Cone: a polyhedral convex cone held in face form, span form, or both.
//
// A thin value type over the pure conversions of conversion.hpp (PPL's idea of a lazily
// minimized double representation). It keeps whichever form it was given and computes the
// other on first use; the minimal forms are computed on demand and cached. The cache makes
// a const Cone unsafe to share between threads while it is still filling it.
#include <cstddef>
#include <optional>

#include "polycone/cone/conversion.hpp"
#include "polycone/cone/forms.hpp"

namespace polycone {

class Cone {
 public:
  /// face{rows} with equalities. @throws InputError on a row of the wrong length.
  static Cone from_face(FaceForm face);
  /// span{rays} + lin{lines}. @throws InputError on a vector of the wrong length.
  static Cone from_span(SpanForm span);
  /// The trivial cone {0} of R^dim.
  static Cone zero(std::size_t dim);
  /// The whole space R^dim.
  static Cone whole_space(std::size_t dim);

  std::size_t ambient_dim() const noexcept { return dim_; }

  /// The minimal span form: one ray per extreme ray (modulo the lineality space) and a
  /// basis of the lineality space, canonical (see conversion.hpp).
  const SpanForm& span() const;
  /// The minimal face form: one row per facet and a basis of the implicit equalities.
  const FaceForm& face() const;

  /// The polar X* = { y | x . y <= 0 for all x in X } (eq. 18-19): swaps the two forms,
  /// with no computation.
  Cone polar() const;

  bool has_face_form() const noexcept { return face_.has_value(); }
  bool has_span_form() const noexcept { return span_.has_value(); }
  /// The face or span form held now, minimal or not, without computing anything; nullptr
  /// when the cone holds only the other form. Decisions use these to avoid conversions.
  const FaceForm* stored_face() const noexcept { return face_ ? &*face_ : nullptr; }
  const SpanForm* stored_span() const noexcept { return span_ ? &*span_ : nullptr; }
  /// Is the span form held now the minimal one (computed, or given as minimal)?
  bool has_minimal_span() const noexcept { return span_ && span_minimal_; }

  /// Invariant check for tests: every stored vector has length ambient_dim(), and when
  /// both forms are stored, every ray and line satisfies every row.
  bool ok() const;

  /// Options used for the conversions this cone performs.
  void set_conversion_options(const ConversionOptions& options) { options_ = options; }

 private:
  Cone() = default;
  std::size_t dim_ = 0;
  mutable std::optional<FaceForm> face_;
  mutable std::optional<SpanForm> span_;
  mutable bool face_minimal_ = false;
  mutable bool span_minimal_ = false;
  ConversionOptions options_;
};

}  // namespace polycone
