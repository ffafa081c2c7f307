#pragma once
// Internal: the 3-D viewer's files, embedded at build time by cmake/embed_viewer.cmake into
// a generated source (build/src/generated/html_assets.cpp).
namespace polycone::picture::detail {

extern const char* const kThreeSource;    ///< web/node_modules/three/build/three.module.min.js
extern const char* const kThreeLicense;   ///< web/node_modules/three/LICENSE
extern const char* const kViewerScript;   ///< web/viewer.js
extern const char* const kViewerStyle;    ///< web/viewer.css
extern const char* const kThreeVersion;   ///< three's package.json "version"
extern const char* const kViewerMissing;  ///< empty, or what is missing and how to get it

}  // namespace polycone::picture::detail
