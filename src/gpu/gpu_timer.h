// GPU time of a stretch of commands (timestamp queries), and the fragment shader invocations it ran
// (pipeline statistics, where the device has them): what `wrinkle bench` reports per frame.
#pragma once

#include <optional>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace wrinkle::gpu {

class GpuTimer {
  public:
    explicit GpuTimer(const Context& context);

    // Around the commands to time, in one command buffer; read the result after it completed.
    void begin(VkCommandBuffer cmd) const;
    void end(VkCommandBuffer cmd) const;
    double milliseconds() const;
    // Without waiting: none while the commands have not completed (the viewer reads last frame's slot).
    std::optional<double> millisecondsIfDone() const;
    std::optional<uint64_t> fragmentInvocations() const;

  private:
    const Context& context_;
    Handle<VkQueryPool> timestamps_;
    Handle<VkQueryPool> statistics_; // empty without the pipelineStatisticsQuery feature
    double periodNs_ = 1.0;
};

} // namespace wrinkle::gpu
