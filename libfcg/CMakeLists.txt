# The C++ core is built as one static PIC library per layer (fcg_<part>), each
# with hidden symbols and its own dependencies, so a layer and its unit tests
# build without the rest. fcg_core gathers them; libfcg.so wraps fcg_core in
# the C API (capi/).
set(FCG_CORE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(fcg_part name)
  cmake_parse_arguments(P "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fcg_${name} STATIC ${P_SOURCES})
  set_target_properties(fcg_${name} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(fcg_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include ${FCG_CORE_DIR})
  target_link_libraries(fcg_${name} PUBLIC Eigen3::Eigen ${P_DEPS} PRIVATE ${P_PRIVATE_DEPS})
endfunction()

add_library(fcg_core INTERFACE)
# Layers, lowest first. Each folder's CMakeLists.txt calls fcg_part().
set(FCG_PARTS common geometry mesh polyhedron orientation verify pipeline)
foreach(part ${FCG_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
    target_link_libraries(fcg_core INTERFACE fcg_${part})
  endif()
endforeach()

# libfcg.so: the C ABI. Only fcg_* symbols leave it (libfcg.map).
set(FCG_CAPI_SOURCES
  capi/capi_common.cpp
  capi/status.cpp
  capi/version.cpp
  capi/object.cpp
  capi/score.cpp
  capi/grasp.cpp)
add_library(fcg SHARED ${FCG_CAPI_SOURCES})
target_link_libraries(fcg PRIVATE fcg_core)
target_include_directories(fcg PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
set_target_properties(fcg PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  SOVERSION ${FCG_ABI_VERSION}
  VERSION ${FCG_ABI_VERSION}.0.0
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libfcg.map)
target_link_options(fcg PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libfcg.map
  -Wl,--no-undefined)

# libfcg.a (FCG_BUILD_STATIC): the same C API and the whole core in one
# archive, so a static consumer needs only the third-party libraries (listed
# in fcg-static.pc and on fcg::fcg_static). It reuses the layers' objects.
if(FCG_BUILD_STATIC)
  set(_fcg_core_objects)
  foreach(part ${FCG_PARTS})
    if(TARGET fcg_${part})
      list(APPEND _fcg_core_objects $<TARGET_OBJECTS:fcg_${part}>)
    endif()
  endforeach()
  add_library(fcg_static STATIC ${FCG_CAPI_SOURCES} ${_fcg_core_objects})
  target_include_directories(fcg_static
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${FCG_CORE_DIR} $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(fcg_static PUBLIC FCG_STATIC)
  # stdc++: a C program links libfcg.a with the C linker, which does not add it.
  target_link_libraries(fcg_static INTERFACE assimp::assimp Qhull::qhull_r Threads::Threads stdc++ m)
  set_target_properties(fcg_static PROPERTIES
    OUTPUT_NAME fcg
    EXPORT_NAME fcg_static
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endif()
