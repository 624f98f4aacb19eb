add_test(NAME abi.exported_symbols
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh $<TARGET_FILE:fcg>
                 ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.txt)
add_test(NAME abi.soname
         COMMAND sh -c "readelf -d \"$1\" | grep -q 'SONAME.*\\[libfcg.so.${FCG_ABI_VERSION}\\]'" sh $<TARGET_FILE:fcg>)

# Every public header alone, as C99 -pedantic -Werror and as C++.
file(GLOB _fcg_public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include/fcg ${PROJECT_SOURCE_DIR}/include/fcg/*.h)
foreach(_h ${_fcg_public_headers})
  add_test(NAME abi.header.${_h}.c99
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_header.sh c ${CMAKE_C_COMPILER} ${PROJECT_SOURCE_DIR}/include ${_h})
  add_test(NAME abi.header.${_h}.cxx
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_header.sh c++ ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/include ${_h})
endforeach()

# Sizes and offsets of every transparent struct, as C and as C++.
add_executable(struct_layout_c struct_layout.c)
target_include_directories(struct_layout_c PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_options(struct_layout_c PRIVATE -std=c99 -pedantic -Werror)
add_executable(struct_layout_cxx struct_layout.cpp)
target_include_directories(struct_layout_cxx PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_options(struct_layout_cxx PRIVATE -pedantic -Werror)
add_test(NAME abi.struct_layout
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.sh $<TARGET_FILE:struct_layout_c> $<TARGET_FILE:struct_layout_cxx>
                 ${CMAKE_CURRENT_SOURCE_DIR}/struct_layout.txt ${PROJECT_SOURCE_DIR}/include)

# The ABI against the committed abidw baseline (regenerate: docs/ABI.md), and
# the exit-code policy of that check on tiny libraries with known changes.
add_test(NAME abi.abidiff
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_abidiff.sh $<TARGET_FILE:fcg>
                 ${CMAKE_CURRENT_SOURCE_DIR}/libfcg.abi.xml ${PROJECT_SOURCE_DIR}/include/fcg)
add_test(NAME abi.abidiff_policy
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abidiff_policy_test.sh ${CMAKE_C_COMPILER}
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_abidiff.sh)
