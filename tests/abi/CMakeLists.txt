add_test(NAME abi.exported_symbols
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh $<TARGET_FILE:fcg>
                 ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.txt)
add_test(NAME abi.soname
         COMMAND sh -c "readelf -d \"$1\" | grep -q 'SONAME.*\\[libfcg.so.${FCG_ABI_VERSION}\\]'" sh $<TARGET_FILE:fcg>)
