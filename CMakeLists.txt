cmake_minimum_required(VERSION 3.25)
project(libfcg VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Four-finger force-closure grasps of polyhedral objects")

# ABI version (the SONAME number) moves independently of the release number;
# keep it equal to FCG_ABI_VERSION in include/fcg/version.h.
set(FCG_ABI_VERSION 1)

# The header's version must be the project's: one number, stated twice.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/include/fcg/version.h _fcg_version_h)
string(REGEX MATCH "FCG_VERSION_STRING \"([0-9.]+)\"" _ ${_fcg_version_h})
if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "include/fcg/version.h says ${CMAKE_MATCH_1}, CMakeLists.txt says ${PROJECT_VERSION}")
endif()
string(REGEX MATCH "FCG_ABI_VERSION ([0-9]+)" _ ${_fcg_version_h})
if(NOT CMAKE_MATCH_1 STREQUAL FCG_ABI_VERSION)
  message(FATAL_ERROR "include/fcg/version.h has ABI ${CMAKE_MATCH_1}, CMakeLists.txt has ${FCG_ABI_VERSION}")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FCG_BUILD_TESTS "Build the test suite" ON)
option(FCG_BUILD_STATIC "Also build and install libfcg.a (fcg-static.pc, fcg::fcg_static)" ON)
set(FCG_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

add_compile_options(-Wall -Wextra)
if(FCG_SANITIZE)
  add_compile_options(-fsanitize=${FCG_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FCG_SANITIZE})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(Qhull REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)

add_subdirectory(libfcg)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(lcmtypes)
add_subdirectory(daemon)

if(FCG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install rules last, so that every program defined above (fcg-tool, fcgd) is seen.
include(cmake/FcgInstall.cmake)
