#include "pictures.hpp"

#include <sstream>

#include "polycone/core/errors.hpp"
#include "polycone/picture/html.hpp"

namespace polycone::cli {

void Pictures::write(const std::string& path, const std::function<void(std::ostream&)>& draw) {
  if (path.empty()) return;
  std::ostringstream picture;
  try {
    draw(picture);
  } catch (const InputError&) {
    if (!error_) error_ = std::current_exception();
    return;
  }
  write_output(path, picture.str());
}

void Pictures::write_page(const std::string& path, const std::string& kind,
                          const io::SceneFile* file, const Scene& scene,
                          const std::function<void(std::ostream&)>& json) {
  if (path.empty()) return;
  write(path, [&](std::ostream& out) {
    std::ostringstream report;
    json(report);
    picture::HtmlView view;
    view.kind = kind;
    view.title = scene.name;
    view.file = file;
    view.scene = &scene;
    view.report_json = report.str();
    picture::write_html(out, view);
  });
}

void Pictures::refuse(const std::string& message) {
  if (!error_) error_ = std::make_exception_ptr(InputError(message));
}

void Pictures::finish() const {
  if (error_) std::rethrow_exception(error_);
}

}  // namespace polycone::cli
