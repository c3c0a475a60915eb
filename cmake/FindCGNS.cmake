# FindCGNS: Debian's libcgns-dev ships no CMake package, so locate the mid-level library
# and its header and expose them as the imported target CGNS::CGNS.
include(FindPackageHandleStandardArgs)
find_path(CGNS_INCLUDE_DIR NAMES cgnslib.h)
find_library(CGNS_LIBRARY NAMES cgns)
find_package_handle_standard_args(CGNS REQUIRED_VARS CGNS_LIBRARY CGNS_INCLUDE_DIR)
if(CGNS_FOUND AND NOT TARGET CGNS::CGNS)
  add_library(CGNS::CGNS UNKNOWN IMPORTED)
  set_target_properties(CGNS::CGNS PROPERTIES
    IMPORTED_LOCATION ${CGNS_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${CGNS_INCLUDE_DIR})
endif()
