# segwave::flow -- the potential-flow solver on segmented grids: the conservative
# Laplace operator assembled over the segment linking's cells, boundary conditions,
# wake cuts and the Kutta condition, velocities, pressure and forces.
file(GLOB segwave_flow_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(segwave_flow ${segwave_flow_sources})
add_library(segwave::flow ALIAS segwave_flow)
target_include_directories(segwave_flow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(segwave_flow PUBLIC segwave::grid PRIVATE SuiteSparse::CHOLMOD segwave_options)
