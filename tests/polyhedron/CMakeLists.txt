# Tests of the face layer: the convex split of faces with holes or reflex
# corners (polyhedron/polygon2d.h), the merging of float triangles, and welding.
add_executable(polyhedron_tests test_convex_decomposition.cpp test_edge_uses.cpp test_face_boundary.cpp test_face_merge.cpp
  test_surface_repair.cpp
  test_weld.cpp)
target_link_libraries(polyhedron_tests PRIVATE fcg_polyhedron fcg_shapes GTest::gtest_main)
gtest_discover_tests(polyhedron_tests TEST_PREFIX "polyhedron." DISCOVERY_TIMEOUT 60)
