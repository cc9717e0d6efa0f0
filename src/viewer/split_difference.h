// The split's live number (issue 18): the mean difference of the two sides' renderings, computed as
// `wrinkle compare` computes it — each side rendered whole, headless, at the window's size, through the
// same session — so the number on screen is the one `compare` gives for the two settings' images.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "render/render_session.h"
#include "render/scene.h"

namespace wrinkle::viewer {

class SplitDifference {
  public:
    // Recomputes when the scene, camera, light, settings or size changed and at least `kInterval` has
    // passed since the last time (two headless renders: at most a few per second), or at once with `now`.
    // Returns the latest value (none before the first). Throws what a render throws.
    std::optional<double> update(render::RenderSession& session, const render::Scene& scene,
                                 const render::DrawSettings& left, const render::DrawSettings& right,
                                 uint32_t width, uint32_t height, bool now = false);
    std::optional<double> value() const { return value_; }
    void reset() { value_.reset(), key_.clear(); }

    static constexpr std::chrono::milliseconds kInterval{500};

  private:
    std::string key_; // what the value was computed for
    std::optional<double> value_;
    std::chrono::steady_clock::time_point last_{};
};

} // namespace wrinkle::viewer
