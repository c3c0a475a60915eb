# libFuzzer targets (SEGWAVE_FUZZ=ON, clang; preset `fuzz`): the readers of segwave's
# inputs on arbitrary bytes, under AddressSanitizer and UndefinedBehaviorSanitizer.
# scripts/fuzz.sh builds the seed corpora from the cases and runs them. toml_unguarded is
# toml++ without the guard, for comparison.
foreach(target deck restart toml_input checkpoint case_readers toml_unguarded)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE segwave::app segwave_options)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(fuzz_case_readers PRIVATE SEGWAVE_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
