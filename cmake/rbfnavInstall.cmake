# `cmake --install BUILD [--prefix P]`: the public headers, the four static
# libraries (kernels, engine, experiments, figures), and the package files, so another project can
#   find_package(rbfnav REQUIRED)
#   target_link_libraries(app PRIVATE rbfnav::engine)  # or rbfnav::experiments, rbfnav::figures
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(rbfnav_kernels PROPERTIES EXPORT_NAME kernels)
set_target_properties(rbfnav_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(rbfnav_experiments PROPERTIES EXPORT_NAME experiments)
set_target_properties(rbfnav_figures PROPERTIES EXPORT_NAME figures)
set_target_properties(rbfnav_warnings PROPERTIES EXPORT_NAME warnings)
target_include_directories(rbfnav_kernels PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rbfnav_engine PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS rbfnav_kernels rbfnav_engine rbfnav_experiments rbfnav_figures rbfnav_warnings
        EXPORT rbfnavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/kernels/include/rbfnav ${PROJECT_SOURCE_DIR}/engine/include/rbfnav
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/rbfnav)
install(EXPORT rbfnavTargets NAMESPACE rbfnav:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rbfnavConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rbfnavConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rbfnavConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rbfnavConfig.cmake ${PROJECT_BINARY_DIR}/rbfnavConfigVersion.cmake
        DESTINATION ${config_dir})
if(RBFNAV_BUILD_APPS)
  install(TARGETS rbfnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
