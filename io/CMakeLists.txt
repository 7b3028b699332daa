# TinyGLTF: Debian ships it as a shared library (the implementation compiled in).
find_package(TinyGLTF REQUIRED)

# The PNG writer, a plugin: OpenImageIO brings ~270 shared libraries (OpenCV,
# ffmpeg, DCMTK…) that cost every vhuman process ~0.2 s and ~100 MB at start-up
# when linked in, so only this module links it, and vh_io loads it with dlopen
# the first time an image is written (src/png_plugin.h: where it looks).
# app/CMakeLists.txt puts it beside vhuman.
add_library(vh_image_oiio MODULE plugin/png_oiio.cpp)
target_link_libraries(vh_image_oiio PRIVATE PkgConfig::OIIO vh::warnings)
# Only the C entry point is exported.
set_target_properties(vh_image_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

vh_module(io PUBLIC vh::world vh::motion vh::attention vh::planner PRIVATE TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS}
          PRIVATE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/plugin)
target_compile_definitions(vh_io PRIVATE VH_IMAGE_PLUGIN_NAME="$<TARGET_FILE_NAME:vh_image_oiio>"
                                         VH_IMAGE_PLUGIN_PATH="$<TARGET_FILE:vh_image_oiio>")
# Whatever links vh_io can write images, so the plugin is built with it.
add_dependencies(vh_io vh_image_oiio)
