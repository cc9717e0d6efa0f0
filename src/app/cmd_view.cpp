// `wrinkle view`: the interactive viewer's command line. The same renderer and draw code as `render`; only
// the target differs (a swapchain image instead of an offscreen one). The loop lives in src/viewer.
#include <cstdio>

#include "request/args.h"
#include "app/commands.h"
#include "request/gpu_session.h"
#include "request/render_request.h"
#include "request/scene_builder.h"
#include "core/procedural_textures.h"
#include "viewer/control_file.h"
#include "viewer/viewer_controls.h"
#include "viewer/viewer_loop.h"
#include "viewer/viewer_window.h"

namespace wrinkle::app {

using namespace request; // the flags, the scene they describe and the session they open

namespace {
constexpr const char* kViewHelp = R"(usage: wrinkle view [options]

Opens a window (GLFW; under Xvfb too) and draws the scene live. Takes every `render` flag; --size is the
window size (default 960x720). Press F1 in the window for the key map.

on-screen UI (Dear ImGui; key U shows or hides it):
  --no-ui                start with the panels hidden
  --screenshot-ui        screenshots show the panels and the split's divider (default: the scene alone)
  --ui-scale S           the panels' scale (default: the screen's content scale, for HiDPI)

scripted runs:
  --frames N             draw N frames, then exit (default 0: until the window closes)
  --screenshot FILE      write the last frame to FILE (PNG) when exiting
  --dt SECONDS           fixed timestep of the light's animation per frame (default: wall-clock time)
  --animate-light        start with the light turning (key L toggles it)
  --present-mode NAME    fifo (default), mailbox, immediate
)";

VkPresentModeKHR presentMode(const std::string& name) {
    if (name == "mailbox") return VK_PRESENT_MODE_MAILBOX_KHR;
    if (name == "immediate") return VK_PRESENT_MODE_IMMEDIATE_KHR;
    return VK_PRESENT_MODE_FIFO_KHR;
}

// The command line with each (flag, value) set: an earlier "--flag value" is replaced, else appended.
std::vector<std::string> withFlags(std::vector<std::string> argv,
                                   const std::vector<std::pair<std::string, std::string>>& flags) {
    for (const auto& [name, value] : flags) {
        std::string flag = "--" + name;
        for (std::size_t i = 0; i < argv.size();)
            if (argv[i] == flag && i + 1 < argv.size()) argv.erase(argv.begin() + long(i), argv.begin() + long(i) + 2);
            else ++i;
        argv.insert(argv.end(), {flag, value});
    }
    return argv;
}
} // namespace

int runView(const std::vector<std::string>& rawArgs) {
    auto argv = expandShortOptions(rawArgs);
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::printf("%s%s\n%s\n%s\n%s\n%s", kViewHelp, viewer::controlFileHelp(), viewer::viewerKeyMap(),
                        renderOptionsHelp(), sceneOptionsHelp(), gpuOptionsHelp());
            return 0;
        }
    auto options = renderOptionNames();
    options.insert({"frames", "screenshot", "dt", "present-mode", "control", "ui-scale"});
    auto switches = renderSwitchNames();
    switches.insert({"animate-light", "no-ui", "screenshot-ui"});
    if (!Args(argv, switches, options).has("size")) argv.insert(argv.end(), {"--size", "960x720"});
    Args args(argv, switches, options);
    RenderRequest request = parseRenderRequest(args, true);

    viewer::ViewerOptions view;
    view.scene = request.scene;
    view.settings = request.settings;
    view.sceneName = args.get("scene", "sphere");
    view.frames = args.getInt("frames", 0, 0, 100000000);
    view.dt = args.getFloat("dt", 0.0f);
    view.animateLight = args.flag("animate-light");
    view.ui = !args.flag("no-ui");
    view.screenshotUi = args.flag("screenshot-ui");
    view.uiScale = args.getFloat("ui-scale", 0.0f);
    if (args.has("ui-scale") && !(view.uiScale >= 0.5f && view.uiScale <= 4.0f))
        throw UsageError("--ui-scale must be in [0.5, 4]");
    view.sceneChoices = proceduralSceneNames();
    view.textureChoices = patternNames();
    view.textureChoices.emplace_back("none");
    view.presentMode = presentMode(args.getChoice("present-mode", "fifo", {"fifo", "mailbox", "immediate"}));
    if (auto path = args.get("control")) view.control = *path;
    if (auto path = args.get("screenshot")) view.exitScreenshot = *path;
    view.rebuild = [argv, switches, options](const std::vector<std::pair<std::string, std::string>>& flags) {
        Args changed(withFlags(argv, flags), switches, options);
        return parseRenderRequest(changed, true).scene;
    };

    viewer::ViewerWindow window(request.size.x, request.size.y, "wrinkle");
    auto session = openRenderSession(args, viewer::ViewerWindow::requiredInstanceExtensions(), true);
    int status = 0;
    {
        viewer::ViewerLoop loop(window, *session, std::move(view));
        status = loop.run();
    }
    // Tearing the loop down (timers, UI buffers, swapchain) is validated too.
    if (status == 0 && session->validationMessages() > 0) {
        std::fprintf(stderr, "wrinkle view: %d validation message(s) at exit\n", session->validationMessages());
        status = 1;
    }
    return status;
}

} // namespace wrinkle::app
