# softafford_add_plugin(NAME SOURCES src... [LIBRARIES libs...] [OUTPUT_DIRECTORY dir] [NO_INSTALL])
#
# Builds one plugin shared library `softafford_<NAME>.so` (no "lib" prefix) linked to the
# SDK, with hidden visibility (only the entry point `softafford_plugin_v1` is exported),
# -Bsymbolic-functions and an $ORIGIN rpath. Used in this tree and, installed, by plugins
# built out of tree (find_package(SoftAfford)).
function(softafford_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "softafford_add_plugin(${name}): SOURCES is required")
  endif()
  set(target softafford_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE SoftAfford::sdk ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "softafford_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    BUILD_RPATH_USE_ORIGIN ON
    INSTALL_RPATH "$ORIGIN:$ORIGIN/../..")
  # Only the entry point is exported: hide what static implementation libraries bring in.
  target_link_options(${target} PRIVATE -Wl,-Bsymbolic-functions -Wl,--no-undefined
                      -Wl,--exclude-libs,ALL)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED SOFTAFFORD_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${SOFTAFFORD_PLUGIN_OUTPUT_DIR}")
  endif()
  if(NOT ARG_NO_INSTALL AND DEFINED SOFTAFFORD_PLUGIN_SUBDIR AND PROJECT_NAME STREQUAL "SoftAfford")
    install(TARGETS ${target} LIBRARY DESTINATION "${SOFTAFFORD_PLUGIN_SUBDIR}")
  endif()
endfunction()
