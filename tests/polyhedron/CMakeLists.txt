# Tests of the face layer: the convex split of faces with holes or reflex
# corners (polyhedron/reflex_chords.h).
add_executable(polyhedron_tests test_reflex_chords.cpp)
target_link_libraries(polyhedron_tests PRIVATE fcg_polyhedron GTest::gtest_main)
gtest_discover_tests(polyhedron_tests TEST_PREFIX "polyhedron." DISCOVERY_TIMEOUT 60)
