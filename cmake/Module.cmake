# vh_module(name PUBLIC deps... PRIVATE deps... PRIVATE_INCLUDES dirs...): the static library vh_<name>
# (alias vh::<name>) from <name>/src/*.cpp, public headers in <name>/include.
function(vh_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE;PRIVATE_INCLUDES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(vh_${name} STATIC ${sources})
  add_library(vh::${name} ALIAS vh_${name})
  target_include_directories(vh_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${ARG_PRIVATE_INCLUDES})
  target_link_libraries(vh_${name} PUBLIC ${ARG_PUBLIC} PRIVATE vh::warnings ${ARG_PRIVATE})
endfunction()
