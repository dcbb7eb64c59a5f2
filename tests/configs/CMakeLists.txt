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
