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

class Placer;

/// Writes elements with indentation. Attribute values are escaped here. With a Placer that
/// records, every path, circle and text written is also noted as ink labels keep off.
class Writer {
 public:
  explicit Writer(std::ostream& out, Placer* placer = nullptr) : out_(out), placer_(placer) {}
  void open(const std::string& tag, const Attrs& attrs = {});
  void close();
  void leaf(const std::string& tag, const Attrs& attrs);
  void text(const std::string& tag, const Attrs& attrs, const std::string& content);
  /// Closes every element still open (the root last).
  void finish();
  Placer* placer() const { return placer_; }

 private:
  void indent();
  std::ostream& out_;
  Placer* placer_;
  std::vector<std::string> stack_;
};

/// An axis-aligned box in pixels (a text's ink, a marker).
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool meets(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

/// The box of a text of `size` pixels whose baseline starts at `at` (anchor start, middle
/// or end): 0.76 em above the baseline, 0.24 em below, text_width() wide.
Rect text_rect(Pt at, const std::string& s, double size, const std::string& anchor, bool bold);

/// Label placement (issue 31). A picture is drawn twice with the same Placer: the first
/// pass records the ink (the segments of every path, the arrowheads, the circles, the fixed
/// texts) and the movable labels asked for by label_beside() and label_near(); place() then
/// puts each movable label, in the order asked, where it meets no other text and no
/// arrowhead or marker, crosses as few strokes as it can, stays inside its bounds, and is as
/// near its point and its wished direction as that allows. A label moved away from its
/// point gets a thin leader line (<path class="leader">). The second pass writes the labels
/// where place() put them.
class Placer {
 public:
  struct Request {
    Pt p, u;           ///< the labelled point and the wished direction ((0, 0): centred on p)
    double gap = 0;    ///< the wished distance from p
    double size = 14;  ///< font size
    bool bold = false;
    std::string text;
    Pt lo, hi;  ///< bounds (none when lo >= hi: the page)
  };
  struct Result {
    Pt at;               ///< baseline start as written (with anchor)
    std::string anchor;  ///< start, middle, end
    bool leader = false;
    Pt from, to;  ///< the leader line
  };
  /// The page: labels without bounds of their own stay inside it.
  void set_page(double width, double height) { page_ = {0, 0, width, height}; }
  bool recording() const { return recording_; }
  /// Records ink (the first pass).
  /// A path's segments (when stroked) and, when it is a small filled triangle, a head.
  void ink_path(const std::string& d, bool filled, bool stroked = true);
  void ink_circle(Pt c, double r);
  void ink_text(const Rect& r) { fixed_.push_back(r); }
  /// Records a request (first pass) or gives the next placed result (second pass).
  Result request(const Request& r);
  /// Places the recorded requests; the next pass replays them.
  void place();

 private:
  struct Seg {
    Pt a, b;
  };
  double cost(const Rect& box, const Rect& bounds, const std::vector<std::size_t>& near) const;
  bool recording_ = true;
  Rect page_{0, 0, 1e9, 1e9};
  std::vector<Seg> segs_;
  std::vector<std::vector<Pt>> heads_;  // filled small triangles
  std::vector<Rect> marks_;             // circles
  std::vector<Rect> fixed_;             // texts placed so far (fixed, then the placed labels)
  std::vector<Request> requests_;
  std::vector<Result> results_;
  std::size_t next_ = 0;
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

/// A label centred on p if it fits there, else nearby (see Placer); without a Placer,
/// centred on p.
void label_near(Writer& w, Pt p, const std::string& s, double size,
                const std::string& weight = "normal", const std::string& color = "#000", Pt lo = {},
                Pt hi = {});

/// Greedy line breaking to max_w pixels: after commas outside brackets first (a pair
/// "(1, 2)" is never split), at spaces when a piece
/// between commas is too long by itself. Continuation lines are indented.
std::vector<std::string> wrap(const std::string& s, double max_w, double size);

/// Approximate width of a text in pixels, for layout: the advance widths of DejaVu Sans
/// (the pictures' first font), a tenth more in bold.
double text_width(const std::string& s, double font_size, bool bold = false);

}  // namespace polycone::picture::svg
