// The uniform blocks, declared once for GLSL (#include "uniforms.h") and C++ (src/render/uniforms.h).
// Every member is a vec4 or mat4 so std140 (GLSL) and the C++ struct agree byte for byte; the C++ side
// static_asserts the offsets.
#ifndef WRINKLE_UNIFORMS_H
#define WRINKLE_UNIFORMS_H

#ifdef __cplusplus
#define WRINKLE_BLOCK(Type, setIndex, bindingIndex) struct Type
#define WRINKLE_BLOCK_END(instance) ;
#else
#define WRINKLE_BLOCK(Type, setIndex, bindingIndex) layout(std140, set = setIndex, binding = bindingIndex) uniform Type
#define WRINKLE_BLOCK_END(instance) instance;
#endif

// The most lights one draw is lit by (KHR_lights_punctual scenes; core/punctual_light.h kMaxLights).
#define WRINKLE_MAX_LIGHTS 8
// Light types, as core/punctual_light.h LightType.
#define WRINKLE_LIGHT_POINT 0
#define WRINKLE_LIGHT_SPOT 1
#define WRINKLE_LIGHT_DIRECTIONAL 2
#define WRINKLE_LIGHT_LECTURE 3

// A material's texture slots, each with its own KHR_texture_transform (ObjectUniforms::uvTransforms).
#define WRINKLE_SLOT_BASE_COLOR 0
#define WRINKLE_SLOT_NORMAL 1
#define WRINKLE_SLOT_METALLIC_ROUGHNESS 2
#define WRINKLE_SLOT_OCCLUSION 3
#define WRINKLE_SLOT_EMISSIVE 4
#define WRINKLE_TEXTURE_SLOTS 5

// Per draw (one object): bound with a dynamic offset at set 0, binding 0.
WRINKLE_BLOCK(ObjectUniforms, 0, 0) {
    mat4 modelViewProjection; // model -> Vulkan clip
    vec4 lightPosition;       // xyz: the light, moved world -> model space on the CPU (slide "Simple model")
    vec4 eyePosition;         // xyz: the eye, moved world -> model space on the CPU
    vec4 lightRadiance;       // rgb: light colour x intensity (linear)
    vec4 ambient;             // rgb: ambient radiance (linear)
    vec4 baseColor;           // rgb: linear albedo factor; a: alpha factor
    vec4 surface;             // x: metallic, y: roughness, z: Blinn-Phong specular, w: Blinn-Phong shininess
    vec4 maps;                // x: normal scale (glTF), y: height strength, z: alpha cutoff, w: flags
    vec4 flatColor;           // rgb: the `flat` mode's constant colour (linear)
    vec4 parallax;            // x: height scale in scene units (0: --height-strength texels), y, z: min, max steps
    vec4 display;             // x: exposure scale 2^EV; y: world units per model unit (the node's uniform scale)
    vec4 emission;            // rgb: emitted radiance (glTF emissiveFactor x emissiveStrength); w: occlusion strength
    // The lights (lib/lights.glsl; the first WRINKLE_LIGHT_COUNT are used), moved world -> model space on the
    // CPU like lightPosition above, which repeats light 0 for single-light code.
    vec4 lightPositions[WRINKLE_MAX_LIGHTS]; // xyz: position (point, spot, lecture) or unit vector toward it (directional)
    vec4 lightRadiances[WRINKLE_MAX_LIGHTS]; // rgb: colour x intensity (cd, lux or radiance); w: WRINKLE_LIGHT_* type
    vec4 lightSpots[WRINKLE_MAX_LIGHTS];     // xyz: unit spot direction (where the light travels); w: range, world units (0: none)
    vec4 lightCones[WRINKLE_MAX_LIGHTS];     // x: spot scale 1 / (cos inner - cos outer), y: offset -cos(outer) * scale
    // Per texture slot (WRINKLE_SLOT_*), rows 2s and 2s + 1: KHR_texture_transform's affine uv map,
    // u' = dot(row0.xyz, (u, v, 1)), v' = dot(row1.xyz, (u, v, 1)) (core/texture_transform.h); row0.w: the
    // TEXCOORD set the slot reads.
    vec4 uvTransforms[2 * WRINKLE_TEXTURE_SLOTS];
    // The normal texture's frame in the mesh's (T, B), moved by its transform: columns (x, y) and (z, w).
    vec4 normalFrame;
}
WRINKLE_BLOCK_END(object)

// Bits of maps.w.
#define WRINKLE_FLAG_DOUBLE_SIDED 1
#define WRINKLE_FLAG_ALPHA_MASK 2
#define WRINKLE_FLAG_UNLIT 4 // KHR_materials_unlit
#define WRINKLE_FLAG_ALPHA_BLEND 8 // alphaMode BLEND: the fragment's alpha is written for source-over blending

#endif
