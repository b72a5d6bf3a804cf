# libFuzzer targets (RLX_FUZZ=ON, clang only; docs/reliability.md). Each exercises one
# in-memory reader of rlx_lib; scripts/fuzz.sh runs them with their seed corpora.
set(RLX_FUZZ_TARGETS fuzz_scenario fuzz_grid fuzz_overrides fuzz_expression fuzz_safetensors
    fuzz_csv)
foreach(name ${RLX_FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rlx_lib)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE RLX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_custom_target(fuzz_targets DEPENDS ${RLX_FUZZ_TARGETS})

# Replays every kept regression input (fuzz/regressions/<target>/, one file per finding)
# through its target: a libFuzzer binary given files runs each once and exits non-zero on a
# crash, a report, a timeout or over 1 GB. A target without findings has no test.
if(RLX_BUILD_TESTS)
  foreach(name ${RLX_FUZZ_TARGETS})
    set(dir "${PROJECT_SOURCE_DIR}/fuzz/regressions/${name}")
    file(GLOB inputs CONFIGURE_DEPENDS "${dir}/*")
    if(inputs)
      add_test(NAME fuzz_regress_${name}
               COMMAND "${PROJECT_SOURCE_DIR}/fuzz/replay.sh" "$<TARGET_FILE:${name}>" "${dir}")
      set_tests_properties(fuzz_regress_${name} PROPERTIES LABELS fuzz-regress)
    endif()
  endforeach()
endif()
