# The fuzz targets of fuzz/ (docs/robustness.md), each built two ways:
#  - NAME_fuzzer: libFuzzer's main (clang only). It links the static soft9
#    libraries, which scripts/fuzz.sh compiles with -fsanitize=fuzzer-no-link
#    so that their code is coverage-instrumented.
#  - NAME_replay: replay_main.cpp's main (any compiler): runs files and
#    fixed-seed mutations of them, to replay a finding or smoke-test the
#    seed corpus under the sanitizers.
set(SOFT9_FUZZ_TARGETS shader_bytecode vertex_declaration_draw d3dx_image d3dx_assemble_shader state_sequence)
foreach(name ${SOFT9_FUZZ_TARGETS})
  add_executable(${name}_replay ${name}_fuzzer.cpp replay_main.cpp)
  target_include_directories(${name}_replay PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name}_replay PRIVATE ${SOFT9_WARNINGS})
  target_link_libraries(${name}_replay PRIVATE soft9x_internal soft9_internal Threads::Threads)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
    target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_compile_options(${name}_fuzzer PRIVATE ${SOFT9_WARNINGS} -fsanitize=fuzzer)
    target_link_libraries(${name}_fuzzer PRIVATE soft9x_internal soft9_internal Threads::Threads)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# With testing on, CTest replays each seed corpus (every file once, no
# mutations: a few seconds), so the findings kept there stay fixed.
foreach(name ${SOFT9_FUZZ_TARGETS})
  add_test(NAME fuzz.replay.${name} COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.replay.${name} PROPERTIES ENVIRONMENT SOFT9_THREADS=1)
endforeach()
