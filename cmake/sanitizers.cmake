# Sanitizers apply to every target in the tree, so a test sees the same instrumentation as the code.
if(MOTION_SANITIZE_ADDRESS AND MOTION_SANITIZE_THREAD)
  message(FATAL_ERROR "MOTION_SANITIZE_ADDRESS and MOTION_SANITIZE_THREAD are mutually exclusive")
endif()
if(MOTION_SANITIZE_ADDRESS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOTION_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# MOTION_SANITIZED: a sanitizer runtime owns the allocator (the allocation trap listens to its
# hooks) and the build is for the suites only, so the package is left to the plain build.
if(MOTION_SANITIZE_ADDRESS OR MOTION_SANITIZE_THREAD OR MOTION_FUZZ)
  set(MOTION_SANITIZED ON)
else()
  set(MOTION_SANITIZED OFF)
endif()
