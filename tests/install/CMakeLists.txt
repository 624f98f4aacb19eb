# Install into a temporary prefix and build users' programs against it. Runs
# in the sanitizer builds too: the consumers are then built with the same
# -fsanitize flags, since an instrumented libfcg needs an instrumented program.
set(_san "")
if(FCG_SANITIZE)
  set(_san "-fsanitize=${FCG_SANITIZE} -fno-omit-frame-pointer")
endif()
set(_static 0)
if(TARGET fcg_static)
  set(_static 1)
endif()
# The programs cmake/FcgInstall.cmake installs, those that exist in this build.
set(_programs "")
foreach(_prog fcg-tool fcgd fcgd-load)
  if(TARGET ${_prog})
    list(APPEND _programs ${_prog})
  endif()
endforeach()
string(REPLACE ";" "," _programs "${_programs}")
add_test(NAME install.consumers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumers.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_C_COMPILER} ${CMAKE_GENERATOR} ${FCG_ABI_VERSION} ${PROJECT_VERSION} "${_san}" ${_static} ${_programs})
set_tests_properties(install.consumers PROPERTIES TIMEOUT 600)
