// `wrinkle view`: the interactive viewer. The same renderer and draw code as `render`; only the target
// differs (a swapchain image instead of an offscreen one).
#include <chrono>
#include <cstdio>
#include <fstream>

#include "app/args.h"
#include "app/commands.h"
#include "app/gpu_session.h"
#include "app/render_request.h"
#include "app/scene_builder.h"
#include "app/shader_watcher.h"
#include "app/viewer_controls.h"
#include "app/viewer_window.h"
#include "core/error.h"
#include "gpu/swapchain.h"
#include "io/image_io.h"
#include "shading_constants.h"

namespace wrinkle::app {

namespace {
constexpr const char* kViewHelp = R"(usage: wrinkle view [options]

Opens a window (GLFW; under Xvfb too) and draws the scene live. Takes every `render` flag; --size is the
window size (default 960x720). Press F1 in the window for the key map.

scripted runs:
  --frames N             draw N frames, then exit (default 0: until the window closes)
  --screenshot FILE      write the last frame to FILE (PNG) when exiting
  --dt SECONDS           fixed timestep of the light's animation per frame (default: wall-clock time)
  --animate-light        start with the light turning (key L toggles it)
  --present-mode NAME    fifo (default), mailbox, immediate
  --control FILE         read commands appended to FILE, one per line, and print "wrinkle view: done LINE"
                         after each: screenshot PATH | reload | resize W H | mode NAME | brdf NAME |
                         variant NAME | frames N (draw N more, then say done) | quit
)";

VkPresentModeKHR presentMode(const std::string& name) {
    if (name == "mailbox") return VK_PRESENT_MODE_MAILBOX_KHR;
    if (name == "immediate") return VK_PRESENT_MODE_IMMEDIATE_KHR;
    return VK_PRESENT_MODE_FIFO_KHR;
}

void say(const std::string& line) {
    std::printf("wrinkle view: %s\n", line.c_str());
    std::fflush(stdout);
}

// Commands appended to a file: the scripted hand on the controls, for tests and automation.
class ControlFile {
  public:
    explicit ControlFile(std::filesystem::path path) : path_(std::move(path)) {}
    std::vector<std::string> newLines() {
        std::vector<std::string> lines;
        std::ifstream in(path_, std::ios::binary);
        if (!in) return lines;
        in.seekg(std::streamoff(offset_));
        std::string pending;
        for (char c; in.get(c);) {
            pending += c;
            if (c == '\n') {
                offset_ += pending.size();
                pending.pop_back();
                if (!pending.empty()) lines.push_back(pending);
                pending.clear();
            }
        }
        return lines;
    }

  private:
    std::filesystem::path path_;
    std::size_t offset_ = 0;
};

void bounds(const render::Scene& scene, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(1e30f), hi = glm::vec3(-1e30f);
    for (const auto& object : scene.objects)
        for (const auto& v : object.mesh->vertices) {
            glm::vec3 p = glm::vec3(object.model * glm::vec4(v.position, 1.0f));
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
}
} // namespace

int runView(const std::vector<std::string>& rawArgs) {
    auto argv = expandShortOptions(rawArgs);
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::printf("%s\n%s\n%s\n%s\n%s", kViewHelp, viewerKeyMap(), renderOptionsHelp(), sceneOptionsHelp(),
                        gpuOptionsHelp());
            return 0;
        }
    auto options = renderOptionNames();
    options.insert({"frames", "screenshot", "dt", "present-mode", "control"});
    auto switches = renderSwitchNames();
    switches.insert("animate-light");
    Args args(argv, switches, options);
    if (!args.has("size")) argv.insert(argv.end(), {"--size", "960x720"});
    Args sized(argv, switches, options);
    RenderRequest request = parseRenderRequest(sized);
    int frames = args.getInt("frames", 0, 0, 100000000);
    float dt = args.getFloat("dt", 0.0f);
    VkPresentModeKHR mode = presentMode(args.getChoice("present-mode", "fifo", {"fifo", "mailbox", "immediate"}));
    std::optional<ControlFile> control;
    if (auto path = args.get("control")) control.emplace(*path);

    ViewerWindow window(request.size.x, request.size.y, "wrinkle");
    GpuSession session = openGpuSession(args, ViewerWindow::requiredInstanceExtensions(), true);
    gpu::Swapchain swapchain(*session.context, window.createSurface(session.context->instance()),
                             window.framebufferSize(), mode);
    ShaderWatcher watcher(session.compiler->shaderDir());

