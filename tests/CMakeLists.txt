include(GoogleTest)
file(GLOB segwave_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(segwave_tests ${segwave_test_sources})
target_link_libraries(segwave_tests PRIVATE segwave::app segwave::grid segwave::flow segwave::coupling segwave::postprocess segwave::linear
  nlohmann_json::nlohmann_json CGNS::CGNS VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser GTest::gtest_main segwave_options)
target_compile_definitions(segwave_tests PRIVATE
  SEGWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEGWAVE_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SEGWAVE_PROGRAM="$<TARGET_FILE:segwave>")
# test_bad_input.cpp and the sweep tests run the program itself.
add_dependencies(segwave_tests segwave)
gtest_discover_tests(segwave_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
# Kill -9 at random moments of a free-surface run and a full disk, then --resume: every
# output equals the uninterrupted run's (2 trials here; scripts/kill_resume.sh N for more).
add_test(NAME KillResume COMMAND ${PROJECT_SOURCE_DIR}/scripts/kill_resume.sh 2 $<TARGET_FILE:segwave>)
set_tests_properties(KillResume PROPERTIES TIMEOUT 900)
