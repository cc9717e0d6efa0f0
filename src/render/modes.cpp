#include "render/modes.h"

#include <algorithm>

#include "core/error.h"

namespace wrinkle::render {

namespace {
bool isParallaxMode(const std::string& name) {
    return name == "parallax" || name == "parallax-steep" || name == "parallax-occlusion";
}

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}
} // namespace

const std::vector<ModeInfo>& modes() {
    static const std::vector<ModeInfo> table = [] {
        std::vector<ModeInfo> t = {
            {"flat", "flat", "(the benchmark floor: constant colour)", {}, false},
            {"vertex", "vertex", "Simple model: per-vertex lighting", {}, true},
            {"fragment", "fragment", "Simple model: per-fragment (per-pixel) lighting", {}, true},
            {"bump", "bump", "Bump Mapping (Blinn 1978), per pixel in model space", {}, true, true, true},
            {"normalmap-object", "normalmap_object", "Normal Mapping in object space", {}, true, true, true},
            {"normalmap-tangent", "normalmap_tangent", "Normal Mapping in tangent space", {}, true, true, true},
            // Beyond the lecture: the parallax family, on the tangent-space vectors of the mode above.
            {"parallax", "parallax", "Beyond the lecture: parallax mapping (Kaneko 2001), offset limiting (Welsh 2004)",
             {"PARALLAX_OFFSET"}, true, true, true},
            {"parallax-steep", "parallax", "Beyond the lecture: steep parallax mapping (McGuire & McGuire 2005)",
             {"PARALLAX_STEEP"}, true, true, true},
            {"parallax-occlusion", "parallax",
             "Beyond the lecture: parallax occlusion mapping with soft self-shadows (Tatarchuk 2006)",
             {"PARALLAX_OCCLUSION"}, true, true, true},
        };
        const std::pair<const char*, const char*> debugViews[] = {
            {"debug-normal", "DEBUG_NORMAL"},       {"debug-tangent", "DEBUG_TANGENT"},
            {"debug-bitangent", "DEBUG_BITANGENT"}, {"debug-handedness", "DEBUG_HANDEDNESS"},
            {"debug-uv", "DEBUG_UV"},               {"debug-normalmap-texel", "DEBUG_NORMALMAP_TEXEL"},
            {"debug-height", "DEBUG_HEIGHT"}};
        for (const auto& [name, define] : debugViews)
            t.push_back({name, "debug", "(debug view)", {define}, false, true, true, true});
        t.push_back({"debug-parallax-shadow", "parallax", "(debug view) parallax occlusion's self-shadow, 1 = lit",
                     {"PARALLAX_OCCLUSION", "DEBUG_PARALLAX_SHADOW"}, false, true, true, true});
        // Slide "Illumination models", the global half: "they all need a normal vector at the illumination point".
        ModeInfo raytrace{"raytrace", "raytrace", "Illumination models (global): ray tracing (Whitted 1980)", {},
                          true, true, true};
        raytrace.traced = true;
        t.push_back(raytrace);
        ModeInfo pathtrace{"pathtrace", "pathtrace", "Illumination models (global): path tracing (Kajiya 1986)", {},
                           true, true, true};
        pathtrace.traced = pathtrace.progressive = true;
        t.push_back(pathtrace);
        for (ModeInfo& m : t) // the shaders that call sampleTangentNormal or read normalMap (shaders/*.frag)
            m.samplesNormalMap = m.name == "normalmap-object" || m.name == "normalmap-tangent" ||
                                 m.name == "debug-normalmap-texel" || m.traced || isParallaxMode(m.name);
        return t;
    }();
    return table;
}

