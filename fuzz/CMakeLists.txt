# libFuzzer targets (PIXSRP_FUZZ, clang): each reader of files pixsrp accepts. The test suite runs
# each for a few seconds from its seed corpus (fuzz/corpus/NAME) and replays every input in
# fuzz/regressions/NAME (inputs that once crashed, kept so that they never do again).
set(PIXSRP_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs in the test suite")
foreach(name spacecraft csv_table spad fourier spin_table checkpoint lookup erp_response)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE pixsrp::pixsrp pixsrp::eval)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work_${name})
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${name}> ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${CMAKE_CURRENT_BINARY_DIR}/work_${name} ${PIXSRP_FUZZ_SECONDS})
endforeach()
