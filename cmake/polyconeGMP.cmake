# Imported target polycone_gmp::gmpxx for GMP and its C++ interface (Debian: libgmp-dev).
# Shared by the build and by the installed package config, so that consumers of
# polycone::polycone find GMP the same way.
if(NOT TARGET polycone_gmp::gmpxx)
  find_path(POLYCONE_GMP_INCLUDE_DIR gmpxx.h)
  find_library(POLYCONE_GMP_LIBRARY gmp)
  find_library(POLYCONE_GMPXX_LIBRARY gmpxx)
  if(NOT POLYCONE_GMP_INCLUDE_DIR OR NOT POLYCONE_GMP_LIBRARY OR NOT POLYCONE_GMPXX_LIBRARY)
    message(FATAL_ERROR "GMP with its C++ interface was not found: install libgmp-dev "
                        "(scripts/bootstrap.sh does this)")
  endif()
  add_library(polycone_gmp::gmpxx INTERFACE IMPORTED)
  set_target_properties(polycone_gmp::gmpxx PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${POLYCONE_GMP_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${POLYCONE_GMPXX_LIBRARY};${POLYCONE_GMP_LIBRARY}")
endif()
