cmake_minimum_required(VERSION 3.25)
project(wrinkle VERSION 0.1.0 LANGUAGES CXX)

# wrinkle: the normal-mapping lecture made executable (see README.md and ../shared/DESIGN.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON) # the static layers also link into the image module

option(WRINKLE_WERROR "Treat warnings as errors (the CI configuration)" OFF)
option(WRINKLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WRINKLE_BUILD_TESTS "Build the test suite" ON)
option(WRINKLE_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
# libFuzzer harnesses (tests/fuzz, scripts/fuzz.sh): clang only, every layer instrumented; OFF for normal builds.
option(WRINKLE_FUZZ "Build the libFuzzer harnesses with ASan and UBSan (clang; the fuzz preset)" OFF)

include(GNUInstallDirs)

# ---- dependencies: Debian packages only ---------------------------------------------------------
find_package(Vulkan REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# OIIO's own CMake config on Debian 12 points at a missing /usr/include/opencv4: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED)
# FFTW3 in single precision for normal2height's integration; its threads library has no .pc of its own.
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_library(FFTW3F_THREADS_LIBRARY fftw3f_threads HINTS ${FFTW3F_LIBRARY_DIRS} REQUIRED)
# JPEG through TurboJPEG and PNG's deflate through libdeflate, both linked directly: decoding a model's
# textures must not wait for the OpenImageIO module (see src/io/image_backend.h).
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
# Dear ImGui for the viewer's on-screen UI (libimgui-dev). Debian ships its platform backends as sources
# only; the GLFW one is built from there. The Vulkan one is not used: see src/render/overlay_renderer.h.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_file(IMGUI_GLFW_BACKEND imgui_impl_glfw.cpp PATHS /usr/share/doc/libimgui-dev/examples/backends
          NO_DEFAULT_PATH REQUIRED)

# ---- warnings and sanitizers ------------------------------------------------------------------------
add_library(wrinkle_options INTERFACE)
target_compile_options(wrinkle_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion -Wnon-virtual-dtor
                                                 # `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` zero-fills the rest on purpose
                                                 -Wno-missing-field-initializers
                                                 # one rounding per operation on every CPU: the SIMD
                                                 # paths for AVX2 must give the baseline's bits
                                                 -ffp-contract=off
                                                 # nothing reads errno after maths: sqrt in SIMD loops
                                                 -fno-math-errno)
# GCC 12 at -O3 reports std::string concatenation inside libstdc++ as overlapping memcpy (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(wrinkle_options INTERFACE -Wno-restrict)
endif()
if(WRINKLE_WERROR)
  target_compile_options(wrinkle_options INTERFACE -Werror)
endif()
if(WRINKLE_FUZZ)
  # Coverage for libFuzzer in every layer; the harness binaries add -fsanitize=fuzzer (its main) when linking.
  target_compile_options(wrinkle_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(WRINKLE_SANITIZE OR WRINKLE_FUZZ)
  target_compile_options(wrinkle_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(wrinkle_options INTERFACE -fsanitize=address,undefined)
  # Debian's glslang is built without RTTI: UBSan's vptr check would need its typeinfo and cannot link.
  set_source_files_properties(src/gpu/shader_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
target_include_directories(wrinkle_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/lib)
target_compile_definitions(wrinkle_options INTERFACE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                                                     GLM_ENABLE_EXPERIMENTAL)

# ---- one library per layer; arrows point one way: app -> viewer -> render -> gpu -> core, app -> check -> request ->
# render, io -> core, compare -> io, normalmap -> core
function(wrinkle_layer name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
  if(sources)
    add_library(${name} STATIC ${sources})
    target_link_libraries(${name} PUBLIC wrinkle_options ${ARGN})
  else() # a layer not written yet: keeps the tree configurable while it grows
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE wrinkle_options ${ARGN})
  endif()
endfunction()

wrinkle_layer(wrinkle_core core glm::glm Threads::Threads)
wrinkle_layer(wrinkle_io io wrinkle_core PNG::PNG PkgConfig::TURBOJPEG PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS})
# io's file families in their own folders: glTF (tinygltf documents -> meshes, materials, lights, rigs; the writer).
file(GLOB gltf_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/gltf/*.cpp)
target_sources(wrinkle_io PRIVATE ${gltf_sources})
# OpenImageIO lives in a module loaded on first use (src/io/image_backend.h): linking it would cost every
# process ~0.3 s of relocations across its 261 shared libraries before main().
file(GLOB oiio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/oiio/*.cpp)
add_library(wrinkle_oiio MODULE ${oiio_sources})
target_link_libraries(wrinkle_oiio PRIVATE wrinkle_options PkgConfig::OIIO)
set_property(SOURCE src/io/image_backend.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  WRINKLE_BUILD_IMAGE_MODULE="$<TARGET_FILE:wrinkle_oiio>"
  WRINKLE_INSTALL_MODULE_SUBDIR="${CMAKE_INSTALL_LIBDIR}/wrinkle")
add_dependencies(wrinkle_io wrinkle_oiio)
target_include_directories(wrinkle_options SYSTEM INTERFACE ${TINYGLTF_INCLUDE_DIR})
wrinkle_layer(wrinkle_gpu gpu wrinkle_core Vulkan::Vulkan glslang::glslang glslang::SPIRV
              glslang::glslang-default-resource-limits)
wrinkle_layer(wrinkle_compare compare wrinkle_io)
wrinkle_layer(wrinkle_render render wrinkle_gpu)
# Third-party source, compiled without our warning flags.
add_library(wrinkle_imgui_glfw STATIC ${IMGUI_GLFW_BACKEND})
target_include_directories(wrinkle_imgui_glfw SYSTEM PUBLIC ${IMGUI_INCLUDEDIR} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(wrinkle_imgui_glfw PUBLIC PkgConfig::IMGUI glfw)
wrinkle_layer(wrinkle_viewer viewer wrinkle_render wrinkle_io wrinkle_compare wrinkle_imgui_glfw glfw)
# Normal-map analysis and integration (inspect, normal2height): core's maths plus FFTW, kept out of core,
# which every layer links and which stays GLM-only.
wrinkle_layer(wrinkle_normalmap normalmap wrinkle_core ${FFTW3F_THREADS_LIBRARY} PkgConfig::FFTW3F Threads::Threads)
# What a render is asked to do, from its flags (render, view, bench, check and the GPU tests parse alike), and the
# render session those flags open: below app, so nothing that draws needs the CLI.
wrinkle_layer(wrinkle_request request wrinkle_render wrinkle_io wrinkle_normalmap)
# `wrinkle check`: suites (TOML), goldens, twins, JSON, JUnit and the HTML report.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
wrinkle_layer(wrinkle_check check wrinkle_request wrinkle_compare wrinkle_io PkgConfig::TOMLPLUSPLUS)
wrinkle_layer(wrinkle_app app wrinkle_viewer wrinkle_check wrinkle_request wrinkle_render wrinkle_io wrinkle_compare
              wrinkle_normalmap)

add_executable(wrinkle src/app/main.cpp)
target_link_libraries(wrinkle PRIVATE wrinkle_app)
# The installed binary finds its shaders at <prefix>/share/wrinkle/shaders (see gpu/shader_dir.cpp).
set_property(SOURCE src/gpu/shader_dir.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  WRINKLE_SOURCE_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders"
  WRINKLE_INSTALL_SHADER_SUBDIR="${CMAKE_INSTALL_DATADIR}/wrinkle/shaders")

install(TARGETS wrinkle RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS wrinkle_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/wrinkle) # see io/image_backend.cpp
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wrinkle/shaders)

# ---- tests and benchmarks ---------------------------------------------------------------------------
if(WRINKLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WRINKLE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
