# segwave::coupling -- the time-dependent free-surface problem: state, right-hand side,
# time integration, damping zones, filtering, checkpoints. Knows the flow only through
# the SurfaceSolver interface (the Dirichlet-to-Neumann step).
file(GLOB segwave_coupling_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(segwave_coupling ${segwave_coupling_sources})
add_library(segwave::coupling ALIAS segwave_coupling)
target_include_directories(segwave_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(segwave_coupling PUBLIC segwave::grid segwave::flow PRIVATE segwave_options)
