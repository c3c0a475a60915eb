# segwave::linear -- the linear free-surface reference, independent of the finite-difference
# solver: the exponential integral, the two-dimensional Kelvin (wave-source) Green function
# for deep water, and a panel method for a submerged body (vortex and source panels, Kutta
# condition, wave train, wave resistance). Uses the section geometry of segwave::grid only.
file(GLOB segwave_linear_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(segwave_linear ${segwave_linear_sources})
add_library(segwave::linear ALIAS segwave_linear)
target_include_directories(segwave_linear PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(segwave_linear PUBLIC segwave::grid PRIVATE Eigen3::Eigen segwave_options)
