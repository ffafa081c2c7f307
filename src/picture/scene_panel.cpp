// The side panel of a scene picture: the verdicts, the sets in words (with the tags R1, R2,
// .. of the rotations drawn), and a legend of what the picture shows.
#include <algorithm>
#include <numbers>
#include <ostream>

#include "polycone/io/analysis_report.hpp"
#include "scene_picture.hpp"

namespace polycone::picture::svg {

const std::vector<std::string>& dq_axes() {
  static const std::vector<std::string> axes = {"dx", "dy", "dθ"};
  return axes;
}

std::string force_text(const Vector& f, bool line) {
  static const std::vector<std::string> axes = {"fx", "fy", "m"};
  return (line ? "±(" : "+(") + io::linear_form(f, axes) + ")";
}

namespace {

constexpr double kPi = std::numbers::pi;

std::string span_text(const SpanForm& s) {
  std::string out;
  for (const Vector& r : s.rays)
    out.append(out.empty() ? "" : ", ").append("+(" + io::linear_form(r, dq_axes()) + ")");
  for (const Vector& l : s.lines)
    out.append(out.empty() ? "" : ", ").append("±(" + io::linear_form(l, dq_axes()) + ")");
  return out.empty() ? "{0}" : out;
}

class ScenePanel {
 public:
  ScenePanel(Writer& w, const PanelInput& in)
      : w_(w),
        in_(in),
        scene_(in.scene),
        a_(in.analysis),
        fs_(in.font_size),
        moves_(in.moves),
        move_lines_(in.move_lines),
        twists_(in.twists) {}
  double draw_side_panel();

 private:
  double draw_legend(double x, double y);
  double paragraph(double x, double y, const std::string& s, double max_w);

