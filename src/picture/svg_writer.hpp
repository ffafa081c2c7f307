#pragma once
// A tiny SVG writer shared by the scene and cone pictures: escaped attributes, finite
// numbers, and the few shapes the pictures use (arrows, arcs, sectors, clipped lines).
//
// Everything here works in SVG user units (pixels, y down). Arrowheads are drawn as
// polygons rather than <marker>s: markers scale with stroke widths and render differently
// from one viewer to the next, while a polygon looks the same everywhere.
#include <cstddef>
#include <iosfwd>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::picture::svg {

struct Pt {
  double x = 0;
  double y = 0;
  /// Coordinates by index, for polycone::dot and polycone::cross2 (numeric/products.hpp).
  double operator[](std::size_t i) const { return i == 0 ? x : y; }
  static constexpr std::size_t size() { return 2; }
};

inline Pt operator+(Pt a, Pt b) { return {a.x + b.x, a.y + b.y}; }
inline Pt operator-(Pt a, Pt b) { return {a.x - b.x, a.y - b.y}; }
inline Pt operator*(double s, Pt a) { return {s * a.x, s * a.y}; }
double norm(Pt a);
/// a / |a|, or (0, 0) for a (near) zero vector: callers test for it instead of dividing.
Pt unit(Pt a);

/// A number for an attribute: fixed with `digits` decimals, trailing zeros and "-0"
/// dropped. A non-finite value (a bug upstream) is written as 0 so the file stays valid.
std::string num(double x, int digits = 2);
/// Escapes & < > " ' for text and attribute values.
std::string escape(const std::string& s);

using Attrs = std::vector<std::pair<std::string, std::string>>;

/// Writes elements with indentation. Attribute values are escaped here.
class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  void open(const std::string& tag, const Attrs& attrs = {});
  void close();
  void leaf(const std::string& tag, const Attrs& attrs);
  void text(const std::string& tag, const Attrs& attrs, const std::string& content);
  /// Closes every element still open (the root last).
  void finish();

 private:
  void indent();
  std::ostream& out_;
  std::vector<std::string> stack_;
};

/// Opens the document's root: <svg> of width x height pixels, its viewBox the same.
void open_svg(Writer& w, double width, double height);

/// The bounding box of the points added (empty, lo > hi, until the first).
struct Box {
  Pt lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Pt hi{-std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
  void add(Pt p);
};

/// The map of scene coordinates (y up) to pixels (y down) that fits the box [lo, hi] into
/// the area of width x height pixels at (x, y), centred, one scale for both axes.
struct Fit {
  double scale = 1, tx = 0, ty = 0;
  Pt operator()(Pt p) const { return {scale * p.x + tx, -scale * p.y + ty}; }
};
Fit fit_box(Pt lo, Pt hi, double x, double y, double width, double height);

/// The border (grey, inset 4 pixels) and the bold title of one frame of a picture of
/// several, the frame width x height pixels at (x0, y0).
void frame_box(Writer& w, double x0, double y0, double width, double height,
               const std::string& title, double font);

/// A stroke style: colour, width, dash pattern ("" = solid). Plain pointers so that styles
/// can be constants.
struct Stroke {
  const char* color = "#000";
  double width = 1.5;
  const char* dash = "";
};

/// Attributes of a stroke without fill.
Attrs stroke_attrs(const Stroke& s);

/// An arrow from `from` to `to`: a shaft and a filled head at `to` (and at `from` when
/// `both`). A zero-length arrow is skipped.
void arrow(Writer& w, Pt from, Pt to, const Stroke& s, bool both = false, double head = 9);

/// An arc of radius r around c from angle a0 to a1 (radians, counterclockwise as seen,
/// i.e. y up), as a polyline, with an arrowhead at the a1 end (and at a0 when `both`).
void arc_arrow(Writer& w, Pt c, double r, double a0, double a1, const Stroke& s, bool both,
               double head = 8);

/// The path data of a sector of radius r from angle a0 to a1 counterclockwise (y up), the
/// apex at c; a sweep of 2 pi or more is the whole disc.
std::string sector_path(Pt c, double r, double a0, double a1);

/// "M x y L x y ... [Z]".
std::string polyline_path(const std::vector<Pt>& pts, bool closed);

/// The part of the line through p with direction d inside the rectangle [lo, hi] (any
/// orientation), or false when it misses it or d is zero.
bool clip_line(Pt p, Pt d, Pt lo, Pt hi, Pt& a, Pt& b);

/// Hatching pattern definitions (<pattern id=...>) used by both pictures; call inside
/// <defs>.
void hatch_pattern(Writer& w, const std::string& id, const std::string& color, double angle);

/// The entries of v divided by its largest absolute entry, as doubles: a direction that
/// stays finite however large the integers are. The zero vector gives zeros.
std::vector<double> direction(const Vector& v);

/// Draws a cone of R^2 given by its minimal span form (directions with y up) as a sector
/// of radius r at c: two rays give a wedge, a line and a ray a half disc, two lines the
/// whole disc; a single ray or line is drawn as a segment. Draws nothing for {0} and
/// returns false then.
bool cone_sector(Writer& w, Pt c, double r, const std::vector<Pt>& rays,
                 const std::vector<Pt>& lines, const Attrs& fill, const Stroke& edge);

/// The pictures' font: common sans-serif families, so no font has to be fetched.
inline constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";

/// A <text> element at `at` (its baseline) in the pictures' font; `extra` attributes first.
void label(Writer& w, Pt at, const std::string& s, double size, const std::string& anchor = "start",
           const std::string& weight = "normal", const std::string& color = "#000",
           const Attrs& extra = {});

/// A label `gap` pixels from p in the direction u (pixels, y down), anchored and shifted
/// so that the text grows away from p whatever the direction. When lo < hi, the label is
/// moved to stay within the box [lo, hi] (mirrored sideways first).
void label_beside(Writer& w, Pt p, Pt u, double gap, const std::string& s, double size,
                  const std::string& weight = "normal", const std::string& color = "#000",
                  Pt lo = {}, Pt hi = {});

/// Greedy line breaking to max_w pixels: after commas first, at spaces when a piece
/// between commas is too long by itself. Continuation lines are indented.
std::vector<std::string> wrap(const std::string& s, double max_w, double size);

/// Approximate width of a text in pixels, for layout (0.6 em per character).
double text_width(const std::string& s, double font_size);

}  // namespace polycone::picture::svg
