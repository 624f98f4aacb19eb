# What `cmake --install` puts under the prefix: the public headers, libfcg.so
# (SONAME libfcg.so.<abi> and its symlinks), libfcg.a (FCG_BUILD_STATIC),
# fcg-tool, fcgd and the .lcm files when they exist, pkg-config files
# (fcg.pc, fcg-static.pc) and a CMake package (find_package(fcg) gives
# fcg::fcg, and fcg::fcg_static with FCG_BUILD_STATIC).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The programs installed when their targets exist (fcgd-load is fcgd's
# mesh-loading child process).
set(FCG_PROGRAMS fcg-tool fcgd fcgd-load)
set(FCG_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fcg)
# Installed programs find the installed libfcg.so wherever the prefix is.
set(FCG_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS fcg EXPORT fcgTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
# fcg::fcg_static has an export file of its own: fcgConfig.cmake defines it
# only where its dependencies' targets exist, so that a machine without them
# has no fcg::fcg_static rather than one that fails at generate time.
if(TARGET fcg_static)
  install(TARGETS fcg_static EXPORT fcgStaticTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT fcgStaticTargets NAMESPACE fcg:: DESTINATION ${FCG_INSTALL_CMAKEDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/fcg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")

foreach(_prog ${FCG_PROGRAMS})
  if(TARGET ${_prog})
    set_target_properties(${_prog} PROPERTIES INSTALL_RPATH "${FCG_INSTALL_RPATH}")
    install(TARGETS ${_prog} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
file(GLOB _fcg_lcm_files ${PROJECT_SOURCE_DIR}/lcmtypes/*.lcm)
if(_fcg_lcm_files)
  install(FILES ${_fcg_lcm_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/fcg/lcmtypes)
endif()

# pkg-config: the prefix is found from the .pc file's own place, so an install
# moved elsewhere (or made with `cmake --install --prefix DIR`) still works.
file(RELATIVE_PATH FCG_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" FCG_PC_TO_PREFIX "${FCG_PC_TO_PREFIX}")
foreach(_pc fcg fcg-static)
  if(_pc STREQUAL "fcg-static" AND NOT TARGET fcg_static)
    continue()
  endif()
  configure_file(${CMAKE_CURRENT_LIST_DIR}/${_pc}.pc.in ${PROJECT_BINARY_DIR}/${_pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${_pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()

install(EXPORT fcgTargets NAMESPACE fcg:: DESTINATION ${FCG_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fcgConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fcgConfig.cmake INSTALL_DESTINATION ${FCG_INSTALL_CMAKEDIR})
# find_package(fcg X.Y) accepts any release of the same major version.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fcgConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fcgConfig.cmake ${PROJECT_BINARY_DIR}/fcgConfigVersion.cmake
        DESTINATION ${FCG_INSTALL_CMAKEDIR})