const std::vector<VariantInfo>& variants() {
    const std::vector<std::string> parallax = {"parallax", "parallax-steep", "parallax-occlusion"};
    std::vector<std::string> perFragment = {"fragment", "bump", "normalmap-object", "normalmap-tangent"};
    perFragment.insert(perFragment.end(), parallax.begin(), parallax.end());
    // The debug views that show a per-fragment normalised vector (or the raw normal-map texel) take the
    // same wrong ways as the lit modes, so their goldens have twins of their own kind.
    std::vector<std::string> unitVaryings = perFragment;
    unitVaryings.insert(unitVaryings.end(), {"debug-normal", "debug-tangent", "debug-bitangent"});
    const std::vector<std::string> normalMapped = {"normalmap-object", "normalmap-tangent", "debug-normalmap-texel"};
    std::vector<std::string> framed = {"bump", "normalmap-object", "normalmap-tangent"};
    framed.insert(framed.end(), parallax.begin(), parallax.end());
    std::vector<std::string> textureFramed = {"normalmap-object", "normalmap-tangent"}; // sampleTangentNormal
    textureFramed.insert(textureFramed.end(), parallax.begin(), parallax.end());
    const std::vector<std::string> traced = {"raytrace"};
    const std::vector<std::string> pathTraced = {"pathtrace"};
    static const std::vector<VariantInfo> table = {
        {"normalize-per-vertex", "VARIANT_NORMALIZE_PER_VERTEX", perFragment,
         "Vertex - Light / View Position: do NOT normalize!"},
        {"no-fragment-normalize", "VARIANT_NO_FRAGMENT_NORMALIZE", unitVaryings,
         "Per-fragment: Normalize all interpolated vectors!!!"},
        {"srgb-normalmap", "VARIANT_SRGB_NORMALMAP", normalMapped, "normal maps are data: sample them as UNORM",
         true},
        {"flip-green", "VARIANT_FLIP_GREEN", framed, "green = +Y (OpenGL / glTF) — read the map's convention"},
        {"ignore-handedness", "VARIANT_IGNORE_HANDEDNESS", framed,
         "bitangent = cross(N, T) * w — mirrored UVs need the handedness"},
        {"unrotated-normal-frame", "VARIANT_UNROTATED_NORMAL_FRAME", textureFramed,
         "KHR_texture_transform turns the normal texture's frame with its uvs: turn the texel back to T, B"},
        // The ray tracers' own switches, real variants so that the oracle tests have twins that run the mode.
        {"no-shadows", "VARIANT_NO_SHADOWS", traced, "a hit sees a light only when nothing lies between them"},
        {"ignore-normalmap", "VARIANT_IGNORE_NORMALMAP", traced,
         "the normal a global model needs is the normal-mapped one (the interpolated N alone: `fragment`)"},
        {"ambient-twice", "VARIANT_AMBIENT_TWICE", pathTraced,
         "the raster modes' ambient term stands for the environment's light: a path tracer that traces the "
         "environment must not add it again (the white furnace turns 2)"},
        {"frozen-sequence", "VARIANT_FROZEN_SEQUENCE", pathTraced,
         "every sample needs its own random numbers: one sequence repeated per pixel does not converge"},
        // Beyond the lecture: what each parallax paper added, taken away again.
        {"no-offset-limit", "VARIANT_NO_OFFSET_LIMIT", {"parallax"},
         "Welsh 2004: limit the offset to h V.xy (Kaneko's h V.xy / V.z runs away at grazing angles)"},
        {"fixed-low-steps", "VARIANT_FIXED_LOW_STEPS", {"parallax-steep", "parallax-occlusion"},
         "Tatarchuk 2006: layers grow as the view grazes (4 fixed layers leave a staircase)"},
        {"no-self-shadow", "VARIANT_NO_SELF_SHADOW", {"parallax-occlusion", "debug-parallax-shadow"},
         "Tatarchuk 2006: the height field shadows itself toward each light"},
        // Beyond the lecture: specular anti-aliasing needs the mips to keep the averaged normal's length.
        {"renormalised-mips", "VARIANT_RENORMALISED_MIPS", textureFramed,
         "Toksvig 2005: a mip level's normal is the average of the texels below it, not renormalised (its "
         "shortening is the normals' spread)",
         false, true},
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

std::vector<std::string> specularAaNames() { return {"none", "toksvig", "kaplanyan"}; }

std::string specularAaName(SpecularAa method) { return specularAaNames()[std::size_t(method)]; }

SpecularAa parseSpecularAa(const std::string& name) {
    const auto names = specularAaNames();
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw Error("unknown specular anti-aliasing '" + name + "'; valid: " + join(names));
    return SpecularAa(it - names.begin());
}

bool takesSpecularAa(const ModeInfo& mode) { return mode.lit && mode.samplesNormalMap && !mode.traced; }

std::vector<std::string> shaderDefines(const ModeInfo& mode, Brdf brdf, const VariantInfo* variant,
                                       SpecularAa specularAa) {
    std::vector<std::string> defines = mode.defines;
    if (brdf == Brdf::CookTorrance) defines.emplace_back("BRDF_COOK_TORRANCE");
    if (variant != nullptr) defines.push_back(variant->define);
    if (takesSpecularAa(mode) && specularAa == SpecularAa::Toksvig) defines.emplace_back("SPECULAR_AA_TOKSVIG");
    if (takesSpecularAa(mode) && specularAa == SpecularAa::Kaplanyan) defines.emplace_back("SPECULAR_AA_KAPLANYAN");
    return defines;
}

} // namespace wrinkle::render
