# fcg-tool tests and the assimp-testmodels robustness walk, in Python (pytest).
set(_env "FCG_TOOL=$<TARGET_FILE:fcg-tool>")
add_test(NAME tool.cli COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fcg_tool.py)
add_test(NAME tool.grasp COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fcg_tool_grasp.py)
add_test(NAME tool.interrupt COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fcg_tool_interrupt.py)
add_test(NAME tool.svg COMMAND ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fcg_tool_svg.py)
add_test(NAME tool.assimp_corpus COMMAND ${FCG_PYTHON} -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_assimp_corpus.py)
set_tests_properties(tool.cli tool.grasp tool.interrupt tool.svg tool.assimp_corpus PROPERTIES ENVIRONMENT "${_env}")
set_tests_properties(tool.assimp_corpus PROPERTIES TIMEOUT 3000)
