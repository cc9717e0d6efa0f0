// The material's textures (set 1) and how each is read: base colour is sRGB colour; normal and height maps
// are data sampled from UNORM / float images (DESIGN.md "Normal-map texels" and "Colour").
#ifndef WRINKLE_MATERIAL_GLSL
#define WRINKLE_MATERIAL_GLSL

#include "uniforms.h"
#include "tangent_normal.glsl"

layout(set = 1, binding = 0) uniform sampler2D baseColorMap; // _SRGB: sampling returns linear colour
layout(set = 1, binding = 1) uniform sampler2D normalMap;    // _UNORM: texel c in [0,1], n = c * 2 - 1
layout(set = 1, binding = 2) uniform sampler2D heightMap;    // float: height in [0,1], white = high

// A glTF primitive's second uv set and COLOR_0 (lib/vertex_input.glsl), where its mesh has them.
#ifdef HAS_VERTEX_EXTRAS
layout(location = 30) in vec2 inUv1;
layout(location = 31) in vec4 inVertexColor;
vec2 slotUvSet(int slot, vec2 uv) { return object.uvTransforms[2 * slot].w > 0.5 ? inUv1 : uv; }
vec4 interpolatedVertexColor() { return inVertexColor; }
#else
vec2 slotUvSet(int slot, vec2 uv) { return uv; }
vec4 interpolatedVertexColor() { return vec4(1.0); }
#endif

// KHR_texture_transform: the uv a texture slot (WRINKLE_SLOT_*) reads, u' = row0 . (u, v, 1), v' = row1 . (u, v, 1)
// (core/texture_transform.h), of the uv set the slot reads (row0.w); the identity unless a glTF file asks more.
vec2 textureUv(int slot, vec2 uv) {
    vec3 p = vec3(slotUvSet(slot, uv), 1.0);
    return vec2(dot(object.uvTransforms[2 * slot].xyz, p), dot(object.uvTransforms[2 * slot + 1].xyz, p));
}

// HAS_BASE_TEXTURE is a define per pipeline: llvmpipe evaluates both sides of a branch, so a texture read
// behind a uniform flag would cost every untextured fragment a sample.
// COLOR_0 multiplies the base colour (glTF 2.0 3.9.2), alpha included.
vec4 materialBaseColor(vec2 uv) {
    vec4 c = object.baseColor * interpolatedVertexColor();
#ifdef HAS_BASE_TEXTURE
    c *= texture(baseColorMap, textureUv(WRINKLE_SLOT_BASE_COLOR, uv));
#endif
    return c;
}

// Double-sided materials: the final (perturbed) normal faces the viewer on back faces.
vec3 faceForward(vec3 N) {
    if ((int(object.maps.w) & WRINKLE_FLAG_DOUBLE_SIDED) != 0 && !gl_FrontFacing) return -N;
    return N;
}

// The alpha a fragment writes: its own for alpha mode BLEND (the pipeline blends source-over), else opaque.
float outputAlpha(float alpha) { return (int(object.maps.w) & WRINKLE_FLAG_ALPHA_BLEND) != 0 ? alpha : 1.0; }

// Alpha mode MASK (glTF): fragments below the cutoff are not drawn.
void applyAlphaMask(float alpha) {
    if ((int(object.maps.w) & WRINKLE_FLAG_ALPHA_MASK) != 0 && alpha < object.maps.z) discard;
}

// Slide "Normal Mapping in object/tangent space": sample the compressed normal and uncompress it,
// n = c * 2 - 1, with glTF's normal scale on x and y. Green is +Y (OpenGL / glTF convention).
// Under KHR_texture_transform the texel is written in the frame of the transformed uvs: its x and y are
// turned back into the mesh's T, B (a rotation by r turns that frame by -r), so the map lights from the side
// its author drew; the named wrong way keeps the texel's x, y on T, B.
vec3 sampleTangentNormal(vec2 uv) {
    vec3 n = decodeTangentNormal(texture(normalMap, textureUv(WRINKLE_SLOT_NORMAL, uv)).rgb, object.maps.x);
#ifndef VARIANT_UNROTATED_NORMAL_FRAME
    n.xy = mat2(object.normalFrame.xy, object.normalFrame.zw) * n.xy;
#endif
    return n;
}

// Slide "Bump Mapping": look into the height map at the surface position and its neighbours and estimate
// the height derivatives along T (+u) and B (toward the image top, -v), in height units per level-0 texel
// times the strength (the unit of src/core/height_to_normal.h). Offsets follow the sampled mip level so the
// differences stay one texel wide, and are divided back to level-0 texels.
vec2 heightGradient(vec2 uv) {
    float lod = max(textureQueryLod(heightMap, uv).x, 0.0);
    float level = floor(lod + 0.5);
    vec2 texel = exp2(level) / vec2(textureSize(heightMap, 0));
    float right = textureLod(heightMap, uv + vec2(texel.x, 0.0), level).r;
    float left = textureLod(heightMap, uv - vec2(texel.x, 0.0), level).r;
    float up = textureLod(heightMap, uv - vec2(0.0, texel.y), level).r; // -v is up in the image
    float down = textureLod(heightMap, uv + vec2(0.0, texel.y), level).r;
    return object.maps.y * vec2(right - left, up - down) * 0.5 / exp2(level);
}

#endif
