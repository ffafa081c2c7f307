#pragma once
// What the CLI's subcommands share: reading the files named on the command line (cone
// files, cdd files, scenes; "-" is the standard input), checking and writing the outputs,
// and parsing the vectors and methods options give. The reports are io's.
#include <string>
#include <vector>

#include "output_file.hpp"  // write_output
#include "polycone/cone/cone.hpp"
#include "polycone/cone/decisions.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/io/cdd_file.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone::cli {

// ---- inputs: a FILE of "-" is the standard input ----

/// How messages name the standard input.
inline constexpr const char* kStdinName = "<stdin>";

/// The name of an input FILE in messages: "<stdin>" for "-", else the path as given.
std::string input_name(const std::string& path);

/// read_cdd_file, or read_cdd on the standard input for "-".
io::CddMatrix read_cdd_input(const std::string& path, const io::CddReadOptions& options = {});
/// read_scene_file, or read_scene on the standard input for "-" (what the file says; the
/// commands derive its contacts, io::scene_with_contacts).
io::SceneFile read_scene_input(const std::string& path);

/// The standard input can be read once: @throws InputError when "-" is given twice.
void require_stdin_once(const std::vector<std::string>& files);

// ---- outputs: an OUT of "-" (or none) is the standard output ----

/// An output option and its value ("" or "-": the standard output).
struct OutputPath {
  std::string option;  ///< "-o", "--svg"
  std::string path;
};

/// Checks the outputs before any work, so that a run never computes (and prints a report)
/// only to fail on its last file: each file can be created or opened for writing (a file
/// that does not exist yet is created and removed again, so a failed run leaves nothing
/// behind; an existing one is opened without truncating it), and no two outputs are the
/// same file (by path, or by identity when both exist) or both the standard output.
/// @throws OutputError "OUT: cannot open for writing: reason", and InputError naming both
///   options when two outputs are the same.
void check_outputs(const std::vector<OutputPath>& outputs);

/// A cone read from a cdd file, in the form the file gives (H: face form, V: span form).
struct ConeFile {
  std::string path;
  io::Representation representation = io::Representation::H;
  Cone cone;
};

/// Reads a homogeneous cdd file (first column all zero), or the standard input for "-", as a
/// cone; the result's path is input_name(path), for messages.
///
/// Two kinds of rows with a nonzero first entry describe no more than the origin and are
/// dropped, so that every cone polycone writes can be read back: the V point `t 0 .. 0`
/// (t > 0), which is how cddlib and polycone write the cone {0}, and the H row `b 0 .. 0`
/// with b > 0, the always-true `b >= 0` that `convert` writes for it.
/// @throws InputError "PATH: expected a cone (...)" for any other inhomogeneous file (a
///   polytope or polyhedron), and the reader's ParseError for a malformed file.
ConeFile read_cone_file(const std::string& path);
/// The same on a matrix already read; `name` names it in messages.
ConeFile cone_file_of(const io::CddMatrix& matrix, const std::string& name);

/// @throws InputError naming both files and their dimensions when the cones live in
///   different spaces.
void require_same_dimension(const ConeFile& a, const ConeFile& b);

/// Writes a face form as a homogeneous H file, or a span form as a homogeneous V file, to
/// `output` (stdout when empty). @throws OutputError when the output cannot be written.
void write_cone_form(const FaceForm& face, const std::string& output);

void write_cone_form(const SpanForm& span, const std::string& output);

/// Parses the numbers of `text` (integers, p/q or decimals, separated by blanks or
/// commas) into a vector of R^dim. `option` names the option in messages, `file` the cone.
/// @throws InputError on a non-number or a wrong count.
std::vector<Rational> parse_vector(const std::string& text, std::size_t dim,
                                   const std::string& option, const std::string& file);

/// "auto", "lp" or "conversion" (the values the --method option accepts).
Method method_of(const std::string& name);

/// Writes `text` (a report) to stdout. @throws OutputError if stdout fails.
void print_text(const std::string& text);

}  // namespace polycone::cli
