# The Python module: `import polycone` (pybind11, Debian's pybind11-dev and python3-dev).
#
# The package is assembled in the build tree as build/python/polycone/ (the compiled
# _polycone module beside the Python files), so that PYTHONPATH=build/python imports it;
# `cmake --install` puts the same folder into POLYCONE_PYTHON_INSTALL_DIR under the prefix.
# The top-level CMakeLists.txt finds Python3 (Interpreter, Development.Module) and pybind11
# before any folder looks for Python, so that every test runs the interpreter the module is
# built for.
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/polycone)

# NO_EXTRAS: no link-time optimization (the library it links is built without it, and GCC 12
# reports false -Wstringop-overflow warnings in LTO) and no stripping.
pybind11_add_module(_polycone MODULE NO_EXTRAS
  src/module.cpp
  src/types.cpp
  src/convert.cpp
  src/array_view.cpp
  src/bind_cone.cpp
  src/bind_cdd.cpp
  src/bind_scene.cpp
  src/bind_analysis.cpp
  src/bind_assembly.cpp
  src/bind_polytope.cpp
  src/bind_picture.cpp
)
target_link_libraries(_polycone PRIVATE polycone::polycone)
target_compile_options(_polycone PRIVATE ${POLYCONE_WARNINGS})
target_compile_definitions(_polycone PRIVATE POLYCONE_VERSION="${PROJECT_VERSION}")
set_target_properties(_polycone PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files, copied at build time (an edit is picked up by the next build).
set(python_files
  polycone/__init__.py
  polycone/__init__.pyi
  polycone/py.typed
  polycone/_results.py
  polycone/_reports.py
  polycone/_union.py
  polycone/_pictures.py
  polycone/polytope.py
  polycone/cdd/__init__.py
  polycone/cdd/gmp.py
)
set(copied)
foreach(f IN LISTS python_files)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${f})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f}
    COMMENT "Copying ${f}")
  list(APPEND copied ${out})
endforeach()
add_custom_target(polycone_python_files ALL DEPENDS ${copied})
add_dependencies(_polycone polycone_python_files)

# ---- install: <prefix>/lib/python3.X/{dist,site}-packages/polycone ----
# Debian's python3 reads /usr/local/lib/python3.X/dist-packages (its posix_local scheme), so
# with the default prefix `import polycone` works at once; other interpreters use
# site-packages. With --prefix DIR, add DIR/<this folder> to PYTHONPATH.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig; print('dist-packages' if 'dist-packages' in sysconfig.get_path('platlib') else 'site-packages')"
  OUTPUT_VARIABLE packages_kind OUTPUT_STRIP_TRAILING_WHITESPACE)
set(POLYCONE_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${packages_kind}"
  CACHE STRING "Where `cmake --install` puts the polycone package, relative to the prefix")
install(TARGETS _polycone LIBRARY DESTINATION ${POLYCONE_PYTHON_INSTALL_DIR}/polycone COMPONENT python)
install(DIRECTORY polycone/ DESTINATION ${POLYCONE_PYTHON_INSTALL_DIR}/polycone COMPONENT python
        FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)

# ---- tests: pytest (Debian's python3-pytest) and the examples, with the module's interpreter ----
if(POLYCONE_BUILD_TESTS)
  set(python_env
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
    "PYTHONDONTWRITEBYTECODE=1"
    "POLYCONE_CLI=$<TARGET_FILE:polycone_cli>"
    "POLYCONE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  file(GLOB test_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tests CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t IN LISTS test_files)
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python_${name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/${t}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 600)
  endforeach()

  file(GLOB example_files RELATIVE ${PROJECT_SOURCE_DIR}/examples/python CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/examples/python/[0-9][0-9]_*.py)
  foreach(e IN LISTS example_files)
    get_filename_component(name ${e} NAME_WE)
    add_test(NAME example_python_${name}
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${e}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/examples/python)
    set_tests_properties(example_python_${name} PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 300)
  endforeach()

  # The example notebook, executed as Jupyter does (run_notebook.py: nbconvert --execute, or
  # its code cells as a script where Debian's jupyter-nbconvert is missing).
  add_test(NAME example_python_notebook
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_notebook.py
            ${PROJECT_SOURCE_DIR}/examples/python/05_notebook.ipynb ${CMAKE_CURRENT_BINARY_DIR}/notebooks)
  set_tests_properties(example_python_notebook PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 300)

  # `cmake --install` into a scratch prefix, then the module imported from there alone.
  add_test(NAME python_installed_module
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_install.py
            ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_check
            ${POLYCONE_PYTHON_INSTALL_DIR} ${PROJECT_SOURCE_DIR}/examples/scenes/fig5.json)
  set_tests_properties(python_installed_module PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 300)

  # The package as pip users get it (pyproject.toml, setup.py): the wheel built from this
  # build directory (setup.py reuses it: POLYCONE_BUILD_DIR), installed into a fresh venv
  # under it, the pytest suite run against the installed package, `pip uninstall` leaving
  # nothing. Needs Debian's python3-build, python3-venv and python3-wheel.
  add_test(NAME python_wheel_venv
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_wheel.py
            ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wheel_check)
  set_tests_properties(python_wheel_venv PROPERTIES
    ENVIRONMENT "POLYCONE_CLI=$<TARGET_FILE:polycone_cli>"
    # it brings the module up to date in this build directory: not beside another build step
    RUN_SERIAL TRUE
    TIMEOUT 600)
endif()
