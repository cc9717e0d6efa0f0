// `wrinkle render`: one scene, one mode (or every mode on a contact sheet), headless, to an image file.
#include <cstdio>

#include "request/args.h"
#include "app/commands.h"
#include "request/gpu_session.h"
#include "request/render_request.h"
#include "request/scene_builder.h"
#include "io/contact_sheet.h"
#include "io/image_io.h"

namespace wrinkle::app {

using namespace request; // the flags, the scene they describe and the session they open

namespace {
constexpr const char* kRenderHelp = R"(usage: wrinkle render [options] -o OUTPUT

Renders a scene headless (lavapipe or any Vulkan 1.3 device) and writes it by extension:
.png/.tif (8-bit sRGB) or .exr (linear half float).
)";

Image8 contactSheet(render::RenderSession& session, glm::ivec2 cell, VkSampleCountFlagBits samples,
                    const render::Scene& scene, const render::DrawSettings& requested) {
    std::vector<io::LabelledImage> cells;
    for (const auto& mode : render::modes()) {
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            if (!mode.lit && brdf == Brdf::CookTorrance) continue; // the BRDF does not show
            std::string label = mode.name + (mode.lit ? " / " + render::brdfName(brdf) : "");
            render::DrawSettings settings = requested; // the ray tracers' --bounces, --samples and --seed
            settings.mode = mode.name;
            settings.brdf = brdf;
            settings.variant = "none";
            cells.push_back({label, session.render(scene, settings, cell.x, cell.y, samples)});
        }
    }
    // Beyond the lecture: the lecture's tangent-space mode with each specular anti-aliasing method.
    for (render::SpecularAa method : {render::SpecularAa::Toksvig, render::SpecularAa::Kaplanyan})
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            render::DrawSettings settings = requested;
            settings.mode = "normalmap-tangent";
            settings.brdf = brdf;
            settings.variant = "none";
            settings.specularAa = method;
            cells.push_back({"nm-tangent " + render::specularAaName(method) + " / " + render::brdfName(brdf),
                             session.render(scene, settings, cell.x, cell.y, samples)});
        }
    return io::composeContactSheet(cells, 4);
}
} // namespace

int runRender(const std::vector<std::string>& rawArgs) {
    auto argv = expandShortOptions(rawArgs);
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::printf("%s\n%s\n%s\n%s", kRenderHelp, renderOptionsHelp(), sceneOptionsHelp(), gpuOptionsHelp());
            return 0;
        }
    Args args(argv, renderSwitchNames(), renderOptionNames());
    RenderRequest request = parseRenderRequest(args);
    if (!request.output) throw UsageError("no output file: give -o FILE");
    const std::filesystem::path& path = *request.output;
    std::string ext = path.extension().string();
    bool linear = ext == ".exr" || ext == ".EXR";
    if (request.allModes && linear) throw UsageError("--all-modes writes an 8-bit sheet: use .png or .tif");

    auto session = openRenderSession(args);
    std::string what = request.settings.mode + ", " + render::brdfName(request.settings.brdf);
    int w = request.size.x, h = request.size.y;
    if (request.allModes) {
        io::writeImage(path,
                       contactSheet(*session, request.size, request.samples, request.scene, request.settings));
        what = "contact sheet of every mode";
    } else if (linear) {
        io::writeImage(path, session->renderLinear(request.scene, request.settings, w, h, request.samples));
    } else {
        io::writeImage(path, session->render(request.scene, request.settings, w, h, request.samples));
    }
    if (int status = validationExitStatus(*session, "render")) return status;
    std::printf("wrote %s (%dx%d, %s, on %s)\n", path.string().c_str(), w, h, what.c_str(), session->deviceName().c_str());
    return 0;
}

} // namespace wrinkle::app
