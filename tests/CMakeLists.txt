# soft9's test suite: `ctest` runs all of it (the fast default set).
find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and conformance tests: every tests/unit/*.cpp in one GoogleTest binary.
file(GLOB SOFT9_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(soft9_unit_tests ${SOFT9_UNIT_TEST_SOURCES})
target_include_directories(soft9_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(soft9_unit_tests PRIVATE ${SOFT9_WARNINGS})
target_link_libraries(soft9_unit_tests PRIVATE soft9x_internal soft9_internal GTest::gtest GTest::gtest_main PNG::PNG Threads::Threads)
gtest_discover_tests(soft9_unit_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SOFT9_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/output")
# The default run renders pixel shaders through the shader JIT where the
# build has it; this one renders the shader and image tests again in the
# interpreter alone (SOFT9_SHADER_JIT=0), so both paths draw every scene.
add_test(NAME unit.interpreter_only
  COMMAND soft9_unit_tests "--gtest_filter=*Shader*:*Seed*:*Render*:MultipleRenderTargets*:Multisample*:RobustAccess*:-ShaderJitTest.*")
set_tests_properties(unit.interpreter_only PROPERTIES
  ENVIRONMENT "SOFT9_SHADER_JIT=0;SOFT9_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/output_interpreter")

# The multithreaded stress test (tests/stress): four threads on one
# D3DCREATE_MULTITHREADED device for many rounds. Not in the default build or
# ctest run; scripts/tsan.sh builds it with ThreadSanitizer and runs it.
add_executable(soft9_multithread_stress EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/stress/multithread_stress_test.cpp)
target_include_directories(soft9_multithread_stress PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(soft9_multithread_stress PRIVATE ${SOFT9_WARNINGS})
target_link_libraries(soft9_multithread_stress PRIVATE soft9_internal GTest::gtest GTest::gtest_main Threads::Threads)

add_subdirectory(c_api)
add_subdirectory(abi)
add_subdirectory(headers)
add_subdirectory(install)
add_subdirectory(tools)
add_subdirectory(clients/imgui)

# The sample programs render headless (as the README's main command runs
# them) and their key pixels match what each sample draws.
if(SOFT9_BUILD_SAMPLES)
  add_test(NAME samples.key_pixels
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/samples/check_samples.py $<TARGET_FILE_DIR:sample_clear>
            ${CMAKE_CURRENT_BINARY_DIR}/samples_out)
endif()
find_program(SOFT9_MINGW_CXX x86_64-w64-mingw32-g++ REQUIRED)
add_test(NAME samples.build_for_windows
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/samples/mingw_build.sh ${SOFT9_MINGW_CXX} ${PROJECT_SOURCE_DIR}/samples
          ${CMAKE_CURRENT_BINARY_DIR}/samples_windows)
add_test(NAME bench.build_for_windows
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/mingw_build.sh ${SOFT9_MINGW_CXX} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/bench_windows)
if(SOFT9_SDL2)
  add_subdirectory(sdl)
endif()