  Writer& w_;
  const PanelInput& in_;
  const Scene& scene_;
  const Analysis& a_;
  double fs_;
  const std::vector<Vector>& moves_;
  const std::vector<Vector>& move_lines_;
  const std::vector<Twist>& twists_;
  double max_w_ = 0;
};

// Writes s wrapped to max_w pixels from the baseline y down; returns the next baseline.
double ScenePanel::paragraph(double x, double y, const std::string& s, double max_w) {
  for (const std::string& line : wrap(s, max_w, fs_)) {
    label(w_, {x, y}, line, fs_);
    y += 1.3 * fs_;
  }
  return y;
}

double ScenePanel::draw_side_panel() {
  const double x = in_.x, max_w = in_.width;
  double y = in_.top;
  auto heading = [&](const std::string& s) {
    label(w_, {x, y}, s, fs_ * 1.08, "start", "bold");
    y += 1.35 * fs_;
  };
  w_.open("g", {{"class", "verdicts"}});
  heading("Verdicts");
  auto verdict = [&](const std::string& test, const std::string& what, bool value,
                     const std::string& why) {
    label(w_, {x, y}, what + ": " + (value ? "yes" : "no") + why, fs_, "start", "normal", "#000",
          {{"class", "verdict"}, {"data-test", test}, {"data-value", value ? "yes" : "no"}});
    y += 1.3 * fs_;
  };
  const FormClosure& fc = a_.form_closure;
  verdict("form-closure", "form closure", fc.closed,
          fc.closed || fc.escape.empty()
              ? ""
              : " (escape " + io::linear_form(fc.escape, dq_axes()) + ")");
  verdict("accessible", "accessible, detachable", a_.accessible, "");
  verdict("force-closure", "force closure", a_.force_closure.closed,
          a_.has_friction ? " (friction)" : " (frictionless)");
  w_.close();
  y += 0.5 * fs_;
  w_.open("g", {{"class", "sets"}});
  heading("Admissible displacements A");
  const auto& pieces = a_.displacement_set.pieces;
  if (pieces.empty()) y = paragraph(x, y, "A = {0}: nothing moves", max_w);
  constexpr std::size_t kMaxPieces = 4;
  for (std::size_t k = 0; k < pieces.size() && k < kMaxPieces; ++k)
    y = paragraph(x, y, "A" + std::to_string(k + 1) + ": " + span_text(pieces[k].cone.span()),
                  max_w);
  if (pieces.size() > kMaxPieces)
    y = paragraph(x, y, "... " + std::to_string(pieces.size()) + " pieces in all", max_w);
  if (!pieces.empty()) {
    std::string moves;
    for (const Vector& t : moves_)
      moves.append(moves.empty() ? "" : ", ").append("+(" + io::linear_form(t, dq_axes()) + ")");
    for (const Vector& t : move_lines_)
      moves.append(moves.empty() ? "" : ", ").append("±(" + io::linear_form(t, dq_axes()) + ")");
    y = paragraph(x, y, "translations: " + (moves.empty() ? std::string("none") : moves), max_w);
  }
  constexpr std::size_t kMaxTwists = 5;
  for (std::size_t i = 0; i < twists_.size() && i < kMaxTwists; ++i) {
    const Twist& t = twists_[i];
    const QPoint c = centre_of(t.dq);
    // "R1 in A1: +(..) about (0.25, 0.5)": the pieces first, so they never wrap alone.
    std::string line = "R" + std::to_string(i + 1);
    if (pieces.size() > 1) {
      line += " in";
      for (std::size_t k : t.pieces) line.append(" A").append(std::to_string(k + 1));
    }
    line += ": " + std::string(t.line ? "±(" : "+(") + io::linear_form(t.dq, dq_axes()) +
            ") about (" + num(c[0].get_d()) + ", " + num(c[1].get_d()) + ")";
    y = paragraph(x, y, line, max_w);
  }
  if (twists_.size() > kMaxTwists)
    y = paragraph(x, y, "... " + std::to_string(twists_.size()) + " rotations in all", max_w);
  y += 0.3 * fs_;
  heading("Admissible forces F = A*");
  const FaceForm& ff = a_.force_set.face();
  const std::vector<std::string> fp = {"fx", "fy", "m"};
  std::size_t shown = 0;
  for (const Vector& r : ff.inequalities)
    if (shown++ < 5) y = paragraph(x, y, io::linear_form(r, fp) + " ≤ 0", max_w);
  for (const Vector& e : ff.equalities)
    if (shown++ < 5) y = paragraph(x, y, io::linear_form(e, fp) + " = 0", max_w);
  if (shown == 0) y = paragraph(x, y, "every wrench is balanced", max_w);
  if (shown > 5) y = paragraph(x, y, "... " + std::to_string(shown) + " constraints in all", max_w);
  // The generators, as the picture labels their lines of action.
  std::string gens;
  std::size_t n_gens = 0;
  for (const Vector& r : a_.force_set.span().rays)
    if (n_gens++ < 6) gens.append(gens.empty() ? "" : ", ").append(force_text(r, false));
  for (const Vector& l : a_.force_set.span().lines)
    if (n_gens++ < 6) gens.append(gens.empty() ? "" : ", ").append(force_text(l, true));
  if (n_gens > 6) gens += ", ... (" + std::to_string(n_gens) + ")";
  if (n_gens > 0) y = paragraph(x, y, "spanned by " + gens, max_w);
  if (a_.has_friction)
    y = paragraph(x, y, "(F is frictionless; force closure counts friction)", max_w);
  w_.close();
  return draw_legend(x, y + 0.6 * fs_);
}

double ScenePanel::draw_legend(double x, double y) {
  max_w_ = in_.width;
  w_.open("g", {{"class", "legend"}});
  label(w_, {x, y}, "Legend", fs_ * 1.08, "start", "bold");
  y += 1.1 * fs_;
  const double lh = std::max(24.0, 1.55 * fs_);
  auto entry = [&](const std::string& text, auto&& glyph) {
    glyph(Pt{x + 18, y});
    label(w_, {x + 44, y + 0.35 * fs_}, text, fs_);
    y += lh;
  };
  auto has = [&](auto&& pred) {
    return std::any_of(scene_.contacts.begin(), scene_.contacts.end(), pred);
  };
  if (in_.part_drawn)
    entry(!in_.part_is_hull ? "the part" : "the part (hull of the contacts)", [&](Pt p) {
      w_.leaf("rect", {{"x", num(p.x - 14)},
                       {"y", num(p.y - 8)},
                       {"width", "28"},
                       {"height", "16"},
                       {"fill", kBodyFill},
                       {"stroke", kBodyEdge.color},
                       {"stroke-width", "1.4"}});
    });
  if (in_.environment_drawn)
    entry("fixed body (environment)", [&](Pt p) {
      w_.leaf("rect", {{"x", num(p.x - 14)},
                       {"y", num(p.y - 8)},
                       {"width", "28"},
                       {"height", "16"},
                       {"fill", "url(#environment-hatch)"},
                       {"stroke", "#555"},
                       {"stroke-width", "1.2"}});
    });
  if (has([](const Contact& c) { return c.normals.size() == 1; }))
    entry("contact and its normal n", [&](Pt p) {
      arrow(w_, p - Pt{12, 0}, p + Pt{16, 0}, kNormal, false, 8);
      w_.leaf("circle", {{"cx", num(p.x - 12)}, {"cy", num(p.y)}, {"r", "5"}, {"fill", "#000"}});
    });
  if (has([](const Contact& c) { return c.normals.size() > 1 && c.combine == Combine::all; }))
    entry("concave corner: all normals", [&](Pt p) {
      arrow(w_, p - Pt{12, 0}, p + Pt{16, 0}, kNormal, false, 8);
      w_.leaf("rect", {{"x", num(p.x - 18)},
                       {"y", num(p.y - 6)},
                       {"width", "12"},
                       {"height", "12"},
                       {"fill", "#000"}});
    });
  if (has([](const Contact& c) { return c.normals.size() > 1 && c.combine == Combine::any; }))
    entry("convex vertex: any one normal", [&](Pt p) {
      arrow(w_, p - Pt{12, 0}, p + Pt{16, 0}, kNormalAny, false, 8);
      w_.leaf("circle", {{"cx", num(p.x - 12)},
                         {"cy", num(p.y)},
                         {"r", "6"},
                         {"fill", "#fff"},
                         {"stroke", "#000"},
                         {"stroke-width", "2.2"}});
    });
  if (a_.has_friction)
    entry("friction cone (contact forces)", [&](Pt p) {
      cone_sector(w_, p - Pt{14, 0}, 30, {{1, 0.35}, {1, -0.35}}, {}, {{"fill", "#eeeeee"}},
                  kFriction);
    });
  if (!moves_.empty() || !move_lines_.empty())
    entry("translation from the centroid", [&](Pt p) {
      arrow(w_, p - Pt{16, 0}, p + Pt{16, 0}, kMotion, false, 11);
    });
  if (!twists_.empty())
    entry("rotation about its centre", [&](Pt p) {
      arc_arrow(w_, p, 9, 0.3 * kPi, 1.75 * kPi, kMotion, false, 7);
      w_.leaf("circle", {{"cx", num(p.x)},
                         {"cy", num(p.y)},
                         {"r", "3"},
                         {"fill", "#fff"},
                         {"stroke", kMotion.color},
                         {"stroke-width", "1.6"}});
    });
  if (in_.wedge_drawn)
    entry("forces balanced at the centroid", [&](Pt p) {
      cone_sector(w_, p - Pt{14, -8}, 28, {{1, 0}, {1, 0.6}}, {}, {{"fill", "url(#force-hatch)"}},
                  kForce);
    });
  if (in_.line_of_action_drawn)
    entry("balanced force: line of action", [&](Pt p) {
      Attrs path = {{"d", polyline_path({p - Pt{18, 0}, p + Pt{18, 0}}, false)}};
      for (auto& kv : stroke_attrs(kForce)) path.push_back(kv);
      w_.leaf("path", path);
      arrow(w_, p - Pt{6, 0}, p + Pt{12, 0}, kForceSolid, false, 9);
    });
  entry("centroid of the part", [&](Pt p) {
    w_.leaf("circle", {{"cx", num(p.x)}, {"cy", num(p.y)}, {"r", "3.5"}, {"fill", "#444"}});
  });
  label(w_, {x, y + 0.2 * fs_}, "two heads: both senses", fs_, "start", "normal", "#333");
  y += 0.2 * fs_;
  if (in_.line_of_action_drawn) {
    // The notation, once: a force label is the wrench (fx, fy, m) as a linear form.
    y += 1.3 * fs_;
    for (const std::string& line :
         wrap("+(a fx + b fy + c m): the force (a, b) on its line x b - y a = c", max_w_, fs_)) {
      label(w_, {x, y}, line, fs_, "start", "normal", "#333");
      y += 1.3 * fs_;
    }
    y -= 1.3 * fs_;
  }
  w_.close();
  return y;
}

}  // namespace

double draw_scene_panel(Writer& w, const PanelInput& in) {
  return ScenePanel(w, in).draw_side_panel();
}

}  // namespace polycone::picture::svg
