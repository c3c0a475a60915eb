# segwave::core -- what every library shares: the error types and the checks that throw
# them, atomic file output, checked input files, the memory a run may use, shared
# libraries loaded when first needed, and the three-point differences on non-uniform
# abscissae.
add_library(segwave_core src/atomic_file.cpp src/input_file.cpp src/memory.cpp src/shared_library.cpp)
add_library(segwave::core ALIAS segwave_core)
target_include_directories(segwave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(segwave_core PUBLIC ${CMAKE_DL_LIBS} PRIVATE segwave_options)
