# The fuzz targets of tests/fuzz/targets/ (README.md there), one per parser, built two ways:
# - with -DWERKBANK_FUZZ=ON and clang: one libFuzzer program per target (fuzz_<name>, all of
#   them: target `fuzzers`), run by scripts/fuzz.sh;
# - in the normal build: one GoogleTest binary (werkbank_fuzz_tests) that runs every seed of
#   corpus/<name>/ and every input of regressions/<name>/ through its target, so each crash
#   the fuzzer ever found stays a test.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)
set(fuzz_libraries werkbank::dialog werkbank::db werkbank::perception werkbank::reasoning
                   werkbank::assembly werkbank::core)

if(WERKBANK_FUZZ)
  add_custom_target(fuzzers)
  foreach(source ${fuzz_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(fuzz_${name} ${source})
    target_compile_definitions(fuzz_${name} PRIVATE WERKBANK_LIBFUZZER)
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libraries})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${name})
  endforeach()
  return()
endif()

add_executable(werkbank_fuzz_tests ${fuzz_sources} corpus_test.cpp)
target_link_libraries(werkbank_fuzz_tests PRIVATE ${fuzz_libraries} GTest::gtest GTest::gtest_main)
target_compile_definitions(werkbank_fuzz_tests PRIVATE
  WERKBANK_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
werkbank_project_options(werkbank_fuzz_tests)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(werkbank_fuzz_tests PRIVATE -O1)
endif()
gtest_discover_tests(werkbank_fuzz_tests PROPERTIES LABELS "unit;fuzz" DISCOVERY_TIMEOUT 60)
