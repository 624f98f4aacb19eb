# FFI bindings against an installed libfcg (with_install.sh installs into a
# temporary prefix): Python ctypes and Rust. Both print the same text as the C
# reference (reference_dump.c) and must match it exactly.
add_executable(reference_dump reference_dump.c)
target_link_libraries(reference_dump PRIVATE fcg)

# Sanitizer builds: the instrumented libfcg.so is loaded into uninstrumented
# programs (python, the Rust binary), so the sanitizer runtimes are preloaded
# (FCG_FFI_PRELOAD, into those programs only, not into cmake or cargo);
# python's own allocations at exit are not libfcg's, so leak checking is off
# for the Python test only. Errors inside libfcg are still caught.
set(_preload "")
foreach(_san_rt address:asan undefined:ubsan)
  string(REPLACE ":" ";" _san_rt ${_san_rt})
  list(GET _san_rt 0 _san)
  list(GET _san_rt 1 _rt)
  if(FCG_SANITIZE MATCHES ${_san})
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=lib${_rt}.so
                    OUTPUT_VARIABLE _p OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _preload ${_p})
  endif()
endforeach()
string(REPLACE ";" ":" _preload "${_preload}")

add_test(NAME ffi.python_ctypes
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_install.sh ${PROJECT_BINARY_DIR}
                 sh -c "LD_PRELOAD=\"\$FCG_FFI_PRELOAD\" exec \"\$0\" \"\$@\""
                 ${FCG_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_ctypes.py)
set(_py_env "FCG_REFERENCE_DUMP=$<TARGET_FILE:reference_dump>" "FCG_ABI_VERSION=${FCG_ABI_VERSION}"
            "FCG_VERSION=${PROJECT_VERSION}" "FCG_STRUCT_LAYOUT=${PROJECT_SOURCE_DIR}/tests/abi/struct_layout.txt"
            "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}" "FCG_FFI_PRELOAD=${_preload}")
if(_preload)
  list(APPEND _py_env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
set_tests_properties(ffi.python_ctypes PROPERTIES ENVIRONMENT "${_py_env}")

# Rust: cargo from the PATH or rustup's default place. A machine without it
# fails this test (it is not skipped): the suite promises a second FFI.
find_program(FCG_CARGO cargo HINTS $ENV{HOME}/.cargo/bin /root/.cargo/bin)
if(FCG_CARGO)
  add_test(NAME ffi.rust
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_install.sh ${PROJECT_BINARY_DIR}
                   sh ${CMAKE_CURRENT_SOURCE_DIR}/rust_ffi.sh ${FCG_CARGO} ${CMAKE_CURRENT_BINARY_DIR}/rust-target
                   $<TARGET_FILE:reference_dump> ${PROJECT_SOURCE_DIR}/tests/abi/struct_layout.txt ${FCG_PYTHON})
  # rustup's cargo proxy finds its toolchain from HOME; keep PATH for rustc.
  get_filename_component(_cargo_dir ${FCG_CARGO} DIRECTORY)
  set_tests_properties(ffi.rust PROPERTIES ENVIRONMENT "PATH=${_cargo_dir}:$ENV{PATH};FCG_FFI_PRELOAD=${_preload}")
else()
  add_test(NAME ffi.rust COMMAND sh -c "echo 'ffi.rust: cargo not found (install Rust: rustup, or the cargo package)' >&2; exit 1")
endif()
