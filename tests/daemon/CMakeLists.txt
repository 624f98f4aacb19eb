# fcgd tests: the Service in-process on memq:// (gtest), and the daemon as a
# process inside a network namespace the test creates (pytest, lcm from PyPI).
add_executable(fcgd_memq_tests service_test.cpp memq_harness.cpp request_decode_test.cpp)
target_link_libraries(fcgd_memq_tests PRIVATE fcgd_core fcg_test_support GTest::gtest_main)
target_include_directories(fcgd_memq_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/c_api)
target_compile_definitions(fcgd_memq_tests PRIVATE FCGD_LOADER="$<TARGET_FILE:fcgd-load>")
add_dependencies(fcgd_memq_tests fcgd-load)
gtest_discover_tests(fcgd_memq_tests TEST_PREFIX "daemon." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The clients' bounds-checked decoder of grasp_response_t (lcmtypes/decode),
# on its own: no daemon, no LCM traffic.
add_executable(fcgmsg_decode_tests response_decode_test.cpp)
target_link_libraries(fcgmsg_decode_tests PRIVATE fcgmsg_decode GTest::gtest_main)
gtest_discover_tests(fcgmsg_decode_tests TEST_PREFIX "daemon." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The daemon as a process: every LCM packet stays inside the namespace that
# in_netns.sh makes for this test.
add_test(NAME daemon.lcm_cross_process
         COMMAND sh ${PROJECT_SOURCE_DIR}/tools/in_netns.sh
                 ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fcgd_lcm.py)
set_tests_properties(daemon.lcm_cross_process PROPERTIES
  ENVIRONMENT "FCGD=$<TARGET_FILE:fcgd>;FCGMSG_PYTHON=${FCGMSG_PYTHON_DIR}"
  TIMEOUT 900)
add_test(NAME daemon.clients
         COMMAND sh ${PROJECT_SOURCE_DIR}/tools/in_netns.sh
                 ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_clients.py)
set_tests_properties(daemon.clients PROPERTIES
  ENVIRONMENT "FCGD=$<TARGET_FILE:fcgd>;FCG_TOOL=$<TARGET_FILE:fcg-tool>;FCG_EXAMPLE_CLIENT=$<TARGET_FILE:fcg-example-grasp-client>;FCGMSG_PYTHON=${FCGMSG_PYTHON_DIR}"
  TIMEOUT 600)
