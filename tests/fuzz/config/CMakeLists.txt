# libFuzzer target for config::load_string, built with -DMOTION_FUZZ=ON under clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DMOTION_FUZZ=ON
#   ninja -C build-fuzz fuzz_config && build-fuzz/bin/fuzz_config tests/fuzz/config/corpus
# The seed corpus is also replayed by the unit tests with any compiler.
option(MOTION_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(NOT MOTION_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "MOTION_FUZZ needs clang (libFuzzer); fuzz_config is not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

# The loader's own sources again, with coverage and sanitizers, so the fuzzer sees inside them
# while motion_config stays uninstrumented for everything else in this build.
get_target_property(motion_config_fuzz_sources motion_config SOURCES)
add_library(motion_config_fuzz STATIC ${motion_config_fuzz_sources})
target_include_directories(motion_config_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(motion_config_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(motion_config_fuzz PUBLIC yaml-cpp PRIVATE motion_warnings)

add_executable(fuzz_config fuzz_load_string.cpp)
target_compile_options(fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_config PRIVATE motion_config_fuzz motion_warnings)

# A short bounded run from the seeds: a regression check, not a fuzzing campaign. New inputs
# go to the first directory, in the build tree, so the committed seeds stay as they are.
set(motion_fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_work)
file(MAKE_DIRECTORY ${motion_fuzz_work})
add_test(NAME fuzz_config_smoke
         COMMAND fuzz_config -runs=5000 -max_len=4096 ${motion_fuzz_work}
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz_config_smoke PROPERTIES LABELS fuzz)
