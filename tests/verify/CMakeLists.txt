# Tests of the verification layer: analytic grasps in C++, and an independent
# numpy/scipy re-derivation on random contact sets through verify_driver.
add_executable(verify_tests
  test_wrenches.cpp
  test_hull_margin.cpp
  test_origin_depth.cpp
  test_force_closure.cpp
  test_epsilon.cpp
  test_bad_input.cpp)
find_package(Threads REQUIRED)
target_link_libraries(verify_tests PRIVATE fcg_verify GTest::gtest_main Threads::Threads)
gtest_discover_tests(verify_tests TEST_PREFIX "verify." DISCOVERY_TIMEOUT 60)

add_executable(verify_driver verify_driver.cpp)
target_link_libraries(verify_driver PRIVATE fcg_verify)

add_test(NAME verify.independent_python
  COMMAND ${FCG_PYTHON} -m pytest -q -s -p no:cacheprovider
          ${CMAKE_CURRENT_SOURCE_DIR}/test_verify_independent.py)
set_tests_properties(verify.independent_python PROPERTIES
  ENVIRONMENT "FCG_VERIFY_DRIVER=$<TARGET_FILE:verify_driver>"
  TIMEOUT 600)
