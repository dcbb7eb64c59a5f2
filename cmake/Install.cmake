# Installs a CMake package so plugins can be built out of tree:
#   find_package(SoftAfford 0.1 REQUIRED)
#   softafford_add_plugin(my_feature SOURCES my_feature.cpp)
include(CMakePackageConfigHelpers)
set(SOFTAFFORD_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/SoftAfford")
install(EXPORT SoftAffordTargets NAMESPACE SoftAfford:: DESTINATION "${SOFTAFFORD_CMAKE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/SoftAffordConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/SoftAffordConfig.cmake" INSTALL_DESTINATION "${SOFTAFFORD_CMAKE_DIR}"
  PATH_VARS SOFTAFFORD_PLUGIN_SUBDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/SoftAffordConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/SoftAffordConfig.cmake"
              "${PROJECT_BINARY_DIR}/SoftAffordConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/SoftAffordPlugin.cmake"
        DESTINATION "${SOFTAFFORD_CMAKE_DIR}")
