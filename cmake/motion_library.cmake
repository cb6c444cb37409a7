# motion_library(NAME <target> [DEPS ...])
# One folder is one library: its sources are the folder's *.cpp files, sub-folders included; files
# named main.cpp are executables, not library sources. The include root is the repository top, so
# code includes "rt/spsc_queue.hpp".
function(motion_library)
  cmake_parse_arguments(ML "" "NAME" "DEPS" ${ARGN})
  file(GLOB_RECURSE ml_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER ml_sources EXCLUDE REGEX "/main\\.cpp$")
  add_library(${ML_NAME} STATIC ${ml_sources})
  target_include_directories(${ML_NAME} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${ML_NAME} PUBLIC ${ML_DEPS} PRIVATE motion_warnings)
  target_compile_features(${ML_NAME} PUBLIC cxx_std_20)
endfunction()
