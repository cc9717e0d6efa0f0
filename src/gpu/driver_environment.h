// The process environment the Vulkan driver reads at start-up, set where wrinkle knows better than the
// default. Today one thing: Mesa 22.3's llvmpipe keeps one on-disk shader cache for every vector width.
#pragma once

#include <filesystem>
#include <optional>

namespace wrinkle::gpu {

// Where wrinkle keeps its own caches: $XDG_CACHE_HOME/wrinkle, else $HOME/.cache/wrinkle; nullopt when
// neither variable is set (then nothing is cached on disk).
std::optional<std::filesystem::path> cacheRoot();

// llvmpipe's disk cache key (Mesa 22.3) leaves out LP_NATIVE_VECTOR_WIDTH: vertex-shader code compiled by
// a 256-bit run is loaded by a 128-bit run, whose draw module sizes the vertex output buffer for 4-lane
// chunks while the cached code stores 8 lanes, and overruns the heap ("corrupted double-linked list" at
// exit). When LP_NATIVE_VECTOR_WIDTH is set and the user has not chosen MESA_SHADER_CACHE_DIR, point Mesa
// at a cache of that width's own: <cacheRoot>/mesa-lp<width>. Returns the folder it chose, if any.
std::optional<std::filesystem::path> isolateDriverShaderCache();

} // namespace wrinkle::gpu
