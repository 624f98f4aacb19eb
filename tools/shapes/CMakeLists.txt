# Known solids and mesh writers: fcg-tool's built-in example and the tests' corpus.
add_library(fcg_shapes STATIC shapes.cpp)
target_include_directories(fcg_shapes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
