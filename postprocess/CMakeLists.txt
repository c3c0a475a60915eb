# segwave::postprocess -- VTK XML (ParaView), CGNS and CSV writers, comparison metrics.
file(GLOB segwave_postprocess_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(segwave_postprocess ${segwave_postprocess_sources})
add_library(segwave::postprocess ALIAS segwave_postprocess)
target_include_directories(segwave_postprocess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(segwave_postprocess PUBLIC segwave::grid nlohmann_json::nlohmann_json PRIVATE CGNS::CGNS segwave_options)
