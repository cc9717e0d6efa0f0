// Per-object uniforms (slide "Simple model — Per-object: Transform from WS to MS"): the lights and the eye
// moved world -> model space with M^-1 on the CPU; the lights' distances are kept in world units through the
// node's uniform scale (display.y), so the spec's 1/d^2 and range hold in model space.
#include "render/renderer.h"

#include <algorithm>
#include <cmath>

#include "core/spaces.h"
#include "shading_constants.h"

namespace wrinkle::render {

std::vector<PunctualLight> drawnLights(const Scene& scene) {
    if (scene.lights.empty()) {
        PunctualLight cli;
        cli.type = LightType::Lecture;
        cli.position = scene.light.position;
        cli.color = scene.light.color;
        cli.intensity = scene.light.intensity;
        return {cli};
    }
    std::vector<PunctualLight> lights = scene.lights;
    if (lights.size() > std::size_t(kMaxLights)) lights.resize(std::size_t(kMaxLights));
    return lights;
}

namespace {
void setLight(ObjectUniforms& u, int i, const PunctualLight& light, const glm::mat4& model) {
    const bool directional = light.type == LightType::Directional;
    const glm::vec3 position = directional ? glm::normalize(worldToModelDirection(model, -light.direction))
                                           : worldToModelPoint(model, light.position);
    u.lightPositions[i] = glm::vec4(position, 1.0f);
    u.lightRadiances[i] = glm::vec4(light.color * light.intensity, float(int(light.type)));
    glm::vec3 spot = worldToModelDirection(model, light.direction);
    spot = glm::length(spot) > 0.0f ? glm::normalize(spot) : glm::vec3(0.0f, 0.0f, -1.0f);
    u.lightSpots[i] = glm::vec4(spot, light.range);
    u.lightCones[i] = glm::vec4(spotScaleOffset(light.innerConeAngle, light.outerConeAngle), 0.0f, 0.0f);
}
// KHR_texture_transform per slot, and the normal texture's frame that turns with its uvs.
void setTextureTransforms(ObjectUniforms& u, const MaterialMaps& maps) {
    static_assert(std::tuple_size_v<decltype(maps.uvTransforms)> == WRINKLE_TEXTURE_SLOTS);
    for (int slot = 0; slot < WRINKLE_TEXTURE_SLOTS; ++slot) {
        glm::vec3 rowU, rowV;
        maps.uvTransforms[std::size_t(slot)].rows(rowU, rowV);
        u.uvTransforms[2 * slot] = glm::vec4(rowU, float(maps.uvSets[std::size_t(slot)]));
        u.uvTransforms[2 * slot + 1] = glm::vec4(rowV, 0.0f);
    }
    const glm::mat2 frame = maps.uvTransforms[WRINKLE_SLOT_NORMAL].normalFrame();
    u.normalFrame = glm::vec4(frame[0], frame[1]);
}
} // namespace

ObjectUniforms objectUniforms(const Scene& scene, const SceneObject& object, float aspect,
                              const ParallaxSteps& steps) {
    ObjectUniforms u{};
    u.modelViewProjection = scene.camera.viewProjection(aspect) * object.model;
    const std::vector<PunctualLight> lights = drawnLights(scene);
    for (std::size_t i = 0; i < lights.size(); ++i) setLight(u, int(i), lights[i], object.model);
    u.lightPosition = u.lightPositions[0]; // light 0 again, for single-light code
    u.lightRadiance = glm::vec4(glm::vec3(u.lightRadiances[0]), 0.0f);
    u.eyePosition = glm::vec4(worldToModelPoint(object.model, scene.camera.eye), 1.0f);
    u.ambient = glm::vec4(scene.ambient, 0.0f);
    const Material& m = object.material;
    u.baseColor = glm::vec4(m.baseColor, 1.0f);
    u.surface = glm::vec4(m.metallic, m.roughness, m.specular, m.shininess);
    int flags = (object.doubleSided ? WRINKLE_FLAG_DOUBLE_SIDED : 0) |
                (object.alphaMask ? WRINKLE_FLAG_ALPHA_MASK : 0) | (object.unlit ? WRINKLE_FLAG_UNLIT : 0) | (object.alphaBlend ? WRINKLE_FLAG_ALPHA_BLEND : 0);
    u.baseColor.a = object.alphaFactor;
    u.maps = glm::vec4(object.maps.normalScale, object.maps.heightStrength, object.alphaCutoff, float(flags));
    u.flatColor = glm::vec4(scene.flatColor, 1.0f);
    u.parallax = glm::vec4(object.maps.heightScale, float(steps.min), float(steps.max), 0.0f);
    const float worldPerModel = std::cbrt(std::abs(glm::determinant(glm::mat3(object.model))));
    u.display = glm::vec4(std::exp2(scene.exposureEv), worldPerModel, 0.0f, 0.0f);
    u.emission = glm::vec4(object.emissive, object.occlusionStrength);
    setTextureTransforms(u, object.maps);
    return u;
}

} // namespace wrinkle::render
