#pragma once
// The pictures of a run (`--svg OUT`, `--html OUT`), written before its report: a reader
// that closes the standard output early (`polycone analyze s.json --svg s.svg | head`) ends
// the run with SIGPIPE while the report is written, and the pictures are already whole on
// disk by then (FORMATS.md 6). A picture that cannot be drawn (a spatial scene's --svg, a
// viewer built without three.js) never costs the report: its error is kept, the report is
// written, and then the error is thrown (exit 2).
#include <exception>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "output_file.hpp"
#include "polycone/contact/scene.hpp"
#include "polycone/io/scene_json.hpp"

namespace polycone::cli {

class Pictures {
 public:
  /// Draws into memory and writes OUT now, unless `path` is empty. An InputError of `draw`
  /// is kept for finish(); an OutputError is thrown at once.
  void write(const std::string& path, const std::function<void(std::ostream&)>& draw);
  /// `--html OUT`: a 3-D page of `kind` (polycone/picture/html.hpp) with the bodies of
  /// `file` (when given), the contacts of `scene` and the report `json` writes (its --json).
  void write_page(const std::string& path, const std::string& kind, const io::SceneFile* file,
                  const Scene& scene, const std::function<void(std::ostream&)>& json);
  /// Keeps `message` as the error of a picture that cannot be drawn.
  void refuse(const std::string& message);
  /// @throws the first kept error, after the report is written.
  void finish() const;

 private:
  std::exception_ptr error_;
};

}  // namespace polycone::cli
