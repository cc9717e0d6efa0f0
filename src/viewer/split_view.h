// The A/B split (issue 18): two renderings of the same scene and camera side by side, left the current
// settings, right the same with one change (another mode, BRDF or variant) — the lecture's "do NOT
// normalise" and "green is +Y" seen at once. Pure state: the draws are render/split_draws.h.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "render/renderer.h"

namespace wrinkle::viewer {

struct SplitView {
    enum class Change { Off, Mode, Brdf, Variant, SpecularAa };
    Change change = Change::Off;
    std::string value; // the right side's mode, BRDF, variant or specular anti-aliasing name
    float at = 0.5f;   // the divider as a fraction of the width: a resize keeps it where it was

    bool on() const { return change != Change::Off; }
    // Same right side (the divider's place aside): what needs preparing again when it changes.
    bool sameSides(const SplitView& other) const { return change == other.change && value == other.value; }
};

// The right side's settings: the left's with the split's one change. A mode change keeps the left's variant
// where it applies to the new mode (else none), so `split vertex` beside `normalmap-tangent flip-green`
// shows vertex lighting, not an error. Throws wrinkle::Error for an unknown BRDF or specular AA name.
render::DrawSettings rightSettings(const render::DrawSettings& left, const SplitView& split);

// `split off | MODE | mode MODE | brdf NAME | variant NAME | specular-aa NAME` (the control file's and the UI's
// words); keeps
// `current.at`. A string (for a person) when the words are not a split. Names are checked when prepared.
std::variant<SplitView, std::string> parseSplit(const std::vector<std::string>& words, const SplitView& current);

// A split to turn on by key: the current mode's lecture partner (fragment beside vertex, tangent-space
// beside object-space normal mapping, bump beside its baked normal map), else fragment.
SplitView defaultSplit(const render::DrawSettings& left, float at);

// The column where the right side begins, for a framebuffer `width` pixels wide.
uint32_t dividerColumn(const SplitView& split, uint32_t width);

std::string describeSides(const render::DrawSettings& left, const render::DrawSettings& right);

} // namespace wrinkle::viewer
