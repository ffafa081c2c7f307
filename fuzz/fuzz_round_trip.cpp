// Fuzz target, structure-aware: the bytes are read as a small integer cone {x | A x <= 0,
// E x = 0} (dimension 1-6, up to 10 inequalities and 2 equalities, small entries or entries
// near 2^40 and 10^20 for the int128 and GMP tiers, repeated and scaled rows for
// degeneracy). Face -> span -> face -> span is checked exactly:
//   - the double description, reverse search, the automatic choice and the verified float
//     path give the same canonical span form;
//   - every ray satisfies A r <= 0 and E r = 0, every line A l = 0 and E l = 0 (sound);
//   - every ray is extreme: its tight rows have rank d - lines - 1;
//   - the span form's facets, converted back, give the same span form (a fixed point);
//   - complete: up to dimension 4 every lattice point of [-3, 3]^d in the cone satisfies
//     the facets of the cone spanned by the answer (so no extreme ray was dropped).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "polycone/cone/conversion.hpp"
#include "polycone/cone/float_verification.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/linalg/elimination.hpp"

using namespace polycone;

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return pos_ < size_ ? data_[pos_++] : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

std::string show(const Matrix& m) {
  std::string s;
  for (const Vector& v : m) {
    for (const Integer& x : v) s += x.get_str() + " ";
    s += "\n";
  }
  return s;
}

FaceForm read_cone(Bytes& b) {
  FaceForm f;
  f.dim = 1 + b.next() % 6;
  const std::size_t m = b.next() % 11, e = b.next() % 3;
  const std::uint8_t mode = b.next();
  const Integer big = (mode & 3) == 2   ? Integer(1) << 40
                      : (mode & 3) == 3 ? Integer("100000000000000000000")
                                        : Integer(1);
  auto row = [&](const Matrix& earlier) {
    Vector r(f.dim);
    const std::uint8_t how = b.next();
    if (!earlier.empty() && how % 5 == 0) {  // a positive multiple of an earlier row
      const Vector& src = earlier[(how / 5) % earlier.size()];
      const long k = 1 + (how >> 5) % 3;
      for (std::size_t i = 0; i < f.dim; ++i) r[i] = src[i] * k;
      return r;
    }
    for (std::size_t i = 0; i < f.dim; ++i) {
      const int small = static_cast<int>(b.next() % 7) - 3;
      r[i] = big == 1 ? Integer(small) : small * big + static_cast<int>(b.next() % 3) - 1;
    }
    return r;
  };
  for (std::size_t i = 0; i < m; ++i) f.inequalities.push_back(row(f.inequalities));
  for (std::size_t i = 0; i < e; ++i) f.equalities.push_back(row(f.equalities));
  return f;
}

void check_sound_and_extreme(const FaceForm& f, const SpanForm& s) {
  for (const Vector& r : s.rays) {
    Matrix tight = f.equalities;
    for (const Vector& a : f.inequalities) {
      const Integer v = dot(a, r);
      fuzz::check(v <= 0, "every ray satisfies the inequalities", show({r}));
      if (v == 0) tight.push_back(a);
    }
    for (const Vector& e : f.equalities) fuzz::check(dot(e, r) == 0, "rays satisfy equalities");
    fuzz::check(rank(tight, f.dim) + s.lines.size() + 1 == f.dim, "every ray is extreme",
                show({r}));
  }
  for (const Vector& l : s.lines) {
    for (const Vector& a : f.inequalities) fuzz::check(dot(a, l) == 0, "lines are tight");
    for (const Vector& e : f.equalities) fuzz::check(dot(e, l) == 0, "lines satisfy equalities");
  }
}

// Every lattice point of [-3, 3]^d in face{f} lies in the cone with face form `facets`.
void check_complete(const FaceForm& f, const FaceForm& facets) {
  if (f.dim > 4) return;
  Vector x(f.dim, Integer(-3));
  for (;;) {
    bool in = true;
    for (const Vector& a : f.inequalities) in = in && dot(a, x) <= 0;
    for (const Vector& e : f.equalities) in = in && dot(e, x) == 0;
    if (in) {
      for (const Vector& a : facets.inequalities)
        fuzz::check(dot(a, x) <= 0, "no extreme ray dropped (a lattice point is outside)",
                    show({x}));
      for (const Vector& e : facets.equalities)
        fuzz::check(dot(e, x) == 0, "no line dropped (a lattice point is outside)", show({x}));
    }
    std::size_t i = 0;
    while (i < f.dim && x[i] == 3) x[i++] = -3;
    if (i == f.dim) return;
    ++x[i];
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes bytes(data, size);
  const FaceForm face = read_cone(bytes);
  ConversionOptions options;
  options.max_rays = 20000;
  try {
    options.method = ConversionMethod::double_description;
    const SpanForm dd = to_span_form(face, options);
    options.method = ConversionMethod::reverse_search;
    const SpanForm rs = to_span_form(face, options);
    fuzz::check(dd.rays == rs.rays && dd.lines == rs.lines, "reverse search agrees",
                show(dd.rays) + "--\n" + show(rs.rays));
    options.method = ConversionMethod::automatic;
    const SpanForm automatic = to_span_form(face, options);
    fuzz::check(dd.rays == automatic.rays && dd.lines == automatic.lines,
                "the automatic method agrees");
    FloatVerification report;
    const SpanForm verified = to_span_form_verified_float(face, FloatOptions{}, options, &report);
    fuzz::check(dd.rays == verified.rays && dd.lines == verified.lines,
                "the verified float path agrees", report.failure);
    check_sound_and_extreme(face, dd);
    const FaceForm facets = to_face_form(dd, options);
    const SpanForm back = to_span_form(facets, options);
    fuzz::check(back.rays == dd.rays && back.lines == dd.lines, "span -> face -> span is fixed");
    check_complete(face, facets);
  } catch (const LimitError&) {
  }
  return 0;
}
