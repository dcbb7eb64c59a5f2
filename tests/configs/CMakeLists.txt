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

# Pipelines with a model: `softafford check-model` passes (J vs FD <= 1e-5, VJP <= 1e-8) and
# check.json carries the documented keys.
foreach(file ${pipeline_files})
  file(STRINGS "${file}" model_line REGEX "^model:")
  if(model_line)
    file(RELATIVE_PATH name "${PROJECT_SOURCE_DIR}/configs" "${file}")
    string(REPLACE "/" "." name "${name}")
    add_test(NAME configs.check_model.${name}
             COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_model.sh" $<TARGET_FILE:softafford> "${file}")
    set_tests_properties(configs.check_model.${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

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
