add_executable(test_geometry
  test_polytope.cpp
  test_prism.cpp
  test_projection.cpp
  test_hull.cpp
  test_hull_measure.cpp
  test_index_loop.cpp
  test_fuzz.cpp
  test_bad_input.cpp)
target_link_libraries(test_geometry PRIVATE fcg_geometry Qhull::qhull_r GTest::gtest_main)
gtest_discover_tests(test_geometry TEST_PREFIX "geometry." DISCOVERY_TIMEOUT 60)
