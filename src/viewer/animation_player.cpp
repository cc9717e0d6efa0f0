#include "viewer/animation_player.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

#include <GLFW/glfw3.h>

namespace wrinkle::viewer {

namespace {
std::optional<float> number(const std::string& word) {
    float value = 0.0f;
    auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}
} // namespace

void AnimationPlayer::adopt(const render::Scene& scene) {
    animations_ = scene.animations;
    index_ = animations_ ? animations_->current : -1;
    time_ = animations_ ? animations_->time : 0.0f;
    if (animations_ && index_ < 0 && !animations_->names.empty()) index_ = 0, dirty_ = true; // play the first clip
}

bool AnimationPlayer::onKey(int key) {
    if (!animations_) return false;
    const int count = int(animations_->names.size());
    switch (key) {
    case GLFW_KEY_SPACE: playing_ = !playing_; return true;
    case GLFW_KEY_N: index_ = (index_ + 1) % count, time_ = 0.0f; break;
    case GLFW_KEY_COMMA: time_ = std::max(0.0f, time_ - 0.1f); break;
    case GLFW_KEY_PERIOD: time_ += 0.1f; break;
    case GLFW_KEY_MINUS: speed_ *= 0.5f; return true;
    case GLFW_KEY_EQUAL: speed_ *= 2.0f; return true;
    default: return false;
    }
    dirty_ = true;
    return true;
}

std::optional<std::string> AnimationPlayer::command(const std::string& verb, const std::string& argument) {
    if (!animations_) return std::string("this scene has no animations");
    if (verb == "play" || verb == "pause") {
        playing_ = verb == "play";
        return std::nullopt;
    }
    if (verb == "animation") {
        const auto& names = animations_->names;
        int found = -1;
        if (argument == "off") found = -1;
        else if (auto n = number(argument); n && *n >= 0 && *n < float(names.size()) && *n == std::floor(*n)) found = int(*n);
        else {
            for (std::size_t i = 0; i < names.size(); ++i)
                if (names[i] == argument) found = int(i);
            if (found < 0) return "no animation '" + argument + "' (" + std::to_string(names.size()) + " in this file)";
        }
        index_ = found, time_ = 0.0f, dirty_ = true;
        return std::nullopt;
    }
    auto value = number(argument);
    if (!value) return "'" + argument + "' is not a number";
    if (verb == "time") time_ = *value, dirty_ = true;
    if (verb == "speed") speed_ = *value;
    return std::nullopt;
}

bool AnimationPlayer::advance(float dt) {
    if (!active()) return std::exchange(dirty_, false);
    if (playing_ && dt > 0.0f && speed_ != 0.0f) {
        const float duration = animations_->durations[std::size_t(index_)];
        time_ += dt * speed_;
        if (duration > 0.0f) time_ = std::fmod(std::fmod(time_, duration) + duration, duration);
        dirty_ = true;
    }
    return std::exchange(dirty_, false);
}

void AnimationPlayer::poseInto(render::Scene& scene) {
    if (animations_ && animations_->pose) animations_->pose(scene, index_, time_);
}

std::string AnimationPlayer::status() const {
    if (!active()) return {};
    char text[160];
    std::snprintf(text, sizeof text, "%s %.2f/%.2f s x%g%s", animations_->names[std::size_t(index_)].c_str(), time_,
                  animations_->durations[std::size_t(index_)], speed_, playing_ ? "" : " (paused)");
    return text;
}

} // namespace wrinkle::viewer
