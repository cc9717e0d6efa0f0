#include "viewer/ui_panels.h"

#include <algorithm>
#include <cstdio>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "render/modes.h"

namespace wrinkle::viewer {

namespace {
bool appliesTo(const render::VariantInfo& v, const std::string& mode) {
    return std::find(v.modes.begin(), v.modes.end(), mode) != v.modes.end();
}

void scenePanel(const UiFacts& facts, UiRequests& out) {
    if (!ImGui::CollapsingHeader("Scene")) return;
    ImGui::TextWrapped("%s", facts.sceneName.c_str());
    for (const auto& name : facts.sceneChoices) {
        if (ImGui::Button(name.c_str())) out.commands.push_back("set scene " + name);
        ImGui::SameLine();
    }
    ImGui::NewLine();
    static int tessellation = 32;
    ImGui::SliderInt("tessellation", &tessellation, 4, 256);
    if (ImGui::IsItemDeactivatedAfterEdit()) out.commands.push_back("set tessellation " + std::to_string(tessellation));
    static std::string path;
    ImGui::InputText("file", &path);
    ImGui::SameLine();
    if (ImGui::Button("Open") && !path.empty()) out.commands.push_back("open " + path);
}

void modePanel(const ViewerState& state, UiRequests& out) {
    if (!ImGui::CollapsingHeader("Mode", ImGuiTreeNodeFlags_DefaultOpen)) return;
    int column = 0; // two to a row
    for (const auto& m : render::modes()) {
        if (m.debugView) continue;
        if (column++ % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
        if (ImGui::RadioButton(m.name.c_str(), state.settings.mode == m.name)) out.commands.push_back("mode " + m.name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.slide.c_str());
    }
    ImGui::Separator();
    ImGui::TextUnformatted("BRDF");
    for (const auto& name : render::brdfNames()) {
        ImGui::SameLine();
        if (ImGui::RadioButton(name.c_str(), render::brdfName(state.settings.brdf) == name))
            out.commands.push_back("brdf " + name);
    }
    ImGui::Separator();
    ImGui::TextUnformatted("specular AA");
    for (const auto& name : render::specularAaNames()) {
        ImGui::SameLine();
        if (ImGui::RadioButton(name.c_str(), render::specularAaName(state.settings.specularAa) == name))
            out.commands.push_back("specular-aa " + name);
    }
    ImGui::Separator();
    ImGui::TextUnformatted("variant (a rule of the lecture, broken)");
    if (ImGui::RadioButton("none", state.settings.variant == "none")) out.commands.push_back("variant none");
    for (const auto& v : render::variants())
        if (appliesTo(v, state.settings.mode)) {
            if (ImGui::RadioButton(v.name.c_str(), state.settings.variant == v.name))
                out.commands.push_back("variant " + v.name);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.rule.c_str());
        }
}

void debugPanel(const ViewerState& state, UiRequests& out) {
    if (!ImGui::CollapsingHeader("Debug view")) return;
    for (const auto& m : render::modes())
        if (m.debugView && ImGui::RadioButton(m.name.c_str(), state.settings.mode == m.name))
            out.commands.push_back("mode " + m.name);
}

void splitPanel(ViewerState& state, const UiFacts& facts, UiRequests& out) {
    if (!ImGui::CollapsingHeader("Split A | B", ImGuiTreeNodeFlags_DefaultOpen)) return;
    std::string current = state.split.on() ? state.split.value : "off";
    if (ImGui::BeginCombo("right side", current.c_str())) {
        if (ImGui::Selectable("off", !state.split.on())) out.commands.push_back("split off");
        for (const auto& m : render::modes())
            if (ImGui::Selectable(m.name.c_str(), current == m.name)) out.commands.push_back("split " + m.name);
        for (const auto& name : render::brdfNames())
            if (ImGui::Selectable(("brdf " + name).c_str(), current == name)) out.commands.push_back("split brdf " + name);
        for (const auto& v : render::variants())
            if (appliesTo(v, state.settings.mode) && ImGui::Selectable(("variant " + v.name).c_str(), current == v.name))
                out.commands.push_back("split variant " + v.name);
        for (const auto& name : render::specularAaNames())
            if (ImGui::Selectable(("specular-aa " + name).c_str(), current == name))
                out.commands.push_back("split specular-aa " + name);
        ImGui::EndCombo();
    }
    if (!state.split.on()) return;
    ImGui::SliderFloat("divider", &state.split.at, 0.0f, 1.0f, "%.2f");
    if (facts.difference) ImGui::Text("mean difference %.3f (of 255)", *facts.difference);
}

void lightPanel(ViewerState& state, render::Scene& scene) {
    if (!ImGui::CollapsingHeader("Light")) return;
    if (ImGui::DragFloat3("position", &scene.light.position.x, 0.05f)) {
        state.initialLight = scene.light.position; // the arrows and the animation turn it from here
        state.lightAngle = 0.0f;
    }
    ImGui::ColorEdit3("colour", &scene.light.color.x);
    ImGui::SliderFloat("intensity", &scene.light.intensity, 0.0f, 20.0f);
    ImGui::Checkbox("animate (L)", &state.animateLight);
}

// Material factors live in the per-object uniforms: edited in place on every object, they draw at once.
void materialPanel(render::Scene& scene) {
    if (!ImGui::CollapsingHeader("Material") || scene.objects.empty()) return;
    render::SceneObject first = scene.objects.front();
    bool changed = ImGui::SliderFloat("roughness", &first.material.roughness, 0.02f, 1.0f);
    changed |= ImGui::SliderFloat("metallic", &first.material.metallic, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("specular", &first.material.specular, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("shininess", &first.material.shininess, 1.0f, 512.0f, "%.0f",
                                  ImGuiSliderFlags_Logarithmic);
    changed |= ImGui::SliderFloat("normal scale", &first.maps.normalScale, 0.0f, 2.0f);
    changed |= ImGui::SliderFloat("height strength", &first.maps.heightStrength, 0.0f, 16.0f);
    if (!changed) return;
    for (auto& object : scene.objects) {
        object.material.roughness = first.material.roughness, object.material.metallic = first.material.metallic;
        object.material.specular = first.material.specular, object.material.shininess = first.material.shininess;
        object.maps.normalScale = first.maps.normalScale, object.maps.heightStrength = first.maps.heightStrength;
    }
}

void cameraPanel(render::Scene& scene, UiRequests& out) {
    if (!ImGui::CollapsingHeader("Camera")) return;
    if (ImGui::Button("reset (R)")) out.keys.push_back(GLFW_KEY_R);
    ImGui::SameLine();
    if (ImGui::Button("frame (F)")) out.keys.push_back(GLFW_KEY_F);
    ImGui::SliderFloat("fov", &scene.camera.fovYDegrees, 10.0f, 100.0f, "%.0f deg");
}

void texturePanel(const UiFacts& facts, UiRequests& out) {
    if (!ImGui::CollapsingHeader("Texture")) return;
    for (const auto& name : facts.textureChoices) {
        if (ImGui::Button(name.c_str())) out.commands.push_back("set texture " + name);
        ImGui::SameLine();
    }
    ImGui::NewLine();
    static std::string path;
    ImGui::InputText("image", &path);
    for (const char* role : {"albedo", "normal", "height"}) {
        if (ImGui::Button(role) && !path.empty()) out.commands.push_back(std::string("open ") + role + " " + path);
        ImGui::SameLine();
    }
    ImGui::NewLine();
}

void timePanel(const UiFacts& facts) {
    if (facts.times == nullptr || !ImGui::CollapsingHeader("Frame time (GPU)", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const auto& history = facts.times->history();
    if (history.empty()) return;
    char label[96];
    std::snprintf(label, sizeof label, "%.2f ms", double(history.back()));
    ImGui::PlotLines("scene pass", history.data(), int(history.size()), 0, label, 0.0f, FLT_MAX, ImVec2(0, 50));
    auto flat = facts.times->median(facts.flatSetting), now = facts.times->median(facts.timingSetting);
    if (flat && now && facts.flatSetting != facts.timingSetting)
        ImGui::Text("median %.2f ms = %.2fx flat (%.2f ms)", *now, *now / *flat, *flat);
    else if (now)
        ImGui::Text("median %.2f ms (draw flat once to compare)", *now);
}
} // namespace

std::vector<float> drawPanels(ViewerState& state, render::Scene& scene, const UiFacts& facts, UiRequests& out) {
    ImGui::SetNextWindowPos(ImVec2(8.0f * facts.scale, 8.0f * facts.scale), ImGuiCond_FirstUseEver);
    ImGui::Begin("wrinkle", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    if (!facts.status.empty()) ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.4f, 1.0f), "%s", facts.status.c_str());
    scenePanel(facts, out);
    modePanel(state, out);
    debugPanel(state, out);
    splitPanel(state, facts, out);
    lightPanel(state, scene);
    materialPanel(scene);
    cameraPanel(scene, out);
    texturePanel(facts, out);
    timePanel(facts);
    ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    ImGui::End();
    return {pos.x, pos.y, size.x, size.y};
}

} // namespace wrinkle::viewer
