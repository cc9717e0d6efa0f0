# libFuzzer harnesses (WRINKLE_FUZZ=ON, the `fuzz` preset: clang, every layer built with
# -fsanitize=fuzzer-no-link,address,undefined). One binary per target of fuzz_targets.h; scripts/fuzz.sh builds
# and runs them. The targets' code also links into the regression test in tests/badinput (normal suite).
file(GLOB fuzz_target_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
list(FILTER fuzz_target_sources EXCLUDE REGEX ".*/fuzz_main\\.cpp$")
add_library(wrinkle_fuzz_targets STATIC ${fuzz_target_sources})
target_include_directories(wrinkle_fuzz_targets PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(wrinkle_fuzz_targets PUBLIC wrinkle_io wrinkle_compare wrinkle_core)

add_custom_target(wrinkle_fuzzers)
foreach(target gltf tangents png jpeg heightmap compare)
  set(function ${target}Target)
  if(target STREQUAL "heightmap")
    set(function heightMapTarget)
  endif()
  add_executable(fuzz_${target} ${CMAKE_CURRENT_LIST_DIR}/fuzz_main.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE WRINKLE_FUZZ_TARGET=${function})
  target_link_libraries(fuzz_${target} PRIVATE wrinkle_fuzz_targets)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(wrinkle_fuzzers fuzz_${target})
endforeach()
