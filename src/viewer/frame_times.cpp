#include "viewer/frame_times.h"

#include <algorithm>

namespace wrinkle::viewer {

namespace {
constexpr std::size_t kSamplesForMedian = 30;

double medianOf(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
    return values[values.size() / 2];
}
} // namespace

FrameTimes::FrameTimes(render::RenderSession& session) {
    for (auto& timer : timers_) timer = session.createTimer();
}

void FrameTimes::begin(VkCommandBuffer cmd, uint32_t slot) {
    // The swapchain waited for this slot's last frame before recording it: its result is there.
    if (pending_[slot])
        if (auto ms = timers_[slot]->millisecondsIfDone()) take(*ms);
    pending_[slot] = false;
    timers_[slot]->begin(cmd);
}

void FrameTimes::end(VkCommandBuffer cmd, uint32_t slot) {
    timers_[slot]->end(cmd);
    pending_[slot] = true;
}

void FrameTimes::forget() { std::fill(std::begin(pending_), std::end(pending_), false); }

void FrameTimes::setSetting(const std::string& setting) {
    if (setting == setting_) return;
    setting_ = setting;
    sameSetting_.clear();
}

void FrameTimes::take(double ms) {
    history_.push_back(float(ms));
    if (history_.size() > kHistory) history_.erase(history_.begin());
    sameSetting_.push_back(ms);
    if (sameSetting_.size() >= kSamplesForMedian) medians_[setting_] = medianOf(sameSetting_);
    if (sameSetting_.size() > 4 * kSamplesForMedian) sameSetting_.erase(sameSetting_.begin());
}

std::optional<double> FrameTimes::median(const std::string& setting) const {
    auto it = medians_.find(setting);
    if (it == medians_.end()) return std::nullopt;
    return it->second;
}

} // namespace wrinkle::viewer
