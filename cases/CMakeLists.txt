# segwave::app -- the command implementations (kept in a library so tests can call
# them in-process) and the `segwave` program.
file(GLOB segwave_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM segwave_app_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(segwave_app ${segwave_app_sources})
add_library(segwave::app ALIAS segwave_app)
target_include_directories(segwave_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)

# segwave --version: the project version and the git commit at configure time.
set(SEGWAVE_GIT_COMMIT "")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_QUIET)
  if(_rc EQUAL 0)
    set(SEGWAVE_GIT_COMMIT ${_commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      OUTPUT_VARIABLE _changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT _changes STREQUAL "")
      string(APPEND SEGWAVE_GIT_COMMIT "-dirty")
    endif()
  endif()
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/segwave_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/segwave_version.hpp @ONLY)
target_link_libraries(segwave_app PUBLIC segwave::grid segwave::coupling segwave::flow segwave::postprocess segwave::linear CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS} segwave_options)

# The MPI part of `segwave sweep` (src/mpi/sweep_ranks_mpi.cpp): a module the program loads with
# dlopen only when a sweep runs under mpirun (src/sweep_ranks.hpp), so that no other command
# loads Open MPI and its libraries. Built next to the program; the program also finds it in
# this build directory when the program alone is copied elsewhere.
add_library(segwave_mpi MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/mpi/sweep_ranks_mpi.cpp)
target_include_directories(segwave_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(segwave_mpi PRIVATE MPI::MPI_CXX segwave_options)
set_target_properties(segwave_mpi PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(segwave_app PRIVATE SEGWAVE_MPI_MODULE_DIR="$<TARGET_FILE_DIR:segwave_mpi>")

add_executable(segwave src/main.cpp)
target_link_libraries(segwave PRIVATE segwave::app segwave_options)
add_dependencies(segwave segwave_mpi)

# Diagnostic of the submerged-cylinder case (cases/submerged_cylinder/README.md): dumps
# the discrete linear operators of a free-surface case for linear_steady.py.
add_executable(segwave_dtn_dump ${CMAKE_CURRENT_SOURCE_DIR}/submerged_cylinder/linear/dtn_dump.cpp)
target_link_libraries(segwave_dtn_dump PRIVATE segwave::app segwave_options)
