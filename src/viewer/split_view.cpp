#include "viewer/split_view.h"

#include <algorithm>
#include <cmath>

#include "render/modes.h"

namespace wrinkle::viewer {

namespace {
constexpr const char* kSplitWords = "split takes off, MODE, mode MODE, brdf NAME, variant NAME or specular-aa NAME";
} // namespace

render::DrawSettings rightSettings(const render::DrawSettings& left, const SplitView& split) {
    render::DrawSettings right = left;
    switch (split.change) {
    case SplitView::Change::Off:
        break;
    case SplitView::Change::Mode: {
        right.mode = split.value;
        bool applies = false;
        for (const auto& v : render::variants())
            if (v.name == left.variant) applies = std::find(v.modes.begin(), v.modes.end(), split.value) != v.modes.end();
        if (!applies) right.variant = "none";
        break;
    }
    case SplitView::Change::Brdf:
        right.brdf = render::parseBrdf(split.value);
        break;
    case SplitView::Change::Variant:
        right.variant = split.value;
        break;
    case SplitView::Change::SpecularAa:
        right.specularAa = render::parseSpecularAa(split.value);
        break;
    }
    return right;
}

std::variant<SplitView, std::string> parseSplit(const std::vector<std::string>& words, const SplitView& current) {
    SplitView split;
    split.at = current.at;
    if (words.size() == 1 && words[0] == "off") return split;
    if (words.size() == 1) {
        split.change = SplitView::Change::Mode, split.value = words[0];
        return split;
    }
    if (words.size() == 2) {
        split.value = words[1];
        if (words[0] == "mode") split.change = SplitView::Change::Mode;
        else if (words[0] == "brdf") split.change = SplitView::Change::Brdf;
        else if (words[0] == "variant") split.change = SplitView::Change::Variant;
        else if (words[0] == "specular-aa") split.change = SplitView::Change::SpecularAa;
        else return std::string(kSplitWords) + ", not '" + words[0] + "'";
        return split;
    }
    return kSplitWords;
}

SplitView defaultSplit(const render::DrawSettings& left, float at) {
    static const std::vector<std::pair<std::string, std::string>> partners = {
        {"fragment", "vertex"}, {"vertex", "fragment"}, {"normalmap-tangent", "normalmap-object"},
        {"normalmap-object", "normalmap-tangent"}, {"bump", "normalmap-tangent"}, {"flat", "fragment"}};
    SplitView split{SplitView::Change::Mode, "fragment", at};
    for (const auto& [mode, partner] : partners)
        if (mode == left.mode) split.value = partner;
    return split;
}

uint32_t dividerColumn(const SplitView& split, uint32_t width) {
    float at = std::clamp(split.at, 0.0f, 1.0f);
    return uint32_t(std::lround(at * float(width)));
}

std::string describeSides(const render::DrawSettings& left, const render::DrawSettings& right) {
    auto side = [](const render::DrawSettings& s) {
        return s.mode + " " + render::brdfName(s.brdf) + (s.variant == "none" ? "" : " " + s.variant) +
               (s.specularAa == render::SpecularAa::None ? "" : " specular-aa " + render::specularAaName(s.specularAa));
    };
    return "left " + side(left) + " | right " + side(right);
}

} // namespace wrinkle::viewer
