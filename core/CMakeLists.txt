# The core: plugin loader, YAML pipelines, run loop, outputs (libsoftafford_core, static)
# and the `softafford` CLI.
# The YAML loader (YAML <-> Value, `--set` overrides) on its own: the core, the tests and the
# fuzz targets link it.
set(SOFTAFFORD_YAML_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_document.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_emit.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_escapes.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_override.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/yaml_value.cpp)
add_library(softafford_yaml STATIC ${SOFTAFFORD_YAML_SOURCES})
target_include_directories(softafford_yaml PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(softafford_yaml PUBLIC SoftAfford::sdk yaml-cpp)

file(GLOB SOFTAFFORD_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(REMOVE_ITEM SOFTAFFORD_CORE_SOURCES ${SOFTAFFORD_YAML_SOURCES})
add_library(softafford_core STATIC ${SOFTAFFORD_CORE_SOURCES})
target_include_directories(softafford_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(softafford_core PUBLIC softafford_yaml SoftAfford::sdk yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(softafford_core PRIVATE
  SOFTAFFORD_PLUGIN_SUBDIR="${SOFTAFFORD_PLUGIN_SUBDIR}"
  SOFTAFFORD_PROJECT_VERSION="${PROJECT_VERSION}"
  SOFTAFFORD_GIT_COMMIT="${SOFTAFFORD_GIT_COMMIT}"
  SOFTAFFORD_DATA_SUBDIR="${CMAKE_INSTALL_DATADIR}/softafford")

# `softafford plot` runs plot_runs.py from <exe>/../share/softafford, in the build tree and
# installed.
configure_file(plot/plot_runs.py "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/softafford/plot_runs.py" COPYONLY)
install(FILES plot/plot_runs.py DESTINATION "${CMAKE_INSTALL_DATADIR}/softafford")

file(GLOB SOFTAFFORD_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(softafford ${SOFTAFFORD_CLI_SOURCES})
target_link_libraries(softafford PRIVATE softafford_core)
set_target_properties(softafford PROPERTIES
  BUILD_RPATH_USE_ORIGIN ON
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS softafford RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# SoftAfford::testing, for plugin authors' unit tests (plugins by name from YAML snippets).
add_subdirectory(testing)
