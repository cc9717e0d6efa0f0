// The mode table: every lighting mode of the lecture, its shader pair, the slide it implements, and the
// wrong-way variants that exist to measure what breaking the slide's rule costs.
#pragma once

#include <string>
#include <vector>

#include "core/brdf.h"

namespace wrinkle::render {

struct ModeInfo {
    std::string name;           // command-line name, e.g. "fragment"
    std::string shaderStem;     // shaders/<stem>.vert and shaders/<stem>.frag (traced: shaders/<stem>.comp)
    std::string slide;          // the lecture slide it implements
    std::vector<std::string> defines;
    bool lit = true;            // false: the BRDF choice does not matter (flat, debug views)
    bool needsUvs = false;      // reads textures through the mesh's uvs
    bool needsTangents = false; // reads the per-vertex tangent frame
    bool debugView = false;
    bool samplesNormalMap = false; // reads the material's normal map (the others need not decode one)
    bool traced = false;      // a ray tracer (render/trace_pass.h): shaders/<stem>.comp, no raster pipeline
    bool progressive = false; // sums samples over frames (the path tracer)
};

struct VariantInfo {
    std::string name;                 // command-line name, e.g. "normalize-per-vertex"
    std::string define;               // e.g. VARIANT_NORMALIZE_PER_VERTEX
    std::vector<std::string> modes;   // the modes it applies to
    std::string rule;                 // the slide's rule it breaks
    bool normalMapAsSrgb = false;     // the renderer binds the normal map through an _SRGB format
    bool renormalisedNormalMips = false; // the renderer builds the normal map's mips renormalised
};

const std::vector<ModeInfo>& modes();
const std::vector<VariantInfo>& variants();
std::vector<std::string> modeNames();
std::vector<std::string> variantNames();

// Throw wrinkle::Error listing the valid names when `name` is unknown (or the variant does not apply).
const ModeInfo& findMode(const std::string& name);
const VariantInfo* findVariant(const std::string& name, const std::string& mode); // "" or "none" -> nullptr

std::string brdfName(Brdf brdf);
Brdf parseBrdf(const std::string& name);
std::vector<std::string> brdfNames();

// Beyond the lecture: specular anti-aliasing of normal maps (shaders/lib/specular_aa.glsl). The lobe is widened
// by the spread of the normals a pixel covers: from the length of the mip-filtered normal (Toksvig 2005) or from
// the screen-space derivatives of the shading normal (Tokuyoshi & Kaplanyan 2019).
enum class SpecularAa { None, Toksvig, Kaplanyan };
std::string specularAaName(SpecularAa method);
SpecularAa parseSpecularAa(const std::string& name); // throws wrinkle::Error listing the names
std::vector<std::string> specularAaNames();
// The modes it applies to: the lit raster modes that read the normal map (the others draw as without it).
bool takesSpecularAa(const ModeInfo& mode);

// The pipeline's defines for one (mode, BRDF, variant, specular anti-aliasing).
std::vector<std::string> shaderDefines(const ModeInfo& mode, Brdf brdf, const VariantInfo* variant,
                                       SpecularAa specularAa = SpecularAa::None);

} // namespace wrinkle::render
