// The viewer loop's split and overlay (issue 18): the split's commands and live difference, the panels'
// frame (built last, applied next frame as control lines), and the passes a frame records.
#include <cstdio>

#include "render/modes.h"
#include "render/split_draws.h"
#include "viewer/viewer_loop.h"

namespace wrinkle::viewer {

namespace {
constexpr float kDividerColor[4] = {1.0f, 1.0f, 1.0f, 1.0f};
constexpr uint32_t kDividerWidth = 2;
} // namespace

UiFacts ViewerLoop::uiFacts() const {
    UiFacts facts;
    facts.scale = ui_->scale();
    facts.sceneName = options_.sceneName;
    facts.sceneChoices = options_.sceneChoices;
    facts.textureChoices = options_.textureChoices;
    facts.times = &times_;
    VkExtent2D size = swapchain_->extent();
    std::string where = std::to_string(size.width) + "x" + std::to_string(size.height);
    auto setting = [&](const render::DrawSettings& s) {
        return s.mode + " " + render::brdfName(s.brdf) + " " + s.variant + " " + where;
    };
    facts.timingSetting = setting(good_) + (goodSplit_.on() ? " split " + goodSplit_.value : "");
    facts.flatSetting = setting({"flat", good_.brdf, "none"});
    if (goodSplit_.on()) facts.difference = difference_.value();
    facts.status = loader_.busy() ? "loading " + loader_.loading() + " ..." : lastProblem();
    return facts;
}

void ViewerLoop::filterForUi(FrameInput& input) {
    if (state_.showUi && ui_->wantsMouse()) { // a click or drag on a panel (last frame's) is not the camera's
        input.dragX = input.dragY = input.panX = input.panY = input.scroll = 0;
        input.leftPressed = false;
    }
    if (state_.showUi && ui_->wantsKeyboard()) input.keysPressed.clear(); // typing a file name
    input.keysPressed.insert(input.keysPressed.end(), uiRequests_.keys.begin(), uiRequests_.keys.end());
    uiRequests_.keys.clear();
}

void ViewerLoop::applyUiCommands() {
    auto lines = std::move(uiRequests_.commands);
    uiRequests_.commands.clear();
    for (const std::string& line : lines) {
        auto parsed = parseControlLine(line);
        if (auto* command = std::get_if<ControlCommand>(&parsed)) apply(*command, line);
        else say("cannot do '" + line + "': " + std::get<std::string>(parsed));
    }
}

void ViewerLoop::buildUi() {
    if (!state_.showUi) return;
    ui_->beginFrame();
    panel_ = drawPanels(state_, options_.scene, uiFacts(), uiRequests_);
    ui_->endFrame();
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

gpu::Swapchain::Passes ViewerLoop::framePasses() {
    gpu::Swapchain::Passes passes;
    render::DrawSettings right = rightSettings(good_, goodSplit_);
    passes.scene = [this, right](VkCommandBuffer cmd, uint32_t slot) {
        VkExtent2D size = swapchain_->extent();
        uint32_t divider = goodSplit_.on() ? dividerColumn(state_.split, size.width) : size.width;
        render::recordSplitDraws(session_.renderer(), cmd, swapchain_->format(), kViewerSamples, size, options_.scene,
                                 {&good_, &right, divider}, slot);
    };
    bool ui = state_.showUi;
    if (goodSplit_.on() || ui)
        passes.overlay = [this, ui](VkCommandBuffer cmd, uint32_t slot) {
            VkExtent2D size = swapchain_->extent();
            if (goodSplit_.on())
                render::recordDivider(cmd, size, dividerColumn(state_.split, size.width), kDividerWidth,
                                      kDividerColor);
            if (ui) ui_->record(cmd, size, slot);
        };
    passes.overlayInScreenshot = options_.screenshotUi;
    // The ray tracers trace before the rendering begins (one traced image: the left side's, or else the right's).
    passes.beforeRendering = [this, right](VkCommandBuffer cmd, uint32_t slot) {
        times_.begin(cmd, slot);
        const render::DrawSettings& traced = render::findMode(good_.mode).traced || !goodSplit_.on() ? good_ : right;
        session_.renderer().recordBeforeRendering(cmd, swapchain_->extent(), options_.scene, traced, slot);
    };
    passes.afterScene = [this](VkCommandBuffer cmd, uint32_t slot) { times_.end(cmd, slot); };
    times_.setSetting(uiFacts().timingSetting);
    return passes;
}

} // namespace wrinkle::viewer
