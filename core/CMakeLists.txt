# segwave::core -- what every library shares: the error types and the checks that throw
# them, and the three-point differences on non-uniform abscissae (header only).
add_library(segwave_core INTERFACE)
add_library(segwave::core ALIAS segwave_core)
target_include_directories(segwave_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
