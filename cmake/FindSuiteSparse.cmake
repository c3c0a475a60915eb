# FindSuiteSparse: Debian's SuiteSparse 5.x ships no CMake package, so locate the
# components we use and expose them as imported targets SuiteSparse::<COMPONENT>, and their
# sonames as SuiteSparse_<COMPONENT>_SONAME (the file a program loads with dlopen, e.g.
# libumfpack.so.5; the library's file name where objdump cannot tell).
include(FindPackageHandleStandardArgs)
find_path(SuiteSparse_INCLUDE_DIR NAMES umfpack.h cholmod.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_CONFIG_LIBRARY NAMES suitesparseconfig)
set(_ss_required SuiteSparse_INCLUDE_DIR SuiteSparse_CONFIG_LIBRARY)
foreach(_comp IN LISTS SuiteSparse_FIND_COMPONENTS)
  string(TOLOWER ${_comp} _lib)
  find_library(SuiteSparse_${_comp}_LIBRARY NAMES ${_lib})
  list(APPEND _ss_required SuiteSparse_${_comp}_LIBRARY)
  if(SuiteSparse_${_comp}_LIBRARY AND NOT TARGET SuiteSparse::${_comp})
    add_library(SuiteSparse::${_comp} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${_comp} PROPERTIES
      IMPORTED_LOCATION ${SuiteSparse_${_comp}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_INCLUDE_DIR}
      INTERFACE_LINK_LIBRARIES ${SuiteSparse_CONFIG_LIBRARY})
  endif()
  if(SuiteSparse_${_comp}_LIBRARY AND NOT SuiteSparse_${_comp}_SONAME)
    get_filename_component(_soname ${SuiteSparse_${_comp}_LIBRARY} NAME)
    if(CMAKE_OBJDUMP)
      execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${SuiteSparse_${_comp}_LIBRARY} OUTPUT_VARIABLE _dump ERROR_QUIET)
      if(_dump MATCHES "SONAME +([^ \n]+)")
        set(_soname ${CMAKE_MATCH_1})
      endif()
    endif()
    set(SuiteSparse_${_comp}_SONAME ${_soname} CACHE STRING "soname of SuiteSparse's ${_lib}")
  endif()
  set(SuiteSparse_${_comp}_FOUND TRUE)
endforeach()
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS ${_ss_required} HANDLE_COMPONENTS)
