#include "cone_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <utility>

#include "command.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone::cli {
namespace {

bool is_zero_after_first(const std::vector<Rational>& row) {
  return std::all_of(row.begin() + 1, row.end(), [](const Rational& x) { return sgn(x) == 0; });
}

bool in_linearity(const io::CddMatrix& m, std::size_t i) {
  return std::binary_search(m.linearity.begin(), m.linearity.end(), i);
}

// A row with a nonzero first entry that only restates the origin (see read_cone_file).
bool is_origin_row(const io::CddMatrix& m, std::size_t i) {
  const std::vector<Rational>& row = m.rows[i];
  return sgn(row.front()) > 0 && !in_linearity(m, i) && is_zero_after_first(row);
}

// The matrix without its origin rows, the linearity renumbered. Throws for a polyhedron.
io::CddMatrix homogeneous_part(const io::CddMatrix& m, const std::string& path) {
  io::CddMatrix out = m;
  out.rows.clear();
  out.linearity.clear();
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    const std::vector<Rational>& row = m.rows[i];
    if (row.empty() || sgn(row.front()) == 0) {
      if (in_linearity(m, i)) out.linearity.push_back(out.rows.size());
      out.rows.push_back(row);
    } else if (!is_origin_row(m, i)) {
      throw InputError(path +
                       ": expected a cone (homogeneous cdd file: first column all zero); "
                       "polytopes and polyhedra are for `polycone convert` (row " +
                       std::to_string(i + 1) + " begins with " + row.front().get_str() + ")");
    }
  }
  return out;
}

template <class Form>
void write_form(const Form& form, const std::string& output) {
  write_output(output, io::to_cdd_string(io::cdd_matrix_of(form, /*homogeneous=*/true)));
}

namespace fs = std::filesystem;

// Two spellings of one file: "out.svg" and "./out.svg", a symbolic link and its target.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec)) return true;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return !ca.empty() && ca == cb;
}

[[noreturn]] void cannot_write(const std::string& path, const std::string& reason) {
  throw OutputError(path + ": cannot open for writing: " + reason);
}

void check_writable(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) cannot_write(path, "is a directory");
  if (fs::exists(status)) {
    // A FIFO or a device may block or act on open: only regular files are tried.
    if (!fs::is_regular_file(status)) return;
    errno = 0;
    std::ofstream probe(path, std::ios::binary | std::ios::app);  // does not truncate
    if (!probe) cannot_write(path, errno != 0 ? std::strerror(errno) : "permission denied");
    return;
  }
  // A dangling symbolic link: creating and removing a probe would delete the link itself.
  if (fs::is_symlink(fs::symlink_status(path, ec))) return;
  errno = 0;
  bool created = false;
  {
    std::ofstream probe(path, std::ios::binary);
    created = static_cast<bool>(probe);
  }
  if (!created) cannot_write(path, errno != 0 ? std::strerror(errno) : "cannot create it");
  fs::remove(path, ec);
}

}  // namespace

std::string input_name(const std::string& path) { return path == "-" ? kStdinName : path; }

io::CddMatrix read_cdd_input(const std::string& path, const io::CddReadOptions& options) {
  if (path == "-") return io::read_cdd(std::cin, kStdinName, options);
  return io::read_cdd_file(path, options);
}

io::SceneFile read_scene_input(const std::string& path) {
  if (path == "-") return io::read_scene(std::cin, kStdinName);
  return io::read_scene_file(path);
}

void require_stdin_once(const std::vector<std::string>& files) {
  if (std::count(files.begin(), files.end(), "-") > 1) {
    throw InputError(
        "'-' (the standard input) is given twice: it can be read once; give the second cone "
        "as a file");
  }
}

void check_outputs(const std::vector<OutputPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputPath& out = outputs[i];
    if (!is_stdout(out.path)) check_writable(out.path);
    for (std::size_t j = 0; j < i; ++j) {
      const OutputPath& other = outputs[j];
      const bool both_stdout = is_stdout(out.path) && is_stdout(other.path);
      if (both_stdout) {
        const auto named = [](const OutputPath& o) {
          return o.path.empty() ? "the output (no " + o.option + ")" : o.option + " " + o.path;
        };
        throw InputError(named(other) + " and " + named(out) +
                         " both write to the standard output: give " + out.option + " a file");
      }
      if (!is_stdout(out.path) && !is_stdout(other.path) && same_file(other.path, out.path)) {
        throw InputError(other.option + " " + other.path + " and " + out.option + " " + out.path +
                         " are the same file: the second output would overwrite the first; "
                         "give two paths");
      }
    }
  }
}

ConeFile read_cone_file(const std::string& path) {
  return cone_file_of(read_cdd_input(path), input_name(path));
}

ConeFile cone_file_of(const io::CddMatrix& matrix, const std::string& name) {
  const io::CddMatrix m = homogeneous_part(matrix, name);
  try {
    if (m.representation == io::Representation::H) {
      return ConeFile{name, io::Representation::H, Cone::from_face(io::face_form_of(m))};
    }
    return ConeFile{name, io::Representation::V, Cone::from_span(io::span_form_of(m))};
  } catch (const ParseError&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

void require_same_dimension(const ConeFile& a, const ConeFile& b) {
  const std::size_t da = a.cone.ambient_dim(), db = b.cone.ambient_dim();
  if (da == db) return;
  throw InputError(a.path + " is a cone in R^" + std::to_string(da) + " but " + b.path +
                   " is a cone in R^" + std::to_string(db) +
                   ": the two cones must live in the same space");
}

void write_cone_form(const FaceForm& face, const std::string& output) { write_form(face, output); }

void write_cone_form(const SpanForm& span, const std::string& output) { write_form(span, output); }

std::vector<Rational> parse_vector(const std::string& text, std::size_t dim,
                                   const std::string& option, const std::string& file) {
  std::vector<Rational> v;
  std::string item;
  const auto flush = [&] {
    if (item.empty()) return;
    Rational x;
    if (!parse_rational(item, x)) {
      throw InputError(option + ": '" + item + "' is not a number (entry " +
                       std::to_string(v.size() + 1) + "; expected integers, p/q or decimals)");
    }
    v.push_back(x);
    item.clear();
  };
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == ',') {
      flush();
    } else {
      item += c;
    }
  }
  flush();
  if (v.size() != dim) {
    throw InputError(option + " has " + std::to_string(v.size()) + " number" +
                     (v.size() == 1 ? "" : "s") + " but " + file + " is a cone in R^" +
                     std::to_string(dim) + ": expected " + std::to_string(dim));
  }
  return v;
}

Method method_of(const std::string& name) {
  if (name == "lp") return Method::lp;
  if (name == "conversion") return Method::conversion;
  return Method::automatic;
}

void print_text(const std::string& text) {
  std::cout << text << std::flush;
  if (!std::cout) throw OutputError("cannot write to the standard output");
}

void add_max_pieces_option(CLI::App* app, std::size_t& value, const std::string& description) {
  app->add_option("--max-pieces", value, description)
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1), std::size_t(1) << 40));
}

}  // namespace polycone::cli
