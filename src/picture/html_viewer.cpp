// The 3-D viewer's pages (polycone/picture/html.hpp): the answer as JSON (io's writers and
// the one JSON writer), three.js and the viewer's script, in one HTML file.
#include <ostream>
#include <sstream>
#include <string>
#include <variant>

#include "io/json_writer.hpp"
#include "picture/html_assets.hpp"
#include "polycone/analysis/forces.hpp"
#include "polycone/cone/operations.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/analysis_report.hpp"
#include "polycone/picture/html.hpp"
#include "polycone/synthesis/grasp.hpp"

namespace polycone::picture {
namespace {

namespace js = polycone::detail;
using js::Json;

// "</" never appears in the page's JSON or text outside their elements: inside a JSON string
// "<\/" is the same string, and outside strings JSON has no '<'.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string html_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

Json shape_json(const geometry::Shape& shape, const std::string& role) {
  Json j = Json::object();
  j["name"] = shape.name;
  j["role"] = role;
  if (const auto* polygon = std::get_if<geometry::Polygon>(&shape.body)) {
    Json points = Json::array();
    for (const auto& p : polygon->vertices) points.push_back(js::json_rationals(p));
    j["polygon"] = points;
  } else {
    const auto& mesh = std::get<geometry::Polyhedron>(shape.body);
    Json vertices = Json::array();
    for (const auto& p : mesh.vertices) vertices.push_back(js::json_rationals(p));
    Json triangles = Json::array();
    for (const auto& t : mesh.triangles) triangles.push_back(Json::array({t[0], t[1], t[2]}));
    j["vertices"] = vertices;
    j["triangles"] = triangles;
  }
  return j;
}

std::string bodies_json(const io::SceneFile& file) {
  Json bodies = Json::array();
  const geometry::Geometry& g = file.geometry;
  if (g.object) {
    bodies.push_back(shape_json(*g.object, "part"));
  } else {
    const auto outline = io::scene_outline(file);
    if (!outline.empty())
      bodies.push_back(shape_json(geometry::Shape{"part", geometry::Polygon{outline}}, "part"));
  }
  for (const auto& shape : g.environment) bodies.push_back(shape_json(shape, "environment"));
  for (const auto& finger : g.fingers) {
    Json j = Json::object();
    j["name"] = finger.name;
    j["role"] = "finger";
    j["point"] = js::json_rationals(finger.point);
    bodies.push_back(j);
  }
  return js::json_string(bodies, js::JsonLayout::one_line);
}

}  // namespace

std::string html_viewer_missing() { return detail::kViewerMissing; }

std::string html_three_version() {
  return html_viewer_missing().empty() ? std::string(detail::kThreeVersion) : std::string();
}

void write_html(std::ostream& out, const HtmlView& view) {
  if (!html_viewer_missing().empty()) throw InputError("--html: " + html_viewer_missing());
  std::string data = "{\"polycone_view\": 1, \"kind\": " + js::json_quoted(view.kind) +
                     ", \"title\": " + js::json_quoted(view.title) +
                     ", \"three\": " + js::json_quoted(detail::kThreeVersion);
  if (view.scene != nullptr) {
    data += ", \"space\": " + js::json_quoted(to_string(view.scene->space));
    std::ostringstream scene;
    io::write_scene_json(scene, *view.scene);
    data += ",\n\"scene\": " + scene.str();
  }
  if (view.file != nullptr) data += ",\n\"bodies\": " + bodies_json(*view.file);
  if (!view.report_json.empty()) data += ",\n\"report\": " + view.report_json;
  for (const auto& [key, json] : view.extra) data += ",\n" + js::json_quoted(key) + ": " + json;
  data += "}";

  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"generator\" content=\"polycone\">\n"
      << "<title>" << html_escaped(view.title.empty() ? "polycone" : view.title)
      << "</title>\n<style>\n"
      << detail::kViewerStyle << "</style>\n</head>\n<body>\n"
      << "<div id=\"view\"></div>\n<div id=\"panel\"></div>\n<div id=\"labels\"></div>\n"
      << "<script type=\"application/json\" id=\"polycone-data\">\n"
      << script_safe(data) << "\n</script>\n"
      << "<!-- three.js " << detail::kThreeVersion << ", embedded whole under its licence:\n"
      << html_escaped(detail::kThreeLicense) << "-->\n"
      << "<script type=\"text/plain\" id=\"three-source\">\n"
      << detail::kThreeSource << "\n</script>\n<script>\n"
      << detail::kViewerScript << "\n</script>\n</body>\n</html>\n";
}

void write_scene_html(std::ostream& out, const io::SceneFile& file, const Scene& scene,
                      const Analysis& analysis, const std::string& title) {
  std::ostringstream report;
  io::write_analysis_json(report, scene, analysis);
  HtmlView view;
  view.kind = "scene";
  view.title = title.empty() ? scene.name : title;
  view.file = &file;
  view.scene = &scene;
  view.report_json = report.str();
  write_html(out, view);
}

void write_cone_html(std::ostream& out, const Cone& cone, const std::string& label) {
  const std::size_t d = cone.ambient_dim();
  if (d != 2 && d != 3)
    throw InputError("--html draws cones of R^2 and R^3; this cone lives in R^" +
                     std::to_string(d));
  HtmlView view;
  view.kind = "cone";
  view.title = label;
  view.extra.emplace_back("dim", std::to_string(d));
  view.extra.emplace_back("cone", js::json_string(js::json_cone(cone)));
  view.extra.emplace_back("polar", js::json_string(js::json_cone(cone.polar())));
  write_html(out, view);
}

void write_polytope_html(std::ostream& out, const std::vector<std::vector<Rational>>& vertices,
                         const std::vector<std::vector<Rational>>& facets,
                         const std::string& label) {
  Json rows = Json::array();
  for (const auto& f : facets) rows.push_back(js::json_rationals(f));
  Json points = Json::array();
  std::size_t d = 0;
  for (const auto& v : vertices) {
    points.push_back(js::json_rationals(v));
    d = v.size();
  }
  HtmlView view;
  view.kind = "polytope";
  view.title = label;
  view.extra.emplace_back("dim", std::to_string(d));
  view.extra.emplace_back("vertices", js::json_string(points, js::JsonLayout::one_line));
  view.extra.emplace_back("facets", js::json_string(rows, js::JsonLayout::one_line));
  write_html(out, view);
}

std::string grasp_wrench_cones_json(const Scene& base, const synthesis::Candidates& candidates,
                                    const std::vector<std::vector<std::size_t>>& subsets) {
  Json cones = Json::array();
  for (const auto& subset : subsets) {
    const Scene scene = synthesis::grasp_scene(base, candidates, subset);
    const Cone cwc = contact_wrench_cone(scene, AnalysisOptions{}, FrictionPyramid::inscribed);
    cones.push_back(js::json_cone(scene.space == Space::planar ? cwc : projection(cwc, {0, 1, 2})));
  }
  return js::json_string(cones, js::JsonLayout::one_line);
}

std::string wrench_cone_views_json(const Cone& cwc, Space space) {
  Json views = Json::array();
  auto add = [&views](const std::string& name, const std::vector<std::string>& axes,
                      const Cone& cone) {
    Json v = Json::object();
    v["name"] = name;
    Json a = Json::array();
    for (const std::string& x : axes) a.push_back(x);
    v["axes"] = a;
    v["cone"] = js::json_cone(cone);
    views.push_back(v);
  };
  if (space == Space::planar) {
    add("the contact wrench cone in (fx, fy, m)", {"fx", "fy", "m"}, cwc);
  } else {
    add("projected on the forces (fx, fy, fz)", {"fx", "fy", "fz"}, projection(cwc, {0, 1, 2}));
    add("projected on the moments (mx, my, mz)", {"mx", "my", "mz"}, projection(cwc, {3, 4, 5}));
  }
  return js::json_string(views, js::JsonLayout::one_line);
}

std::string shapes_json(const std::vector<geometry::Shape>& shapes, const std::string& role) {
  Json bodies = Json::array();
  for (const auto& shape : shapes) bodies.push_back(shape_json(shape, role));
  return js::json_string(bodies, js::JsonLayout::one_line);
}

std::string cone_json(const Cone& cone) { return js::json_string(js::json_cone(cone)); }

std::string assembly_bodies_json(const assembly::Assembly& a) {
  Json bodies = Json::array();
  for (const auto& part : a.parts)
    for (const auto& shape : part.shapes) {
      Json j = shape_json(shape, part.fixed ? "fixed" : "part");
      j["part"] = part.name;
      bodies.push_back(j);
    }
  return js::json_string(bodies, js::JsonLayout::one_line);
}

}  // namespace polycone::picture
