# Many threads planning on many objects at once must give the single-threaded
# answers. Run as is in every build (release and ASan/UBSan), and under
# ThreadSanitizer by threads.tsan, which builds its own TSan libfcg: it is
# registered only in the build without sanitizers, since its TSan build does
# not depend on the outer one (running it again in build-asan would only
# repeat the same ~3 minute build).
add_executable(concurrent_plan concurrent_plan.cpp)
target_link_libraries(concurrent_plan PRIVATE fcg fcg_shapes Threads::Threads)
add_test(NAME threads.concurrent_plan COMMAND concurrent_plan 8 1)
set_tests_properties(threads.concurrent_plan PROPERTIES TIMEOUT 600)
if(NOT FCG_SANITIZE)
  add_test(NAME threads.tsan
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tsan.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tsan
                   ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} 6 1)
  set_tests_properties(threads.tsan PROPERTIES TIMEOUT 1800)
endif()
