# Every pipeline under configs/ validates, and runs 20 steps without a configuration error
# or a runtime fault (exit status 0 or 1). Full runs of the paper's pipelines, with their
# accuracy asserted, live with the plugins' tests.
file(GLOB_RECURSE pipeline_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/configs/*.yaml")
foreach(file ${pipeline_files})
  file(RELATIVE_PATH name "${PROJECT_SOURCE_DIR}/configs" "${file}")
  string(REPLACE "/" "." name "${name}")
  add_test(NAME configs.validate.${name} COMMAND softafford validate "${file}")
  add_test(NAME configs.smoke.${name}
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/smoke_run.sh" $<TARGET_FILE:softafford> "${file}")
  set_tests_properties(configs.smoke.${name} PROPERTIES TIMEOUT 300)
endforeach()

# `softafford check-model` on every pipeline with a model, as configured, with its figures
# asserted: tests/runtime/check_model_cli_test.cpp (CheckModelCli.*).

# Every `softafford ...` command of README.md runs and succeeds (a wrong example fails).
add_test(NAME readme.examples
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(readme.examples PROPERTIES TIMEOUT 600)

# PD vs FEM on the shipped liver through `check-model --against fem` (paper Fig. 6a).
add_test(NAME configs.against_fem.liver
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/against_fem.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/liver/liver_retraction_jt.yaml" 5e-3)
set_tests_properties(configs.against_fem.liver PROPERTIES TIMEOUT 600)

# The liver retraction reaches its target: control point within 0.5 mm per coordinate
# (stop criterion), so its RMSE is below 0.87 mm; measured 0.08 mm in 147 steps.
add_test(NAME configs.run.liver_retraction
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/full_run.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/liver/liver_retraction_jt.yaml" 8.7e-4)
set_tests_properties(configs.run.liver_retraction PROPERTIES TIMEOUT 600)

# VTK frames of a simulated run: frame 0 (before any action) and one per step.
add_test(NAME configs.frames.pretension
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/frames_run.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml")

# pd: a preconditioner for the local/global step (which has no linear solve to precondition)
# is an error at its location.
add_test(NAME configs.error.pd_step_preconditioner_needs_newton
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect_config_error.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml"
                 "--set #1:1:27: error: model.step.preconditioner (pd): preconditioner applies to solver: newton only"
                 --set model.step.preconditioner=hessian)

# `validate` (and `run`) check the stop criteria against the feature components: three
# bounds for the pre-tension's three components pass, two do not.
add_test(NAME configs.error.stop_bounds_per_feature_component
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect_config_error.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml"
                 "error: stop.feature_error_below (pipeline): expected 1 or 3 bounds (one per feature component), got 2"
                 --set "stop.feature_error_below=[1.0e-4, 1.0e-4]")

# The README's override with a mistaken key gets a suggestion (keys of list elements too).
add_test(NAME configs.error.override_in_a_list_element_suggests_the_key
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect_config_error.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml"
                 "features[0].factor (distance): unknown key 'factor'; did you mean 'target_factor'?"
                 --set "features[0].factor=1.05")
