# fcgd, the LCM grasp service, and fcgd-load, its mesh-loading child process.
# Both use only libfcg's public C API (the shared fcg target).
add_library(fcgd_core STATIC config.cpp request.cpp response.cpp plan_job.cpp mesh_loader.cpp mesh_cache.cpp
            worker_pool.cpp service.cpp)
target_include_directories(fcgd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcgd_core PUBLIC fcg fcgmsg fcgmsg_decode PkgConfig::LCM Threads::Threads)

add_executable(fcgd main.cpp)
target_link_libraries(fcgd PRIVATE fcgd_core)

add_executable(fcgd-load loader_main.cpp)
target_link_libraries(fcgd-load PRIVATE fcg)
add_dependencies(fcgd fcgd-load)
