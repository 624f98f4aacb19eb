# fcg-bench is not a test (it prints figures); this only checks that it runs
# and that its bookkeeping holds, so it does not rot between benchmark runs.
add_test(NAME bench.smoke COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fcg_bench.py)
set_tests_properties(bench.smoke PROPERTIES ENVIRONMENT "FCG_BENCH=$<TARGET_FILE:fcg-bench>;FCG_TOOL=$<TARGET_FILE:fcg-tool>")

# fcg-verify-bench likewise: it runs, and its figures are consistent.
add_test(NAME bench.verify_smoke COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_verify_bench.py)
set_tests_properties(bench.verify_smoke PROPERTIES ENVIRONMENT "FCG_VERIFY_BENCH=$<TARGET_FILE:fcg-verify-bench>")

# tools/first_grasp_audit.py likewise: its meshes are sound and it runs.
add_test(NAME bench.first_grasp_audit_smoke COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_first_grasp_audit.py)
set_tests_properties(bench.first_grasp_audit_smoke PROPERTIES ENVIRONMENT "FCG_TOOL=$<TARGET_FILE:fcg-tool>")
