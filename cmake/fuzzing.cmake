# MOTION_FUZZ: libFuzzer targets in tests/fuzz. Needs clang (Debian: clang-14, libclang-rt-14-dev).
# Coverage instrumentation and ASan/UBSan apply to every target, so the fuzzer sees the code it
# exercises; the fuzzer runtime itself is linked only into the fuzz targets.
if(MOTION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOTION_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(MOTION_SANITIZE_ADDRESS OR MOTION_SANITIZE_THREAD)
    message(FATAL_ERROR "MOTION_FUZZ brings its own sanitizers; leave MOTION_SANITIZE_* off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
