#include "render/modes.h"

#include <algorithm>

#include "core/error.h"

namespace wrinkle::render {

namespace {
std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}
} // namespace

const std::vector<ModeInfo>& modes() {
    static const std::vector<ModeInfo> table = {
        {"flat", "flat", "(the benchmark floor: constant colour)", {}, false},
        {"vertex", "vertex", "Simple model: per-vertex lighting", {}, true},
        {"fragment", "fragment", "Simple model: per-fragment (per-pixel) lighting", {}, true},
    };
    return table;
}

const std::vector<VariantInfo>& variants() {
    static const std::vector<VariantInfo> table = {
        {"normalize-per-vertex", "VARIANT_NORMALIZE_PER_VERTEX", {"fragment"},
         "Vertex - Light / View Position: do NOT normalize!"},
        {"no-fragment-normalize", "VARIANT_NO_FRAGMENT_NORMALIZE", {"fragment"},
         "Per-fragment: Normalize all interpolated vectors!!!"},
    };
    return table;
}

std::vector<std::string> modeNames() {
    std::vector<std::string> names;
    for (const auto& m : modes()) names.push_back(m.name);
    return names;
}

std::vector<std::string> variantNames() {
    std::vector<std::string> names{"none"};
    for (const auto& v : variants()) names.push_back(v.name);
    return names;
}

const ModeInfo& findMode(const std::string& name) {
    for (const auto& m : modes())
        if (m.name == name) return m;
    throw Error("unknown mode '" + name + "'; valid: " + join(modeNames()));
}

const VariantInfo* findVariant(const std::string& name, const std::string& mode) {
    if (name.empty() || name == "none") return nullptr;
    for (const auto& v : variants()) {
        if (v.name != name) continue;
        if (std::find(v.modes.begin(), v.modes.end(), mode) == v.modes.end())
            throw Error("variant '" + name + "' does not apply to mode '" + mode + "' (it applies to: " +
                        join(v.modes) + ")");
        return &v;
    }
    throw Error("unknown variant '" + name + "'; valid: " + join(variantNames()));
}

std::string brdfName(Brdf brdf) { return brdf == Brdf::CookTorrance ? "cook-torrance" : "blinn-phong"; }

std::vector<std::string> brdfNames() { return {"blinn-phong", "cook-torrance"}; }

Brdf parseBrdf(const std::string& name) {
    if (name == "blinn-phong") return Brdf::BlinnPhong;
    if (name == "cook-torrance") return Brdf::CookTorrance;
    throw Error("unknown BRDF '" + name + "'; valid: " + join(brdfNames()));
}

std::vector<std::string> shaderDefines(const ModeInfo& mode, Brdf brdf, const VariantInfo* variant) {
    std::vector<std::string> defines = mode.defines;
    if (brdf == Brdf::CookTorrance) defines.emplace_back("BRDF_COOK_TORRANCE");
    if (variant != nullptr) defines.push_back(variant->define);
    return defines;
}

} // namespace wrinkle::render
