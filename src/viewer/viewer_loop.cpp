#include "viewer/viewer_loop.h"

#include <cstdio>

#include "core/error.h"
#include "io/image_io.h"
#include "render/split_draws.h"
#include "shading_constants.h"

namespace wrinkle::viewer {

namespace {
constexpr VkSampleCountFlagBits kSamples = VK_SAMPLE_COUNT_1_BIT;
constexpr float kDividerColor[4] = {1.0f, 1.0f, 1.0f, 1.0f};
constexpr uint32_t kDividerWidth = 2;

void sceneBounds(const render::Scene& scene, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(1e30f), hi = glm::vec3(-1e30f);
    for (const auto& object : scene.objects)
        for (const auto& v : object.mesh->vertices) {
            glm::vec3 p = glm::vec3(object.model * glm::vec4(v.position, 1.0f));
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
}
} // namespace

void say(const std::string& text) {
    std::printf("wrinkle view: %s\n", text.c_str());
    std::fflush(stdout);
}

ViewerLoop::ViewerLoop(ViewerWindow& window, render::RenderSession& session, ViewerOptions options)
    : window_(window), session_(session), options_(std::move(options)), watcher_(session.compiler().shaderDir()) {
    swapchain_ = session.createSwapchain(window.createSurface(session.context().instance()), window.framebufferSize(),
                                         options_.presentMode);
    if (options_.control) control_.emplace(*options_.control);
    state_.settings = good_ = options_.settings;
    state_.settings.progressive = good_.progressive = true; // the path tracer refines while the view holds still
    state_.initialCamera = options_.scene.camera;
    state_.initialLight = options_.scene.light.position;
    state_.animateLight = options_.animateLight;
    sceneBounds(options_.scene, state_.boundsLo, state_.boundsHi);
    sceneTextured_ = render::findMode(good_.mode).needsUvs;
    player_.adopt(options_.scene);
    if (player_.advance(0.0f)) player_.poseInto(options_.scene);
    // The first state must prepare, or there is nothing to draw: its error ends the command (exit 1).
    session_.renderer().prepare(options_.scene, good_, swapchain_->format(), kSamples);
}

int ViewerLoop::run() {
    auto last = std::chrono::steady_clock::now();
    while (!window_.shouldClose() && !state_.quit && (options_.frames == 0 || drawn_ < options_.frames)) {
        FrameInput input = window_.poll();
        VkExtent2D extent = window_.framebufferSize();
        applyInput(input, state_, options_.scene, float(extent.width) / float(std::max(1u, extent.height)));
        for (int key : input.keysPressed) player_.onKey(key);
        handleControl();
        reloadShadersIfAsked();
        prepareRequested(); // keys change the request too: what does not prepare is reported and dropped
        auto now = std::chrono::steady_clock::now();
        float elapsed = std::chrono::duration<float>(now - last).count();
        last = now;
        advanceLight(state_, options_.scene, options_.dt > 0.0f ? options_.dt : elapsed);
        updateSplitDifference(false);
        poseIfPlaying(options_.dt > 0.0f ? options_.dt : elapsed);
        drawOneFrame(extent, elapsed);
    }
    say("drew " + std::to_string(drawn_) + " frames, " + std::to_string(swapchain_->recreations()) +
        " swapchain re-creations");
    if (session_.validationMessages() > 0) {
        std::fprintf(stderr, "wrinkle view: %d validation message(s)\n", session_.validationMessages());
        return 1;
    }
    return 0;
}

void ViewerLoop::handleControl() {
    if (!control_) return;
    for (const std::string& line : control_->newLines()) {
        auto parsed = parseControlLine(line);
        if (auto* reason = std::get_if<std::string>(&parsed)) {
            say("cannot do '" + line + "': " + *reason);
            say("done " + line);
            continue;
        }
        apply(std::get<ControlCommand>(parsed), line);
    }
}

void ViewerLoop::apply(const ControlCommand& command, const std::string& line) {
    const std::string& verb = command.verb;
    if (verb == "screenshot") {
        screenshotPath_ = command.args[0];
        screenshotLine_ = line;
        state_.screenshot = true;
        return; // "done" once the picture is written
    }
    if (verb == "frames") {
        framesUntilDone_ = command.numbers[0];
        framesLine_ = line;
        return;
    }
    if (verb == "reload") state_.reload = true;
    if (verb == "resize") window_.resize(command.numbers[0], command.numbers[1]);
    if (verb == "quit") state_.quit = true;
    if (verb == "mode") state_.settings.mode = command.args[0];
    if (verb == "variant") state_.settings.variant = command.args[0];
    if (verb == "brdf") {
        try {
            state_.settings.brdf = render::parseBrdf(command.args[0]);
        } catch (const Error& e) {
            say(std::string("cannot use that BRDF: ") + e.what());
        }
    }
    if (verb == "set") setSceneFlag(command.args[0], command.args[1]);
    if (verb == "split") applySplit(command);
    if (verb == "split-at") {
        state_.split.at = float(command.fraction);
        say("split at " + command.args[0]);
    }
    if (verb == "animation" || verb == "time" || verb == "play" || verb == "pause" || verb == "speed")
        if (auto why = player_.command(verb, command.args.empty() ? "" : command.args[0]))
            say("cannot do '" + line + "': " + *why);
    if (verb == "mode" || verb == "variant" || verb == "brdf") prepareRequested(); // its error before "done"
    say("done " + line);
}

void ViewerLoop::applySplit(const ControlCommand& command) {
    auto parsed = parseSplit(command.args, state_.split);
    if (auto* reason = std::get_if<std::string>(&parsed)) {
        say("cannot split: " + *reason);
        return;
    }
    state_.split = std::get<SplitView>(parsed);
    if (!prepareRequested() || !state_.split.on()) {
        if (!state_.split.on()) say("split off");
        return;
    }
    updateSplitDifference(true);
    char number[64];
    std::snprintf(number, sizeof number, "%.6f", difference_.value().value_or(-1.0));
    say("split " + describeSides(good_, rightSettings(good_, goodSplit_)) + ", mean difference " + number);
}

void ViewerLoop::updateSplitDifference(bool now) {
    if (!goodSplit_.on()) return difference_.reset();
    VkExtent2D extent = swapchain_->extent();
    try {
        difference_.update(session_, options_.scene, good_, rightSettings(good_, goodSplit_), extent.width,
                           extent.height, now);
    } catch (const std::exception& e) {
        say(std::string("cannot measure the split's difference: ") + e.what());
        difference_.reset();
    }
}

void ViewerLoop::setSceneFlag(const std::string& option, const std::string& value) {
    auto flags = sceneFlags_;
    std::erase_if(flags, [&](const auto& flag) { return flag.first == option; });
    flags.emplace_back(option, value);
    try {
        if (!rebuildScene(flags, option != "scene")) return;
        sceneFlags_ = std::move(flags);
        say("set --" + option + " " + value);
    } catch (const std::exception& e) {
        say("cannot set --" + option + " " + value + ": " + e.what() + " (still drawing the last scene)");
    }
}

bool ViewerLoop::rebuildScene(const std::vector<std::pair<std::string, std::string>>& flags, bool keepView) {
    if (!options_.rebuild) {
        say("cannot change the scene: this viewer has no scene source");
        return false;
    }
    auto withMode = flags;
    withMode.emplace_back("mode", sceneMode()); // the scene `render --mode` builds for this mode
    render::Scene scene = options_.rebuild(withMode);
    prepareSides(scene);
    if (keepView) { // the same scene with other inputs: keep the view and the light
        scene.camera = options_.scene.camera;
        scene.light = options_.scene.light;
    } else {
        state_.initialCamera = scene.camera;
        state_.initialLight = scene.light.position;
    }
    options_.scene = std::move(scene);
    player_.adopt(options_.scene);
    good_ = state_.settings;
    goodSplit_ = state_.split;
    sceneTextured_ = render::findMode(sceneMode()).needsUvs;
    sceneBounds(options_.scene, state_.boundsLo, state_.boundsHi);
    session_.renderer().releaseUnusedMeshes();
    return true;
}

std::string ViewerLoop::sceneMode() const {
    if (render::findMode(state_.settings.mode).needsUvs || !state_.split.on()) return state_.settings.mode;
    std::string right = rightSettings(state_.settings, state_.split).mode;
    return render::findMode(right).needsUvs ? right : state_.settings.mode;
}

void ViewerLoop::prepareSides(const render::Scene& scene) {
    session_.renderer().prepare(scene, state_.settings, swapchain_->format(), kSamples);
    if (!state_.split.on()) return;
    try {
        session_.renderer().prepare(scene, rightSettings(state_.settings, state_.split), swapchain_->format(),
                                    kSamples);
    } catch (const std::exception& e) {
        throw Error(std::string("the split's right side: ") + e.what());
    }
}

void ViewerLoop::poseIfPlaying(float dt) {
    if (!player_.advance(dt)) return;
    try {
        player_.poseInto(options_.scene);
        prepareSides(options_.scene);              // the new meshes
        session_.renderer().releaseUnusedMeshes(); // the last pose's (after the frames that read them)
    } catch (const std::exception& e) {
        say(std::string("cannot pose the animation: ") + e.what());
        player_.command("pause", "");
    }
}

bool ViewerLoop::prepareRequested() {
    try {
        bool changed = state_.settings.mode != good_.mode || !state_.split.sameSides(goodSplit_);
        if (changed && render::findMode(sceneMode()).needsUvs != sceneTextured_) return rebuildScene(sceneFlags_, true);
        prepareSides(options_.scene);
        good_ = state_.settings;
        goodSplit_ = state_.split;
        return true;
    } catch (const std::exception& e) {
        std::string side = state_.split.sameSides(goodSplit_) ? state_.settings.mode : "the split";
        say("cannot draw " + side + ": " + e.what() + " (still drawing " + good_.mode +
            (goodSplit_.on() ? " split" : "") + ")");
        state_.settings = good_;
        float at = state_.split.at;
        state_.split = goodSplit_;
        state_.split.at = at;
        return false;
    }
}

void ViewerLoop::reloadShadersIfAsked() {
    if (!state_.reload && !watcher_.changed()) return;
    state_.reload = false;
    if (auto error = session_.renderer().reloadShaders())
        say("shader error, still drawing the last good shaders:\n" + *error);
    else
        say("shaders reloaded");
}

gpu::Swapchain::Passes ViewerLoop::framePasses() {
    gpu::Swapchain::Passes passes;
    render::DrawSettings right = rightSettings(good_, goodSplit_);
    // The ray tracers trace before the rendering begins (one traced image: the left side's, or else the right's).
    passes.beforeRendering = [this, right](VkCommandBuffer cmd, uint32_t slot) {
        const render::DrawSettings& traced = render::findMode(good_.mode).traced || !goodSplit_.on() ? good_ : right;
        session_.renderer().recordBeforeRendering(cmd, swapchain_->extent(), options_.scene, traced, slot);
    };
    passes.scene = [this, right](VkCommandBuffer cmd, uint32_t slot) {
        VkExtent2D size = swapchain_->extent();
        uint32_t divider = goodSplit_.on() ? dividerColumn(state_.split, size.width) : size.width;
        render::recordSplitDraws(session_.renderer(), cmd, swapchain_->format(), kSamples, size, options_.scene,
                                 {&good_, &right, divider}, slot);
    };
    if (goodSplit_.on())
        passes.overlay = [this](VkCommandBuffer cmd, uint32_t) {
            VkExtent2D size = swapchain_->extent();
            render::recordDivider(cmd, size, dividerColumn(state_.split, size.width), kDividerWidth, kDividerColor);
        };
    return passes;
}

bool ViewerLoop::drawOneFrame(VkExtent2D extent, float elapsed) {
    bool exitShot = options_.frames != 0 && drawn_ + 1 == options_.frames && options_.exitScreenshot;
    bool wantShot = state_.screenshot || exitShot;
    if (wantShot && !swapchain_->canScreenshot()) {
        say("cannot take a screenshot: this window's surface does not allow copying its images");
        if (!screenshotLine_.empty()) say("done " + screenshotLine_), screenshotLine_.clear();
        state_.screenshot = wantShot = false;
    }
    const float clear[4] = {float(WRINKLE_BACKGROUND_R), float(WRINKLE_BACKGROUND_G), float(WRINKLE_BACKGROUND_B),
                            1.0f};
    Image8 shot;
    bool presented = false;
    try {
        presented = swapchain_->drawFrame(extent, clear, framePasses(), wantShot ? &shot : nullptr);
    } catch (const std::exception& e) {
        say(std::string("cannot draw this frame: ") + e.what()); // it was presented cleared; the loop goes on
        return false;
    }
    if (!presented) return false; // resized or minimised: the swapchain was recreated, draw again
    ++drawn_;
    smoothedMs_ = smoothedMs_ == 0.0 ? elapsed * 1e3 : smoothedMs_ * 0.9 + elapsed * 1e3 * 0.1;
    if (drawn_ % 15 == 0) {
        std::string title = viewerTitle(options_.sceneName, state_, smoothedMs_);
        if (auto d = difference_.value(); d && goodSplit_.on()) title += " (mean difference " + std::to_string(*d) + ")";
        if (std::string clip = player_.status(); !clip.empty()) title += " | " + clip;
        window_.setTitle(title);
    }
    if (wantShot) finishScreenshot(shot);
    frameDone();
    return true;
}

void ViewerLoop::finishScreenshot(const Image8& shot) {
    std::filesystem::path path = screenshotPath_          ? *screenshotPath_
                                 : options_.exitScreenshot ? *options_.exitScreenshot
                                                           : std::filesystem::path("wrinkle-screenshot.png");
    try {
        io::writeImage(path, shot);
        if (screenshotLine_.empty()) say("screenshot " + path.string());
    } catch (const std::exception& e) {
        say(std::string("cannot write the screenshot: ") + e.what());
    }
    if (!screenshotLine_.empty()) say("done " + screenshotLine_);
    state_.screenshot = false;
    screenshotPath_.reset();
    screenshotLine_.clear();
}

void ViewerLoop::frameDone() {
    if (framesUntilDone_ > 0 && --framesUntilDone_ == 0) {
        say("done " + framesLine_);
        framesUntilDone_ = -1;
    }
}

} // namespace wrinkle::viewer
