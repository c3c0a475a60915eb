# segwave::app -- the command implementations (kept in a library so tests can call
# them in-process) and the `segwave` program.
file(GLOB segwave_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM segwave_app_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(segwave_app ${segwave_app_sources})
add_library(segwave::app ALIAS segwave_app)
target_include_directories(segwave_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(segwave_app PUBLIC segwave::grid segwave::coupling segwave::flow segwave::postprocess segwave::linear CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus segwave_options)

add_executable(segwave src/main.cpp)
target_link_libraries(segwave PRIVATE segwave::app segwave_options)

# Diagnostic of the submerged-cylinder case (cases/submerged_cylinder/README.md): dumps
# the discrete linear operators of a free-surface case for linear_steady.py.
add_executable(segwave_dtn_dump ${CMAKE_CURRENT_SOURCE_DIR}/submerged_cylinder/linear/dtn_dump.cpp)
target_link_libraries(segwave_dtn_dump PRIVATE segwave::app segwave_options)
