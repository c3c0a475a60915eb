# FindCGNS: Debian's libcgns-dev ships no CMake package, so locate the mid-level library
# and its header and expose them as the imported target CGNS::CGNS.
#
# Executables link the static archives of CGNS and of its serial HDF5 where they exist
# (libcgns.a, hdf5/serial/libhdf5.a): only the parts of HDF5 that CGNS calls are linked, so
# the program does not load Debian's shared HDF5 with the libraries of its S3 driver (curl,
# TLS, Kerberos, LDAP, SSH: about 30 shared libraries and 15 ms of process start). Shared
# objects (the Python module) link the shared libcgns: the archives are not
# position-independent code.
include(FindPackageHandleStandardArgs)
find_path(CGNS_INCLUDE_DIR NAMES cgnslib.h)
find_library(CGNS_LIBRARY NAMES cgns)
find_library(CGNS_STATIC_LIBRARY NAMES libcgns.a)
find_library(CGNS_HDF5_STATIC_LIBRARY NAMES libhdf5_serial.a libhdf5.a PATH_SUFFIXES hdf5/serial)
find_library(CGNS_SZIP_LIBRARY NAMES sz)
find_library(CGNS_ZLIB_LIBRARY NAMES z)
find_package_handle_standard_args(CGNS REQUIRED_VARS CGNS_LIBRARY CGNS_INCLUDE_DIR)
if(CGNS_FOUND AND NOT TARGET CGNS::CGNS)
  add_library(CGNS::shared UNKNOWN IMPORTED)
  set_target_properties(CGNS::shared PROPERTIES
    IMPORTED_LOCATION ${CGNS_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${CGNS_INCLUDE_DIR})
  add_library(CGNS::CGNS INTERFACE IMPORTED)
  set_target_properties(CGNS::CGNS PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${CGNS_INCLUDE_DIR})
  if(CGNS_STATIC_LIBRARY AND CGNS_HDF5_STATIC_LIBRARY AND CGNS_SZIP_LIBRARY AND CGNS_ZLIB_LIBRARY)
    add_library(CGNS::static STATIC IMPORTED)
    set_target_properties(CGNS::static PROPERTIES
      IMPORTED_LOCATION ${CGNS_STATIC_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${CGNS_INCLUDE_DIR}
      INTERFACE_LINK_LIBRARIES "${CGNS_HDF5_STATIC_LIBRARY};${CGNS_SZIP_LIBRARY};${CGNS_ZLIB_LIBRARY};${CMAKE_DL_LIBS};m")
    # The consumer decides: $<TARGET_PROPERTY:TYPE> is the type of the target being linked.
    set_target_properties(CGNS::CGNS PROPERTIES
      INTERFACE_LINK_LIBRARIES "$<IF:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>,CGNS::static,CGNS::shared>")
  else()
    message(STATUS "CGNS: no static archives of CGNS and serial HDF5; the shared libcgns for every target")
    set_target_properties(CGNS::CGNS PROPERTIES INTERFACE_LINK_LIBRARIES CGNS::shared)
  endif()
endif()
