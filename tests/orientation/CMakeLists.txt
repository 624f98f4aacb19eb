# Tests of the orientation stage (ALGORITHM.md section 1): exact spanning
# test vs brute force, Proposition 1 vs the exact test, the n* paths, the
# inscribed cones vs an independent reference, the T_i spanning property,
# known sets, bad input.
add_executable(orientation_tests
  test_simplex.cpp
  test_canonical_order.cpp
  test_spanning.cpp
  test_proposition1.cpp
  test_representative.cpp
  test_search_kernels.cpp
  test_inscribed_cone.cpp
  test_independent_cones.cpp
  test_orientation.cpp)
target_include_directories(orientation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orientation_tests PRIVATE fcg_orientation GTest::gtest_main)
gtest_discover_tests(orientation_tests TEST_PREFIX "orientation." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)
