# Fuzz targets of the input parsers: the pipeline YAML loader, the `--set` parser and the Gmsh
# reader. With the normal compiler each builds as a corpus-replay test (corpus/TARGET, checked
# in: seeds and every input a fuzzing run found and that was fixed). With clang and
# -DSOFTAFFORD_FUZZ=ON they build as libFuzzer binaries instead (scripts/fuzz runs them).
set(fuzz_targets yaml_loader set_override gmsh_reader)
foreach(target ${fuzz_targets})
  if(SOFTAFFORD_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE softafford_yaml)
  else()
    add_executable(fuzz_${target}_replay fuzz_${target}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${target}_replay PRIVATE softafford_yaml)
    add_test(NAME fuzz.replay.${target}
             COMMAND fuzz_${target}_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
    set_tests_properties(fuzz.replay.${target} PROPERTIES TIMEOUT 120)
  endif()
endforeach()
# The shipped pipelines and mesh are seeds as well.
if(NOT SOFTAFFORD_FUZZ)
  add_test(NAME fuzz.replay.yaml_loader.configs
           COMMAND fuzz_yaml_loader_replay "${PROJECT_SOURCE_DIR}/configs")
  set_tests_properties(fuzz.replay.yaml_loader.configs PROPERTIES TIMEOUT 120)
endif()
