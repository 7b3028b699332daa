# Every data file the binary needs, embedded; `vhuman --data DIR` overrides any
# of them with a file of the same name in DIR.
file(GLOB VH_DATA_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.json ${CMAKE_CURRENT_SOURCE_DIR}/*.story)
vh_embed(vh_data FILES ${VH_DATA_FILES})
add_library(vh_data STATIC ${vh_data_EMBEDDED_SOURCE} src/overrides.cpp src/read_file.cpp)
add_library(vh::data ALIAS vh_data)
target_include_directories(vh_data PUBLIC include)
target_link_libraries(vh_data PRIVATE vh::warnings)
