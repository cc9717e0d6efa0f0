#include "request/render_request.h"

#include "request/gltf_scene.h"
#include "request/gpu_session.h"
#include "request/scene_builder.h"
#include "core/error.h"

#include <stdexcept>

namespace wrinkle::request {

std::set<std::string> renderOptionNames() {
    std::set<std::string> names{"mode", "brdf", "variant", "size", "msaa", "output", "bounces", "samples", "seed",
                                "pom-steps", "blend-order", "specular-aa"};
    names.insert(sceneOptionNames().begin(), sceneOptionNames().end());
    names.insert(gpuOptionNames().begin(), gpuOptionNames().end());
    return names;
}

std::set<std::string> renderSwitchNames() {
    std::set<std::string> names{"all-modes"};
    names.insert(sceneSwitchNames().begin(), sceneSwitchNames().end());
    names.insert(gpuSwitchNames().begin(), gpuSwitchNames().end());
    return names;
}

const char* renderOptionsHelp() {
    return R"(rendering:
  --mode NAME            flat, vertex, fragment (default), bump, normalmap-object, normalmap-tangent,
                         debug-normal, debug-tangent, debug-bitangent, debug-handedness, debug-uv,
                         debug-normalmap-texel, debug-height, raytrace (Whitted: shadows, mirror bounces),
                         pathtrace (Monte Carlo global illumination); beyond the lecture: parallax,
                         parallax-steep, parallax-occlusion, debug-parallax-shadow
  --brdf NAME            blinn-phong, cook-torrance (default: cook-torrance, the glTF BRDF, for glTF files;
                         blinn-phong for the procedural scenes)
  --variant NAME         a wrong way the lecture warns about, to measure it: none (default),
                         normalize-per-vertex, no-fragment-normalize (fragment, bump, normalmap-*),
                         srgb-normalmap (normalmap-*), flip-green, ignore-handedness (bump, normalmap-*,
                         parallax-*), no-shadows, ignore-normalmap (raytrace), ambient-twice, frozen-sequence
                         (pathtrace); no-offset-limit (parallax), fixed-low-steps (parallax-steep,
                         parallax-occlusion), no-self-shadow (parallax-occlusion)
                         unrotated-normal-frame (normalmap-*, parallax-*: a glTF normal texture under
                         KHR_texture_transform read in the untransformed frame); renormalised-mips
                         (normalmap-*, parallax-*: the normal map's mips renormalised, which hides the
                         normals' spread from --specular-aa toksvig)
  --pom-steps MIN,MAX    parallax-steep/-occlusion layers head-on and at grazing angles (default 8,32)
  --blend-order ORDER    back-to-front (default: glTF alphaMode BLEND objects after the opaque ones, farthest
                         first) or file (the wrong way: in the file's order)
  --specular-aa METHOD   widen the specular lobe by the spread of the normals a pixel covers, in the lit
                         normal-mapped modes: none (default), toksvig (the mip-filtered normal's length, Toksvig
                         2005), kaplanyan (the normal's screen-space derivatives, Tokuyoshi & Kaplanyan 2019)
  --bounces N            raytrace: mirror bounces after the primary hit, 0-16 (default 2)
  --samples N            pathtrace: paths per pixel (default 16); the same N gives the same bytes
  --seed N               pathtrace: another seed, another random sequence per pixel (default 0)
  --all-modes            render every mode x BRDF into one labelled contact sheet
  --size WxH             image size, or each cell's size with --all-modes (default 512x512; sheet 256x256)
  --msaa N               1 (default) or 4 samples per pixel
  -o, --output FILE      the image to write
)";
}

render::ParallaxSteps parallaxStepsFlag(const Args& args) {
    render::ParallaxSteps steps;
    auto text = args.get("pom-steps");
    if (!text) return steps;
    auto comma = text->find(',');
    try {
        std::size_t usedMin = 0, usedMax = 0;
        if (comma == std::string::npos) throw std::invalid_argument("no comma");
        steps.min = std::stoi(text->substr(0, comma), &usedMin);
        steps.max = std::stoi(text->substr(comma + 1), &usedMax);
        if (usedMin != comma || usedMax != text->size() - comma - 1) throw std::invalid_argument("trailing");
    } catch (const std::logic_error&) {
        throw UsageError("--pom-steps expects MIN,MAX (whole numbers), got '" + *text + "'");
    }
    if (steps.min < 1 || steps.max < steps.min || steps.max > 256)
        throw UsageError("--pom-steps " + *text + ": need 1 <= MIN <= MAX <= 256");
    return steps;
}

render::SpecularAa specularAaFlag(const Args& args) {
    return render::parseSpecularAa(args.getChoice("specular-aa", "none", render::specularAaNames()));
}

std::vector<std::string> expandShortOptions(std::vector<std::string> args) {
    for (auto& a : args)
        if (a == "-o") a = "--output";
    return args;
}

const std::vector<std::string>& renderFileOptionNames() { return sceneFileOptionNames(); }

RenderRequest parseRenderRequest(const Args& args, bool modesChangeLive, AssetCache* assets) {
    if (!args.positionals().empty()) throw UsageError("unexpected argument '" + args.positionals()[0] + "'");
    RenderRequest request;
    request.allModes = args.flag("all-modes");
    render::DrawSettings& settings = request.settings;
    settings.mode = args.getChoice("mode", "fragment", render::modeNames());
    // glTF materials are metallic-roughness: a file is shaded with the glTF BRDF unless asked otherwise.
    const bool gltfScene = isGltfPath(args.get("scene", "sphere"));
    settings.brdf = render::parseBrdf(
        args.getChoice("brdf", gltfScene ? "cook-torrance" : "blinn-phong", render::brdfNames()));
    settings.variant = args.getChoice("variant", "none", render::variantNames());
    settings.pomSteps = parallaxStepsFlag(args);
    settings.sortBlended = args.getChoice("blend-order", "back-to-front", {"back-to-front", "file"}) == "back-to-front";
    settings.specularAa = specularAaFlag(args);
    try {
        render::findVariant(settings.variant, settings.mode);
    } catch (const Error& e) {
        throw UsageError(e.what()); // a variant for another mode is a usage error
    }
    settings.bounces = args.getInt("bounces", 2, 0, 16);
    settings.samples = args.getInt("samples", 16, 1, 1 << 16);
    settings.seed = args.getInt("seed", 0, 0, 1 << 30);
    request.size = args.getSize("size", request.allModes ? glm::ivec2(256, 256) : glm::ivec2(512, 512), 1 << 16);
    int msaa = args.getInt("msaa", 1, 1, 4);
    if (msaa != 1 && msaa != 4) throw UsageError("--msaa must be 1 or 4");
    request.samples = msaa == 4 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
    const render::ModeInfo& mode = render::findMode(settings.mode);
    SceneReads reads; // every texture: the contact sheet draws every mode and BRDF, the viewer may switch
    reads.textures = request.allModes || mode.needsUvs;
    if (!request.allModes && !modesChangeLive) {
        reads.normalMaps = mode.samplesNormalMap;
        reads.metallicRoughness = mode.lit && settings.brdf == Brdf::CookTorrance;
    }
    request.scene = buildScene(args, reads, float(request.size.x) / float(request.size.y), assets);
    if (auto output = args.get("output")) request.output = *output;
    return request;
}

} // namespace wrinkle::request
