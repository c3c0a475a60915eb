# segwave::flow -- the potential-flow solver on segmented grids: the conservative
# Laplace operator assembled over the segment linking's cells, boundary conditions,
# wake cuts and the Kutta condition, velocities, pressure and forces.
file(GLOB segwave_flow_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(segwave_flow ${segwave_flow_sources})
add_library(segwave::flow ALIAS segwave_flow)
target_include_directories(segwave_flow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(segwave_flow PUBLIC segwave::grid PRIVATE segwave_options)
# CHOLMOD through its header only: loaded when the first flow system is factorised
# (src/kept_preconditioner.cpp, core SharedLibrary), so that a process that solves no flow starts without it.
target_include_directories(segwave_flow PRIVATE ${SuiteSparse_INCLUDE_DIR})
target_compile_definitions(segwave_flow PRIVATE SEGWAVE_CHOLMOD_LIBRARY="${SuiteSparse_CHOLMOD_SONAME}")
