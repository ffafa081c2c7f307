# The 3-D viewer (`--html OUT`, issue 31) in a real browser: check_viewer.py runs the CLI on
# the examples, loads each page in Debian's headless chromium (WebGL on SwiftShader, no
# network) over the DevTools protocol, and checks the console, the requests and the
# screenshots (the part's projected box drawn, the contact markers' colours, an orbit).
# Label `browser`: left out of the sanitizer presets (the browser is the slow part, and the
# C++ it exercises is the same as cli_*'s). Needs chromium (scripts/bootstrap.sh) and a
# build with the viewer's files (web/node_modules, npm ci).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
find_program(POLYCONE_CHROMIUM chromium)
if(NOT POLYCONE_CHROMIUM)
  message(WARNING "chromium not found (Debian chromium, scripts/bootstrap.sh): the browser tests will fail")
  set(POLYCONE_CHROMIUM chromium)
endif()
set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer.py
    --polycone $<TARGET_FILE:polycone_cli> --source ${PROJECT_SOURCE_DIR}
    --chromium ${POLYCONE_CHROMIUM})
add_test(NAME browser_scenes COMMAND ${check} --out ${CMAKE_CURRENT_BINARY_DIR}/scenes
         peg fig5 modes grasps)
add_test(NAME browser_cones COMMAND ${check} --out ${CMAKE_CURRENT_BINARY_DIR}/cones
         cube cone octahedron assembly cwc)
set_tests_properties(browser_scenes browser_cones PROPERTIES LABELS browser TIMEOUT 240)

# Item 4: the pictures are whole on disk when the report's reader closed the pipe at once
# (no browser needed; --html too where the viewer is built in).
set(pipe_args)
if(EXISTS ${PROJECT_SOURCE_DIR}/web/node_modules/three/build/three.module.min.js)
  set(pipe_args --html)
endif()
add_test(NAME pictures_before_report
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_pipe.py
                 --polycone $<TARGET_FILE:polycone_cli> --source ${PROJECT_SOURCE_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/pipe ${pipe_args})
