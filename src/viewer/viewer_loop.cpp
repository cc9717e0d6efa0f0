#include "viewer/viewer_loop.h"

#include <cstdio>

#include "core/error.h"
#include "io/image_io.h"
#include "shading_constants.h"

namespace wrinkle::viewer {

namespace {

void sceneBounds(const render::Scene& scene, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(1e30f), hi = glm::vec3(-1e30f);
    for (const auto& object : scene.objects)
        for (const auto& v : object.mesh->vertices) {
            glm::vec3 p = glm::vec3(object.model * glm::vec4(v.position, 1.0f));
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
}
} // namespace

namespace {
std::string& problem() {
    static std::string text;
    return text;
}
} // namespace

void say(const std::string& text) {
    std::printf("wrinkle view: %s\n", text.c_str());
    std::fflush(stdout);
    if (text.rfind("cannot", 0) == 0) problem() = text;
}

const std::string& lastProblem() { return problem(); }

ViewerLoop::ViewerLoop(ViewerWindow& window, render::RenderSession& session, ViewerOptions options)
    : window_(window), session_(session), options_(std::move(options)), watcher_(session.compiler().shaderDir()),
      times_(session) {
    swapchain_ = session.createSwapchain(window.createSurface(session.context().instance()), window.framebufferSize(),
                                         options_.presentMode);
    ui_ = std::make_unique<UiOverlay>(window, session, swapchain_->format(), options_.uiScale);
    state_.showUi = options_.ui;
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
    session_.renderer().prepare(options_.scene, good_, swapchain_->format(), kViewerSamples);
}

ViewerLoop::~ViewerLoop() { session_.waitIdle(); }

int ViewerLoop::run() {
    auto last = std::chrono::steady_clock::now();
    while (!window_.shouldClose() && !state_.quit && (options_.frames == 0 || drawn_ < options_.frames)) {
        FrameInput input = window_.poll();
        windowWidth_ = int(input.windowWidth);
        filterForUi(input);
        VkExtent2D extent = window_.framebufferSize();
        applyInput(input, state_, options_.scene, float(extent.width) / float(std::max(1u, extent.height)));
        for (int key : input.keysPressed) player_.onKey(key);
        handleControl();
        applyUiCommands();
        for (const auto& [role, path] : input.dropped) startOpen(role, path, "open " + role + " " + path);
        takeLoadedScene();
        reloadShadersIfAsked();
        prepareRequested(); // keys change the request too: what does not prepare is reported and dropped
        auto now = std::chrono::steady_clock::now();
        float elapsed = std::chrono::duration<float>(now - last).count();
        last = now;
        advanceLight(state_, options_.scene, options_.dt > 0.0f ? options_.dt : elapsed);
        updateSplitDifference(false);
        poseIfPlaying(options_.dt > 0.0f ? options_.dt : elapsed);
        buildUi(); // last: the panels show the state this frame draws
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
    if (verb == "specular-aa") {
        try {
            state_.settings.specularAa = render::parseSpecularAa(command.args[0]);
        } catch (const Error& e) {
            say(std::string("cannot use that specular anti-aliasing: ") + e.what());
        }
    }
    if (verb == "set") setSceneFlag(command.args[0], command.args[1]);
    if (verb == "split") applySplit(command);
    if (verb == "open") {
        bool role = command.args.size() > 1 && (command.args[0] == "model" || command.args[0] == "albedo" ||
                                                 command.args[0] == "normal" || command.args[0] == "height");
        std::string rest = line.substr(line.find("open") + 4); // the path is the rest: names may have spaces
        if (role) rest = rest.substr(rest.find(command.args[0]) + command.args[0].size());
        rest.erase(0, rest.find_first_not_of(" \t"));
        return startOpen(role ? command.args[0] : "", rest, line); // "done" once it loaded or failed
    }
    if (verb == "split-at") {
        state_.split.at = float(command.fraction);
        say("split at " + command.args[0]);
    }
    if (verb == "animation" || verb == "time" || verb == "play" || verb == "pause" || verb == "speed")
        if (auto why = player_.command(verb, command.args.empty() ? "" : command.args[0]))
            say("cannot do '" + line + "': " + *why);
    if (verb == "mode" || verb == "variant" || verb == "brdf" || verb == "specular-aa")
        prepareRequested(); // its error before "done"
    say("done " + line);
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
    adoptScene(options_.rebuild(withMode), keepView);
    return true;
}

void ViewerLoop::adoptScene(render::Scene scene, bool keepView) {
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
}

void ViewerLoop::startOpen(const std::string& role, const std::string& path, const std::string& line) {
    auto flag = openFlag(role, path);
    if (auto* reason = std::get_if<std::string>(&flag)) {
        say("cannot open " + path + ": " + *reason);
        say("done " + line);
        return;
    }
    auto [option, value] = std::get<std::pair<std::string, std::string>>(flag);
    if (!options_.rebuild || loader_.busy()) {
        say("cannot open " + path + ": " + (options_.rebuild ? "still loading '" + loader_.loading() + "'"
                                                              : std::string("this viewer has no scene source")));
        say("done " + line);
        return;
    }
    auto flags = sceneFlags_;
    std::erase_if(flags, [&](const auto& f) { return f.first == option; });
    flags.emplace_back(option, value);
    auto withMode = flags;
    withMode.emplace_back("mode", sceneMode());
    say("loading " + path);
    loader_.start([rebuild = options_.rebuild, withMode] { return rebuild(withMode); }, flags, line, option != "scene");
}

void ViewerLoop::takeLoadedScene() {
    auto loaded = loader_.finished();
    if (!loaded) return;
    std::string path = loaded->flags.back().second;
    try {
        if (!loaded->scene) throw Error(loaded->error);
        adoptScene(std::move(*loaded->scene), loaded->keepView);
        sceneFlags_ = std::move(loaded->flags);
        if (!loaded->keepView) options_.sceneName = path;
        say("opened " + path);
    } catch (const std::exception& e) {
        std::string why = e.what(); // the loaders' errors name the file already
        say("cannot open " + (why.rfind(path, 0) == 0 ? why : path + ": " + why) + " (still drawing the last scene)");
    }
    say("done " + loaded->line);
}

std::string ViewerLoop::sceneMode() const {
    if (render::findMode(state_.settings.mode).needsUvs || !state_.split.on()) return state_.settings.mode;
    std::string right = rightSettings(state_.settings, state_.split).mode;
    return render::findMode(right).needsUvs ? right : state_.settings.mode;
}

void ViewerLoop::prepareSides(const render::Scene& scene) {
    session_.renderer().prepare(scene, state_.settings, swapchain_->format(), kViewerSamples);
    if (!state_.split.on()) return;
    try {
        session_.renderer().prepare(scene, rightSettings(state_.settings, state_.split), swapchain_->format(),
                                    kViewerSamples);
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
        times_.forget(); // its timestamps were never submitted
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
        if (options_.screenshotUi && state_.showUi && panel_.size() == 4) {
            VkExtent2D pixels = swapchain_->extent(); // the panel in pixels: window units times the HiDPI ratio
            float ratio = float(pixels.width) / float(std::max(1, windowWidth_));
            char text[128];
            std::snprintf(text, sizeof text, "screenshot shows the UI panel at %.0f,%.0f size %.0fx%.0f",
                          double(panel_[0] * ratio), double(panel_[1] * ratio), double(panel_[2] * ratio),
                          double(panel_[3] * ratio));
            say(text);
        }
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
