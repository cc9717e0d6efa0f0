// One VkPipelineCache per process, persisted between runs: loaded from and saved to
// <cacheRoot>/pipelines-<pipelineCacheUUID>.bin (gpu/driver_environment.h), so a second run of the same
// driver skips what its pipelines cost to build. lavapipe keeps no compiled code in it (its JIT reuse goes
// through Mesa's own disk cache), real drivers do: the README has the measured effect.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace wrinkle::gpu {

class PipelineCache {
  public:
    // `file`: where to load from and save to; nullopt keeps the cache in memory only (--no-cache). A file
    // that is corrupt or from another driver or device is ignored with one warning on stderr.
    PipelineCache(const Context& context, std::optional<std::filesystem::path> file);
    ~PipelineCache(); // saves (atomically: temporary file + rename); failures are warnings, never errors
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;

    VkPipelineCache get() const { return cache_; }
    // What happened at load: "loaded N bytes", "none yet", "ignored: ..." (for --timings and the tests).
    const std::string& loadNote() const { return loadNote_; }
    void save() const;

    // The file a device's cache lives in under `root`: pipelines-<uuid as hex>.bin.
    static std::filesystem::path fileFor(const std::filesystem::path& root, const VkPhysicalDeviceProperties& device);

  private:
    const Context& context_;
    std::optional<std::filesystem::path> file_;
    Handle<VkPipelineCache> cache_;
    std::string loadNote_;
};

// Why `bytes` cannot seed a cache of `device` (the header of Vulkan spec 10.6.4), or nullopt when it can.
std::optional<std::string> pipelineCacheHeaderProblem(const std::string& bytes, const VkPhysicalDeviceProperties& device);

} // namespace wrinkle::gpu
