# segwave::grid -- curves, point distributions, segments and sides, the segment
# linking, initialisation, elliptic and algebraic generation, quality, grid files.
file(GLOB segwave_grid_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(segwave_grid ${segwave_grid_sources})
add_library(segwave::grid ALIAS segwave_grid)
target_include_directories(segwave_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(segwave_grid PUBLIC segwave::core Eigen3::Eigen PRIVATE segwave_options)
# UMFPACK through its header only: the LU solver loads the library when it first factorises
# (src/elliptic.cpp, core SharedLibrary), so that a process that never uses it starts without it.
target_include_directories(segwave_grid PRIVATE ${SuiteSparse_INCLUDE_DIR})
target_compile_definitions(segwave_grid PRIVATE SEGWAVE_UMFPACK_LIBRARY="${SuiteSparse_UMFPACK_SONAME}")
