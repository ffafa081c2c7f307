# Fails when a module's file includes a header of a module it may not use: the dependency
# arrows of docs/ARCHITECTURE.md, enforced at build time (src/CMakeLists.txt runs it before
# each module's object library is compiled).
#
#   cmake -DMODULE=io -DALLOWED="core;numeric;..." -DFILES="a.cpp;b.hpp" -DSTAMP=out.stamp
#         -P check_module_includes.cmake
#
# A header of module M is named "polycone/M/..." (public) or "M/..." (internal, from src/).
# Headers of the module itself, of the standard library and of other packages are not
# checked.
cmake_policy(SET CMP0057 NEW)  # IN_LIST
if(NOT DEFINED MODULE OR NOT DEFINED FILES)
  message(FATAL_ERROR "check_module_includes.cmake: needs -DMODULE and -DFILES")
endif()
set(modules core numeric linalg lp cone contact geometry analysis assembly synthesis io picture)
set(faults "")
foreach(file IN LISTS FILES)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  set(number 0)
  foreach(line IN LISTS lines)
    string(REGEX MATCH "\"(polycone/)?([a-z_]+)/" match "${line}")
    if(NOT match)
      continue()
    endif()
    set(used "${CMAKE_MATCH_2}")
    if(used STREQUAL MODULE OR NOT used IN_LIST modules)
      continue()
    endif()
    if(NOT used IN_LIST ALLOWED)
      string(STRIP "${line}" line)
      string(APPEND faults "\n  ${file}: ${line}: module '${MODULE}' may not use '${used}'")
    endif()
  endforeach()
endforeach()
if(faults)
  list(JOIN ALLOWED ", " allowed_text)
  message(FATAL_ERROR "module '${MODULE}' includes a module it may not use (it may use: "
                      "${allowed_text}; docs/ARCHITECTURE.md):${faults}")
endif()
if(DEFINED STAMP)
  file(WRITE "${STAMP}" "")
endif()
