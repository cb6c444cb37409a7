find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# motion_idl_types(<target> IDL <files...> [OPTIONS <fastddsgen options...>])
# Generates C++ types for IDL files at build time into the build tree and compiles them into
# one static library. The generated code is not ours: it builds without the project's warning
# set and its headers are SYSTEM includes, so MOTION_STRICT judges only hand-written code.
function(motion_idl_types target)
  cmake_parse_arguments(MI "" "" "IDL;OPTIONS" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_gen)
  set(sources)
  foreach(idl ${MI_IDL})
    get_filename_component(stem ${idl} NAME_WE)
    get_filename_component(idl_abs ${idl} ABSOLUTE)
    set(generated ${out_dir}/${stem}.cxx ${out_dir}/${stem}.h
                  ${out_dir}/${stem}PubSubTypes.cxx ${out_dir}/${stem}PubSubTypes.h)
    add_custom_command(
      OUTPUT ${generated}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
      COMMAND ${FASTDDSGEN} -replace ${MI_OPTIONS} -d ${out_dir} ${idl_abs}
      DEPENDS ${idl_abs}
      COMMENT "fastddsgen ${stem}.idl"
      VERBATIM)
    list(APPEND sources ${generated})
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} SYSTEM PUBLIC ${out_dir})
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

motion_idl_types(motion_dds_idl IDL idl/motiond.idl idl/joint_state.idl)

motion_library(NAME motion_dds DEPS motion_rt motion_dds_idl fastrtps fastcdr Threads::Threads)
