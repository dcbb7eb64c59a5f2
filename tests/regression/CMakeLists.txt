# Regression corpus of hostile inputs (issue 16 and what fuzzing found): each case runs the
# CLI with a timeout and asserts its exit status, a message, and that every error line is
# located (FILE:LINE:COL or --set #N:1:COL); see expect.sh. Inputs are in cases/ or are
# generated below into the build folder (too large to check in).
set(cases "${CMAKE_CURRENT_SOURCE_DIR}/cases")
set(generated "${CMAKE_CURRENT_BINARY_DIR}/cases")
set(expect "${CMAKE_CURRENT_SOURCE_DIR}/expect.sh")
set(pretension "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml")
set(liver "${PROJECT_SOURCE_DIR}/configs/liver/liver_retraction_jt.yaml")
file(MAKE_DIRECTORY "${generated}")

# regression_case(NAME STATUS EXPECTED COMMAND ARGS...): COMMAND is a CLI subcommand.
function(regression_case name status expected)
  add_test(NAME regression.${name}
           COMMAND "${expect}" ${status} "${expected}" $<TARGET_FILE:softafford> ${ARGN})
  set_tests_properties(regression.${name} PROPERTIES TIMEOUT 60)
endfunction()

# yaml-cpp 0.7 returned endless empty documents for a stray ',': validate, run and
# check-model hung (jbeder/yaml-cpp#1040).
set(comma "unexpected ',' (a comma separates items only inside [ ] or { })")
regression_case(comma_only.validate 2 "comma_only.yaml:1:1: error: ${comma}"
                validate "${cases}/comma_only.yaml")
foreach(command run check-model)
  regression_case(comma_only.${command} 2 "comma_only.yaml:1:1: error: ${comma}"
                  ${command} "${cases}/comma_only.yaml" --out @OUT@)
endforeach()
regression_case(seq_then_comma 2 "seq_then_comma.yaml:2:1: error: ${comma}"
                validate "${cases}/seq_then_comma.yaml")
regression_case(second_document_comma 2
                "second_document_comma.yaml:2:1: error: a second YAML document starts here"
                validate "${cases}/second_document_comma.yaml")
regression_case(set_comma 2 "--set #1:1:6: error: cannot parse the value of --set 'name=,': ${comma}"
                validate "${pretension}" --set "name=,")

# Nesting deeper than yaml-cpp's own limit (500, "bad file"): a located limit instead.
string(REPEAT "[" 600 open)
string(REPEAT "]" 600 close)
file(WRITE "${generated}/deep_nesting.yaml" "name: deep\nseed: ${open}${close}\n")
regression_case(deep_nesting 2
                "deep_nesting.yaml:2:106: error: lists and maps are nested more than 100 levels"
                validate "${generated}/deep_nesting.yaml")

# A 100,000-digit integer is not echoed whole (expect.sh also caps every line at 8 KB).
string(REPEAT "7" 100000 digits)
file(WRITE "${generated}/huge_integer.yaml" "name: huge\nseed: ${digits}\n")
regression_case(huge_integer 2
                "huge_integer.yaml:2:7: error: integer 7777777777777777777777777777777777777777... (100000 bytes) does not fit in 64 bits"
                validate "${generated}/huge_integer.yaml")

# One message for an alias without a complete anchored value, whichever parser notices.
regression_case(undefined_alias 2
                "undefined_alias.yaml:1:7: error: undefined alias '*missing' (an alias must follow"
                validate "${cases}/undefined_alias.yaml")
regression_case(alias_inside_itself 2
                "alias_inside_itself.yaml:2:19: error: undefined alias '*nodes' (an alias must follow"
                validate "${cases}/alias_inside_itself.yaml")

# Reals are finite unless a key says otherwise.
regression_case(infinite_youngs_modulus 2
                "--set #1:1:28: error: world.model.youngs_modulus (pd): expected a finite real number (Pa), got .inf"
                validate "${pretension}" --set world.model.youngs_modulus=.inf)
regression_case(infinite_offset 2
                "--set #1:1:22: error: features[0].offsets[0] (multi_point): expected a finite number (m), got .inf"
                validate "${liver}" --set "features[0].offsets=[.inf, 0.06, 0.01]")

# Stop bounds: the count is worded for a feature of one component and of several (checked
# when the run is built).
regression_case(stop_bounds_one_component 2
                "--set #2:1:26: error: stop.feature_error_below (pipeline): expected 1 bound (the feature has 1 component), got 2"
                run "${pretension}" --out @OUT@ --set features[0].line_deviation=false
                --set "stop.feature_error_below=[1.0e-4, 1.0e-4]" --set max_steps=1)
regression_case(stop_bounds_three_components 2
                "--set #1:1:26: error: stop.feature_error_below (pipeline): expected 1 bound (for every component) or 3 (one per feature component), got 2"
                run "${pretension}" --out @OUT@ --set "stop.feature_error_below=[1.0e-4, 1.0e-4]"
                --set max_steps=1)

# A Gmsh file with CR-only (old Mac) or CRLF line ends reads like the LF original.
file(READ "${PROJECT_SOURCE_DIR}/configs/meshes/liver.msh" liver_mesh)
string(REPLACE "\n" "\r" liver_cr "${liver_mesh}")
file(WRITE "${generated}/liver_cr.msh" "${liver_cr}")
string(REPLACE "\n" "\r\n" liver_crlf "${liver_mesh}")
file(WRITE "${generated}/liver_crlf.msh" "${liver_crlf}")
foreach(ending cr crlf)
  regression_case(gmsh_line_ends_${ending} 0 "" validate "${liver}"
                  --set "model.mesh.file=${generated}/liver_${ending}.msh"
                  --set "world.model.mesh.file=${generated}/liver_${ending}.msh")
endforeach()

# YAML 1.1 merge keys: the shipped pretension pipeline written with an anchor validates, and a
# bad merged value is reported where it was written (in the anchored map).
regression_case(merge_keys 0 "" validate "${cases}/merge_keys.yaml")
regression_case(merge_keys_located 2
                "merge_keys_bad.yaml:17:18: error: world.model.poisson_ratio (pd): expected"
                validate "${cases}/merge_keys_bad.yaml")

# Validation is linear in the number of keys of a map: 100,000 unknown keys, each located.
add_test(NAME regression.many_keys
         COMMAND "${cases}/many_keys.sh" $<TARGET_FILE:softafford> 100000)
set_tests_properties(regression.many_keys PROPERTIES TIMEOUT 120)

# check-model on a pipeline with neither a `model:` nor a world's `model:` (the test world has
# none): a located configuration error, not a crash.
regression_case(check_model_without_any_model 2
                "check-model needs a `model:` section, or a `world:` with a `model:`"
                check-model "${PROJECT_SOURCE_DIR}/tests/runtime/configs/toy_model_free.yaml"
                --plugin-path "${CMAKE_BINARY_DIR}/test-plugins" --out @OUT@)
