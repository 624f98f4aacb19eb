find_package(GTest REQUIRED)
include(GoogleTest)

# Python tests run in the project's virtual environment (tools/setup.sh).
set(FCG_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "Python with pytest, numpy, scipy")

# One folder per layer; each adds its own tests.
foreach(part unit geometry mesh polyhedron orientation verify pipeline c_api abi tool bench daemon python install ffi threads)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