    render::Scene& scene = request.scene;
    ViewerState state;
    state.settings = request.settings;
    state.initialCamera = scene.camera;
    state.initialLight = scene.light.position;
    state.animateLight = args.flag("animate-light");
    bounds(scene, state.boundsLo, state.boundsHi);
    std::string sceneName = args.get("scene", "sphere");
    const float clear[4] = {float(WRINKLE_BACKGROUND_R), float(WRINKLE_BACKGROUND_G), float(WRINKLE_BACKGROUND_B), 1.0f};

    int drawn = 0, framesUntilDone = -1;
    std::string pendingDone;
    double smoothedMs = 0.0;
    auto last = std::chrono::steady_clock::now();
    std::optional<std::filesystem::path> screenshotPath;
    while (!window.shouldClose() && !state.quit && (frames == 0 || drawn < frames)) {
        FrameInput input = window.poll();
        VkExtent2D extent = window.framebufferSize();
        applyInput(input, state, scene, float(extent.width) / float(std::max(1u, extent.height)));
        if (control)
            for (const auto& line : control->newLines()) {
                std::istringstream words(line);
                std::string verb, a, b;
                words >> verb >> a >> b;
                if (verb == "screenshot") screenshotPath = a, state.screenshot = true;
                else if (verb == "reload") state.reload = true;
                else if (verb == "resize") window.resize(std::stoi(a), std::stoi(b));
                else if (verb == "mode") state.settings.mode = a;
                else if (verb == "brdf") state.settings.brdf = render::parseBrdf(a);
                else if (verb == "variant") state.settings.variant = a;
                else if (verb == "quit") state.quit = true;
                if (verb == "frames") framesUntilDone = std::stoi(a), pendingDone = line;
                else if (verb != "screenshot") say("done " + line);
                else pendingDone = line;
            }
        if (state.reload || watcher.changed()) {
            state.reload = false;
            if (auto error = session.renderer->reloadShaders()) say("shader error, still drawing the last good shaders:\n" + *error);
            else say("shaders reloaded");
        }
        auto now = std::chrono::steady_clock::now();
        float elapsed = std::chrono::duration<float>(now - last).count();
        last = now;
        advanceLight(state, scene, dt > 0.0f ? dt : elapsed);

        Image8 shot;
        bool wantShot = state.screenshot || (frames != 0 && drawn + 1 == frames && args.has("screenshot"));
        bool presented = false;
        try {
            presented = swapchain.drawFrame(extent, clear, [&](VkCommandBuffer cmd, uint32_t slot) {
                float aspect = float(swapchain.extent().width) / float(swapchain.extent().height);
                session.renderer->recordDraws(cmd, swapchain.format(), VK_SAMPLE_COUNT_1_BIT, aspect, scene,
                                              state.settings, slot);
            }, wantShot ? &shot : nullptr);
        } catch (const Error& e) {
            // A mode whose shaders do not compile right now: say so and go back to the last mode that drew.
            say(std::string("cannot draw ") + state.settings.mode + ": " + e.what());
            state.settings = request.settings;
            continue;
        }
        if (!presented) continue; // resized or minimised: the swapchain was recreated, draw again
        ++drawn;
        request.settings = state.settings; // the last settings that drew
        smoothedMs = smoothedMs == 0.0 ? elapsed * 1e3 : smoothedMs * 0.9 + elapsed * 1e3 * 0.1;
        if (drawn % 15 == 0) window.setTitle(viewerTitle(sceneName, state, smoothedMs));
        if (wantShot) {
            std::filesystem::path path = screenshotPath ? *screenshotPath
                                         : args.has("screenshot") ? std::filesystem::path(*args.get("screenshot"))
                                                                  : std::filesystem::path("wrinkle-screenshot.png");
            io::writeImage(path, shot);
            state.screenshot = false;
            screenshotPath.reset();
            if (!pendingDone.empty() && framesUntilDone < 0) say("done " + pendingDone), pendingDone.clear();
            else say("screenshot " + path.string());
        }
        if (framesUntilDone > 0 && --framesUntilDone == 0) say("done " + pendingDone), pendingDone.clear(), framesUntilDone = -1;
    }
    say("drew " + std::to_string(drawn) + " frames, " + std::to_string(swapchain.recreations()) +
        " swapchain re-creations");
    if (session.validationMessages() > 0) {
        std::fprintf(stderr, "wrinkle view: %d validation message(s)\n", session.validationMessages());
        return 1;
    }
    return 0;
}

} // namespace wrinkle::app
