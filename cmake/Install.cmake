# Installs the engine library, its public headers and an exported CMake package,
# so that other programs embed regolith with find_package(regolith).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Programs that embed regolith must see Eigen's objects laid out as it does (cmake/Arch.cmake).
foreach(target regolith_engine regolith_kernels regolith_preprocessing)
  set_property(TARGET ${target} APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS ${REGOLITH_EIGEN_ABI})
endforeach()
install(TARGETS regolith_engine regolith_kernels regolith_atomic_file regolith_preprocessing
        EXPORT regolithTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS regolith RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY engine kernels preprocessing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/regolith
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT regolithTargets NAMESPACE regolith::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/regolith)
configure_package_config_file(cmake/regolithConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/regolithConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/regolith)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/regolithConfigVersion.cmake
        COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/regolithConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/regolithConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/regolith)
