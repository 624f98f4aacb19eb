if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fcg-tool/CMakeLists.txt)
  add_subdirectory(fcg-tool)
endif()
