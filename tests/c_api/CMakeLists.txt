add_library(fcg_test_support STATIC test_support.cpp)
target_link_libraries(fcg_test_support PUBLIC fcg fcg_shapes Eigen3::Eigen GTest::gtest)

add_executable(c_api_tests known_shapes_test.cpp validation_test.cpp api_contract_test.cpp score_test.cpp plan_test.cpp mesh_export_test.cpp
                           progress_test.cpp locale_test.cpp ply_data_test.cpp file_frames_test.cpp)
target_link_libraries(c_api_tests PRIVATE fcg_test_support GTest::gtest_main)
gtest_discover_tests(c_api_tests TEST_PREFIX "c_api." DISCOVERY_TIMEOUT 60)

# The public headers as a C99 user sees them: -pedantic -Werror, only <fcg/fcg.h>.
add_executable(c99_consumer c99_consumer.c)
target_link_libraries(c99_consumer PRIVATE fcg m)
set_target_properties(c99_consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c99_consumer PRIVATE -std=c99 -pedantic -Werror -Wall -Wextra)
add_test(NAME c_api.c99_consumer COMMAND c99_consumer)

# Error text when memory runs out: its own program, since it replaces the
# global operator new and delete.
add_executable(c_api_oom_tests oom_test.cpp)
target_link_libraries(c_api_oom_tests PRIVATE fcg_test_support GTest::gtest_main)
gtest_discover_tests(c_api_oom_tests TEST_PREFIX "c_api." DISCOVERY_TIMEOUT 60)
