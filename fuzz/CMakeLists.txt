# The fuzz targets (README, "Fuzzing"). With SHADESTEP_FUZZ (clang): fuzz_problem and
# fuzz_answers, linked with libFuzzer. Otherwise: fuzz_problem_replay and
# fuzz_answers_replay, the same targets with a main() that runs each file it is given once,
# for the regression tests (tests/fuzz-regressions/).
foreach(target problem answers)
  if(SHADESTEP_FUZZ)
    set(name fuzz_${target})
    add_executable(${name} fuzz_${target}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    set(name fuzz_${target}_replay)
    add_executable(${name} fuzz_${target}.cpp replay_main.cpp)
  endif()
  target_link_libraries(${name} PRIVATE shadestep_core)
  target_compile_definitions(${name} PRIVATE SHADESTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
