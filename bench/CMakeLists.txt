# fcg-bench: timing of fcg_plan_grasps over a corpus of generated solids.
# Uses only the public C API (and the shape generators), as any user program
# would. Not a CTest test: it prints figures, it does not pass or fail.
add_library(fcg_bench_corpus STATIC corpus.cpp)
target_link_libraries(fcg_bench_corpus PUBLIC fcg_shapes)

add_executable(fcg-bench fcg_bench.cpp)
target_link_libraries(fcg-bench PRIVATE fcg fcg_bench_corpus)

# fcg-verify-bench: the wrench-space test per grasp, nearest-facet search
# against qhull's whole hull. Plans through the C API, times the
# verification layer directly (it is what the library calls). Prints figures.
add_executable(fcg-verify-bench verify_bench.cpp)
target_link_libraries(fcg-verify-bench PRIVATE fcg fcg_bench_corpus fcg_verify)

# fcgd-bench: round-trip latency and throughput through fcgd against the same
# request done by the C API in-process. Run it inside a network namespace
# (tools/in_netns.sh). Not a CTest test either.
add_executable(fcgd-bench fcgd_bench.cpp)
target_link_libraries(fcgd-bench PRIVATE fcg fcg_shapes fcgmsg fcgmsg_decode Threads::Threads)
