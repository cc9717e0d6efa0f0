// The viewer's frame-time graph (issue 18): GPU time of each frame's scene pass from timestamp queries (the
// same GpuTimer `wrinkle bench` reads), one timer per frame in flight, read when its slot comes round
// again; and the median per setting, so the current mode's cost can be shown against `flat` once flat was
// drawn at the same size.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/gpu_timer.h"
#include "gpu/swapchain.h"
#include "render/render_session.h"

namespace wrinkle::viewer {

class FrameTimes {
  public:
    explicit FrameTimes(render::RenderSession& session);
    // Around the scene pass of the frame in `slot` (outside any rendering).
    void begin(VkCommandBuffer cmd, uint32_t slot);
    void end(VkCommandBuffer cmd, uint32_t slot);
    // A frame whose recording failed: its queries were never submitted, so nothing is read from its slot.
    void forget();

    // `setting` names what the frames since the last call drew (mode, BRDF, variant, split, size).
    void setSetting(const std::string& setting);
    const std::vector<float>& history() const { return history_; } // milliseconds, oldest first
    std::optional<double> median(const std::string& setting) const;

    static constexpr std::size_t kHistory = 120;

  private:
    void take(double ms);

    std::unique_ptr<gpu::GpuTimer> timers_[gpu::kFramesInFlight];
    bool pending_[gpu::kFramesInFlight] = {};
    std::vector<float> history_;
    std::string setting_;
    std::vector<double> sameSetting_;          // this setting's samples so far
    std::map<std::string, double> medians_;    // per setting, once it had enough samples
};

} // namespace wrinkle::viewer
