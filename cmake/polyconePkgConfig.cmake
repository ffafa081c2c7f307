# polycone.pc, installed beside the CMake package (<libdir>/pkgconfig): `pkg-config --cflags
# --libs polycone` for projects that do not use CMake. The file is written at install time,
# so that `cmake --install build --prefix DIR` (and DESTDIR, as dpkg-buildpackage uses) puts
# the prefix the files are really installed under into it. GMP comes through Debian's
# gmpxx.pc and gmp.pc (libgmp-dev).
set(pc_template ${CMAKE_CURRENT_LIST_DIR}/polycone.pc.in)
set(pc_out ${PROJECT_BINARY_DIR}/pkgconfig/polycone.pc)
foreach(kind LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${kind}}")
    set(pc_${kind} "${CMAKE_INSTALL_${kind}}")
  else()
    set(pc_${kind} "\\\${prefix}/${CMAKE_INSTALL_${kind}}")  # ${prefix} in the file
  endif()
endforeach()
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(pc_destination "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
else()
  set(pc_destination "\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig")
endif()
install(CODE "
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  set(PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(PC_LIBDIR \"${pc_LIBDIR}\")
  set(PC_INCLUDEDIR \"${pc_INCLUDEDIR}\")
  configure_file(\"${pc_template}\" \"${pc_out}\" @ONLY)
  file(INSTALL DESTINATION \"${pc_destination}\" TYPE FILE FILES \"${pc_out}\")
")
