# One interface target carries the project's warning set; MOTION_STRICT turns it into errors.
add_library(motion_warnings INTERFACE)
target_compile_options(motion_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(MOTION_STRICT)
  target_compile_options(motion_warnings INTERFACE -Werror)
endif()
