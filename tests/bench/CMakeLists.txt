# fcg-bench is not a test (it prints figures); this only checks that it runs
# and that its bookkeeping holds, so it does not rot between benchmark runs.
add_test(NAME bench.smoke COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fcg_bench.py)
set_tests_properties(bench.smoke PROPERTIES ENVIRONMENT "FCG_BENCH=$<TARGET_FILE:fcg-bench>;FCG_TOOL=$<TARGET_FILE:fcg-tool>")
