// `wrinkle render`: one scene, one mode, headless, to an image file.
#include <cstdio>
#include <set>

#include "app/args.h"
#include "app/commands.h"
#include "app/gpu_session.h"
#include "app/scene_builder.h"
#include "core/error.h"
#include "gpu/render_target.h"
#include "io/contact_sheet.h"
#include "io/image_io.h"

namespace wrinkle::app {

namespace {
constexpr const char* kRenderHelp = R"(usage: wrinkle render [options] -o OUTPUT

Renders a scene headless (lavapipe or any Vulkan 1.3 device) and writes it by extension:
.png/.tif (8-bit sRGB) or .exr (linear half float).

rendering:
  --mode NAME            flat, vertex, fragment (default), bump, normalmap-object, normalmap-tangent,
                         debug-normal, debug-tangent, debug-bitangent, debug-handedness, debug-uv,
                         debug-normalmap-texel, debug-height
  --brdf NAME            blinn-phong (default), cook-torrance
  --variant NAME         a wrong way the lecture warns about, to measure it: none (default),
                         normalize-per-vertex, no-fragment-normalize (fragment, bump, normalmap-*),
                         srgb-normalmap (normalmap-*), flip-green, ignore-handedness (bump, normalmap-*)
  --all-modes            render every mode x BRDF into one labelled contact sheet
  --size WxH             image size, or each cell's size with --all-modes (default 512x512; sheet 256x256)
  --msaa N               1 (default) or 4 samples per pixel
  -o, --output FILE      the image to write (required)
)";

std::vector<std::string> withLongOutput(std::vector<std::string> args) {
    for (auto& a : args)
        if (a == "-o") a = "--output";
    return args;
}

std::set<std::string> optionSet(std::initializer_list<std::vector<std::string>> lists,
                                std::initializer_list<std::string> extra) {
    std::set<std::string> out(extra);
    for (const auto& l : lists) out.insert(l.begin(), l.end());
    return out;
}
} // namespace

int runRender(const std::vector<std::string>& rawArgs) {
    auto argv = withLongOutput(rawArgs);
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::printf("%s\n%s\n%s", kRenderHelp, sceneOptionsHelp(), gpuOptionsHelp());
            return 0;
        }
    Args args(argv, optionSet({gpuSwitchNames()}, {"all-modes"}),
              optionSet({sceneOptionNames(), gpuOptionNames()}, {"mode", "brdf", "variant", "size", "msaa", "output"}));
    if (!args.positionals().empty()) throw UsageError("unexpected argument '" + args.positionals()[0] + "'");
    auto output = args.get("output");
    if (!output) throw UsageError("no output file: give -o FILE");

    bool sheet = args.flag("all-modes");
    render::DrawSettings settings;
    settings.mode = args.getChoice("mode", "fragment", render::modeNames());
    settings.brdf = render::parseBrdf(args.getChoice("brdf", "blinn-phong", render::brdfNames()));
    settings.variant = args.getChoice("variant", "none", render::variantNames());
    try {
        render::findVariant(settings.variant, settings.mode);
    } catch (const Error& e) {
        throw UsageError(e.what()); // a variant for another mode is a usage error
    }
    glm::ivec2 size = args.getSize("size", sheet ? glm::ivec2(256, 256) : glm::ivec2(512, 512), 1 << 16);
    int msaa = args.getInt("msaa", 1, 1, 4);
    if (msaa != 1 && msaa != 4) throw UsageError("--msaa must be 1 or 4");
    render::Scene scene = buildScene(args, sheet || render::findMode(settings.mode).needsUvs);

    std::filesystem::path path(*output);
    std::string ext = path.extension().string();
    bool linear = ext == ".exr" || ext == ".EXR";
    if (sheet && linear) throw UsageError("--all-modes writes an 8-bit sheet: use .png or .tif");

    GpuSession session = openGpuSession(args);
    gpu::TargetDesc desc{uint32_t(size.x), uint32_t(size.y),
                         linear ? gpu::ColorEncoding::LinearHalf : gpu::ColorEncoding::Srgb8,
                         msaa == 4 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT};
    gpu::RenderTarget target(*session.context, desc);
    if (sheet) {
        std::vector<io::LabelledImage> cells;
        for (const auto& mode : render::modes()) {
            for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
                if (!mode.lit && brdf == Brdf::CookTorrance) continue; // the BRDF does not show
                std::string label = mode.name + (mode.lit ? " / " + render::brdfName(brdf) : "");
                cells.push_back({label, session.renderer->render(target, scene, {mode.name, brdf, "none"})});
            }
        }
        io::writeImage(path, io::composeContactSheet(cells, 4));
        settings.mode = std::to_string(cells.size()) + " modes";
    } else if (linear) {
        io::writeImage(path, session.renderer->renderLinear(target, scene, settings));
    } else {
        io::writeImage(path, session.renderer->render(target, scene, settings));
    }

    if (session.validationMessages() > 0) {
        std::fprintf(stderr, "wrinkle render: %d validation message(s)\n", session.validationMessages());
        return 1;
    }
    std::printf("wrote %s (%dx%d, mode %s, %s, on %s)\n", path.string().c_str(), size.x, size.y,
                settings.mode.c_str(), render::brdfName(settings.brdf).c_str(), session.context->deviceName().c_str());
    return 0;
}

} // namespace wrinkle::app
