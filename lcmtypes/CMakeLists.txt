# LCM message types of package fcgmsg, generated at build time with lcm-gen:
# C bindings (library fcgmsg, for fcgd and the C clients) and Python bindings
# (for the tests, in ${FCGMSG_PYTHON_DIR}). Generated code is never committed.
find_program(LCM_GEN lcm-gen REQUIRED)
set(_types contact_t grasp_t grasp_request_t grasp_response_t daemon_status_t)
set(_lcm_files "")
set(_c_files "")
set(_py_files "")
set(_c_dir ${CMAKE_CURRENT_BINARY_DIR}/c)
set(FCGMSG_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/python CACHE INTERNAL "Generated Python fcgmsg package's parent")
foreach(t ${_types})
  list(APPEND _lcm_files ${CMAKE_CURRENT_SOURCE_DIR}/${t}.lcm)
  list(APPEND _c_files ${_c_dir}/fcgmsg_${t}.c ${_c_dir}/fcgmsg_${t}.h)
  list(APPEND _py_files ${FCGMSG_PYTHON_DIR}/fcgmsg/${t}.py)
endforeach()
add_custom_command(
  OUTPUT ${_c_files} ${_py_files} ${FCGMSG_PYTHON_DIR}/fcgmsg/__init__.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_c_dir} ${FCGMSG_PYTHON_DIR}
  COMMAND ${LCM_GEN} -c --c-cpath ${_c_dir} --c-hpath ${_c_dir} ${_lcm_files}
  COMMAND ${LCM_GEN} -p --ppath ${FCGMSG_PYTHON_DIR} ${_lcm_files}
  DEPENDS ${_lcm_files}
  COMMENT "lcm-gen: fcgmsg C and Python bindings")
add_custom_target(fcgmsg_python ALL DEPENDS ${_py_files})

set(_c_sources ${_c_files})
list(FILTER _c_sources INCLUDE REGEX "\\.c$")
add_library(fcgmsg STATIC ${_c_sources})
target_include_directories(fcgmsg PUBLIC ${_c_dir})
target_link_libraries(fcgmsg PUBLIC PkgConfig::LCM)
set_target_properties(fcgmsg PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(fcgmsg PRIVATE -w)  # generated code: not ours to warn about

# Hand-written, not generated: LCM's wire format read with every length
# checked (decode/lcm_wire_reader.h, also behind fcgd's request decoder) and a
# decoder of grasp_response_t for our clients (fcg-tool request, fcgd-bench,
# the daemon tests) in place of lcm-gen's, which trusts lengths.
add_library(fcgmsg_decode STATIC decode/grasp_response_decode.cpp)
target_include_directories(fcgmsg_decode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/decode)
target_link_libraries(fcgmsg_decode PUBLIC fcgmsg)
