cmake_minimum_required(VERSION 3.25)
project(vhuman VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WERROR "Treat compiler warnings as errors" OFF)
option(VH_BUILD_TESTS "Build the test suite" ON)
option(VH_BUILD_BENCH "Build the benchmarks" ON)

# Warnings are an INTERFACE target linked PRIVATE by every project target, so
# third-party code keeps its own flags.
add_library(vh_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports std::string concatenation inlined at -O2 as an
# overlapping memcpy (GCC bug 105329), a false positive.
target_compile_options(vh_warnings INTERFACE -Wall -Wextra $<$<BOOL:${WERROR}>:-Werror>
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
add_library(vh::warnings ALIAS vh_warnings)

# The sanitizers, unlike the warnings, are global: every object linked into one
# binary (GoogleTest, the header-only libraries' code compiled into ours) must be
# instrumented alike, or ASan misses overflows through them and reports false
# container-overflow errors.
if(ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
# Debian's OpenImageIO CMake config names /usr/include/opencv4, which is absent
# without OpenCV, so pkg-config is the reliable way in.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)

include(cmake/Embed.cmake)
include(cmake/Module.cmake)

# Bottom to top: a module only links modules listed before it.
add_subdirectory(base)
add_subdirectory(data)
add_subdirectory(par)
add_subdirectory(world)
add_subdirectory(parser)
add_subdirectory(motion)
add_subdirectory(attention)
add_subdirectory(planner)
add_subdirectory(io)
add_subdirectory(runtime)
add_subdirectory(app)

if(VH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
