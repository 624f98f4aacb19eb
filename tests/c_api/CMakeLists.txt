add_library(fcg_test_support STATIC test_support.cpp)
target_link_libraries(fcg_test_support PUBLIC fcg fcg_shapes Eigen3::Eigen GTest::gtest)

add_executable(c_api_tests known_shapes_test.cpp validation_test.cpp)
target_link_libraries(c_api_tests PRIVATE fcg_test_support GTest::gtest_main)
gtest_discover_tests(c_api_tests TEST_PREFIX "c_api." DISCOVERY_TIMEOUT 60)
