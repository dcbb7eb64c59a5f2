# libsoftafford_testing.so (SoftAfford::testing): creates plugins by name from YAML snippets
# for plugin authors' unit tests (sdk/include/softafford/testing/plugin_loader.hpp). It wraps
# the core's plugin registry and YAML reader; their symbols stay inside the library, so a
# test links neither the core nor yaml-cpp. Installed with the SDK.
add_library(softafford_testing SHARED plugin_loader.cpp)
add_library(SoftAfford::testing ALIAS softafford_testing)
target_link_libraries(softafford_testing PUBLIC SoftAfford::sdk PRIVATE softafford_core)
# The plugins sit at the same place relative to the library in the build tree and a prefix.
file(RELATIVE_PATH plugin_dir_from_libdir "/${CMAKE_INSTALL_LIBDIR}" "/${SOFTAFFORD_PLUGIN_SUBDIR}")
target_compile_definitions(softafford_testing PRIVATE
  SOFTAFFORD_PLUGIN_DIR_FROM_LIBDIR="${plugin_dir_from_libdir}")
target_link_options(softafford_testing PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
set_target_properties(softafford_testing PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME testing
  BUILD_RPATH_USE_ORIGIN ON
  INSTALL_RPATH "$ORIGIN")
install(TARGETS softafford_testing EXPORT SoftAffordTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
