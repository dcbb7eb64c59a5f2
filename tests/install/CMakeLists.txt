# The installed SDK is enough to build and run an out-of-tree plugin (examples/custom_feature).
add_test(NAME install.out_of_tree_example
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_example.sh"
                 "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
# An installed sanitizer build cannot host a plain example build; plain builds run this.
set_tests_properties(install.out_of_tree_example PROPERTIES LABELS no_sanitizer TIMEOUT 600)
