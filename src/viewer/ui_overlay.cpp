#include "viewer/ui_overlay.h"

#include <cstring>

#include <imgui.h>
#include <imgui_impl_glfw.h>

namespace wrinkle::viewer {

namespace {
constexpr float kFontPixels = 13.0f; // ImGui's default font at a content scale of 1

static_assert(sizeof(ImDrawVert) == sizeof(render::OverlayVertex), "OverlayVertex must be ImDrawVert's layout");
static_assert(sizeof(ImDrawIdx) == sizeof(uint16_t), "OverlayDrawData holds 16-bit indices");

Image8 fontAtlas(float contentScale) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    ImFontConfig config;
    config.SizePixels = kFontPixels * contentScale;
    io.Fonts->AddFontDefault(&config);
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    Image8 atlas(width, height, 4);
    std::memcpy(atlas.pixels.data(), pixels, atlas.pixels.size());
    io.Fonts->SetTexID(nullptr);
    return atlas;
}
} // namespace

UiOverlay::UiOverlay(ViewerWindow& window, render::RenderSession& session, VkFormat colorFormat, float scale)
    : window_(window), fixedScale_(scale) {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini written beside the user's files
    ImGui::StyleColorsDark();
    // Installs ImGui's callbacks chained before the window's own: both see every event.
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    atlasScale_ = scale_ = fixedScale_ > 0.0f ? fixedScale_ : window.contentScale();
    ImGui::GetStyle().ScaleAllSizes(scale_);
    renderer_ = session.createOverlay(colorFormat, fontAtlas(atlasScale_));
}

UiOverlay::~UiOverlay() {
    renderer_.reset();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context_);
}

void UiOverlay::applyScale(float contentScale) {
    if (contentScale == scale_ || contentScale <= 0.0f) return;
    // Moved to a screen of another scale: sizes follow at once, the text by scaling the atlas's glyphs.
    ImGui::GetStyle().ScaleAllSizes(contentScale / scale_);
    ImGui::GetIO().FontGlobalScale = contentScale / atlasScale_;
    scale_ = contentScale;
}

void UiOverlay::beginFrame() {
    applyScale(fixedScale_ > 0.0f ? fixedScale_ : window_.contentScale());
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

bool UiOverlay::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool UiOverlay::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

void UiOverlay::endFrame() {
    ImGui::Render();
    const ImDrawData* draw = ImGui::GetDrawData();
    data_ = {};
    data_.originX = draw->DisplayPos.x, data_.originY = draw->DisplayPos.y;
    data_.width = draw->DisplaySize.x, data_.height = draw->DisplaySize.y;
    data_.scaleX = draw->FramebufferScale.x, data_.scaleY = draw->FramebufferScale.y;
    for (int n = 0; n < draw->CmdListsCount; ++n) {
        const ImDrawList* list = draw->CmdLists[n];
        auto vertexBase = int32_t(data_.vertices.size());
        auto indexBase = uint32_t(data_.indices.size());
        const auto* vertices = reinterpret_cast<const render::OverlayVertex*>(list->VtxBuffer.Data);
        data_.vertices.insert(data_.vertices.end(), vertices, vertices + list->VtxBuffer.Size);
        data_.indices.insert(data_.indices.end(), list->IdxBuffer.Data, list->IdxBuffer.Data + list->IdxBuffer.Size);
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback != nullptr || cmd.ElemCount == 0) continue; // no callbacks are installed
            data_.commands.push_back({cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w, cmd.ElemCount,
                                      indexBase + cmd.IdxOffset, vertexBase + int32_t(cmd.VtxOffset)});
        }
    }
}

void UiOverlay::record(VkCommandBuffer cmd, VkExtent2D extent, uint32_t frameSlot) {
    renderer_->record(cmd, extent, data_, frameSlot);
}

} // namespace wrinkle::viewer
