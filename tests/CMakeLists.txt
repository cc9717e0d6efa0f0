# Test suites: one GoogleTest binary per layer, discovered into ctest; CPU benchmarks in bench/.
find_package(GTest REQUIRED)
include(GoogleTest)

# Third-party data lives beside the checkout (../shared/assets), never in the repo.
get_filename_component(WRINKLE_SHARED_ASSETS "${CMAKE_SOURCE_DIR}/../shared/assets" ABSOLUTE)
set(WRINKLE_TEST_ENV
    "WRINKLE_VALIDATION=1"
    "WRINKLE_UNDER_CTEST=1"
    "WRINKLE_SHARED_ASSETS=${WRINKLE_SHARED_ASSETS}"
    "WRINKLE_SHADER_DIR=${CMAKE_SOURCE_DIR}/shaders"
    "WRINKLE_BINARY=${CMAKE_BINARY_DIR}/wrinkle"
    "WRINKLE_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "WRINKLE_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output")

function(wrinkle_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_env.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  # ENVIRONMENT is a list; gtest_discover_tests (CMake 3.25) re-expands it unquoted several times on its way
  # into set_tests_properties, each eating a level of escaping: these 16 backslashes end as a plain ';'.
  # Check with `ctest --show-only=json-v1` (every WRINKLE_* variable listed) after touching this.
  string(REPLACE ";" "\\\\\\\\\\\\\\\\;" test_env "${WRINKLE_TEST_ENV}")
  # Viewer tests each start an X server with `xvfb-run -a`, whose free-display pick races: one at a time.
  set(serial FALSE)
  if(dir STREQUAL "viewer")
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${test_env}"
                       LABELS ${dir} RUN_SERIAL ${serial})
endfunction()

wrinkle_test_suite(wrinkle_core_tests core wrinkle_core)
wrinkle_test_suite(wrinkle_io_tests io wrinkle_io)
# Every file of the glTF-Validator's test corpus through io::loadGltf: label `badinput` (slow under ASan).
wrinkle_test_suite(wrinkle_badinput_tests badinput wrinkle_io)
# The fuzz targets (tests/fuzz) run every input the fuzzers found, in this suite (test_fuzz_regressions.cpp).
file(GLOB fuzz_target_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp)
list(FILTER fuzz_target_sources EXCLUDE REGEX ".*/fuzz_main\\.cpp$")
target_sources(wrinkle_badinput_tests PRIVATE ${fuzz_target_sources})
target_link_libraries(wrinkle_badinput_tests PRIVATE wrinkle_compare)
wrinkle_test_suite(wrinkle_gpu_tests gpu wrinkle_check wrinkle_request wrinkle_render wrinkle_io wrinkle_compare)
if(TARGET wrinkle_gpu_tests)
  target_compile_definitions(wrinkle_gpu_tests PRIVATE WRINKLE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
endif()
wrinkle_test_suite(wrinkle_app_tests app wrinkle_app)
# The golden image suite (tests/golden/suite.toml), through `wrinkle check` as a user runs it: one process for
# every case and its must-fail twin; the report lands in <build>/test-output/golden-report/index.html.
add_test(NAME golden_suite COMMAND wrinkle check ${CMAKE_CURRENT_SOURCE_DIR}/golden/suite.toml
         --report ${CMAKE_BINARY_DIR}/test-output/golden-report
         --junit ${CMAKE_BINARY_DIR}/test-output/golden-report/junit.xml)
set_tests_properties(golden_suite PROPERTIES ENVIRONMENT "${WRINKLE_TEST_ENV}" LABELS gpu)
wrinkle_test_suite(wrinkle_normalmap_tests normalmap wrinkle_normalmap wrinkle_io)
# Image metrics against third-party reference values (FLIP: tests/compare/flip_reference).
wrinkle_test_suite(wrinkle_compare_tests compare wrinkle_compare wrinkle_io)
wrinkle_test_suite(wrinkle_viewer_tests viewer wrinkle_io wrinkle_compare)

if(WRINKLE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(${stem} ${src})
    target_include_directories(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}) # support/ builders
    target_link_libraries(${stem} PRIVATE wrinkle_normalmap wrinkle_compare wrinkle_io wrinkle_core
                                          benchmark::benchmark benchmark::benchmark_main)
  endforeach()
endif()
