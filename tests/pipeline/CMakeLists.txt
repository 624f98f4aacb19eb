# Tests of the grasp pipeline (ALGORITHM.md sections 2-5) on known solids.
add_executable(pipeline_tests test_options.cpp test_known_solids.cpp test_corpus.cpp test_verify_batch.cpp
  test_invariance.cpp test_symmetry.cpp test_candidate_bound.cpp test_spread_order.cpp test_search_order.cpp test_shrunk_faces.cpp
  test_regulus.cpp)
target_include_directories(pipeline_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipeline_tests PRIVATE fcg_pipeline fcg_shapes GTest::gtest_main)
gtest_discover_tests(pipeline_tests TEST_PREFIX "pipeline." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900)
