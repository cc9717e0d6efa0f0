// The scene flags shared by `render`, `view` and `bench`: a procedural object (core/procedural.h) or a glTF
// file (request/gltf_scene.h), a camera, one point light, a material and its maps.
#include "request/scene_builder.h"

#include "core/timings.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "request/gltf_scene.h"
#include "request/light_flags.h"
#include "request/normal_map_inspection.h"

#include "core/error.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "io/image_io.h"

namespace wrinkle::request {

const std::vector<std::string>& sceneOptionNames() {
    static const std::vector<std::string> names = {
        "scene",     "tessellation", "light",     "light-color", "intensity",    "ambient",
        "eye",       "target",       "fov",       "base-color",  "metallic",     "roughness",
        "specular",  "shininess",    "texture",   "texture-size", "albedo",      "height",
        "normal",    "normal-scale", "height-strength", "normal-convention", "camera", "missing-normals",
        "tangents",  "animation",    "time",      "height-scale", "lights",      "exposure",     "tonemap",
        "node-lighting", "metallic-roughness", "texture-transform", "vertex-colors"};
    return names;
}

const std::vector<std::string>& sceneFileOptionNames() {
    static const std::vector<std::string> names = {"scene", "albedo", "height", "normal"};
    return names;
}

const std::vector<std::string>& sceneSwitchNames() {
    static const std::vector<std::string> names = {"regenerate-tangents", "unskinned-tangents"};
    return names;
}

const char* sceneOptionsHelp() {
    return R"(scene:
  --scene NAME|FILE      sphere (default), torus, plane, cube, or a glTF 2.0 file (.gltf, .glb)
  --tessellation N       rings of the sphere / tube segments of the torus (default 64; 3..2048)
glTF files:
  --regenerate-tangents  ignore the file's TANGENTs and build them
  --tangents RULE        how TANGENTs a file lacks (or --regenerate-tangents drops) are built: mikktspace
                         (default: MikkTSpace's frames, what normal maps are baked against) or per-vertex
                         (one angle-weighted sum per vertex and handedness, the procedural scenes' builder)
  --missing-normals M    flat (default, as glTF 2.0 3.7.2.1 requires) or smooth, for meshes without NORMAL
  --camera N             look through the file's camera N (default: frame the scene's bounds)
  --animation N|NAME     pose the file at its animation N (an index or a name; default: the rest pose,
                         skins posed by their joints' rest transforms)
  --time SECONDS         the time of the pose (default 0; without --animation: the first animation);
                         before the first keyframe and after the last the end values hold (glTF 3.11)
  --unskinned-tangents   wrong-way demonstration: skinned tangents stay in the bind pose while normals
                         move (the classic bug: a bent normal-mapped surface lit from the wrong side)
  --metallic-roughness M per-texel (default: the texture's G and B per texel, as glTF 2.0 3.9.2 says) or
                         averaged (the old rule: its means folded into one metallic and roughness per material)
  --node-lighting HOW    exact (default: nodes with non-uniform scale or shear are moved to world space at
                         load) or model-space (the lecture's path for every node: approximate for those)
  --texture-transform T  spec (default: KHR_texture_transform's offset, rotation, scale and texCoord on every
                         texture) or ignored (the old rule: every texture read through its uvs as they are)
  --vertex-colors C      multiply (default: COLOR_0 multiplies the base colour) or ignored (the old rule)
                         the file's materials are used; --albedo/--normal/--height replace their maps
camera and light (world space):
  --eye X,Y,Z            camera position (default 0,0.8,3.2; for glTF: framing the bounds)
  --target X,Y,Z         point the camera looks at (default 0,0,0; for glTF: the bounds' centre)
  --fov DEGREES          vertical field of view (default 40)
  --light X,Y,Z          point light position (default 3,4,5; for glTF: centre + radius x (3,4,5))
  --light-color R,G,B    linear light colour (default 1,1,1)
  --intensity I          light radiance = colour x intensity, no distance fall-off (default 3)
  --ambient A            ambient radiance (default 0.03)
  --lights "SPEC; ..."   punctual lights in KHR_lights_punctual's units, up to 8, instead of the CLI light:
                         SPEC = point|spot|directional pos=X,Y,Z dir=X,Y,Z color=R,G,B intensity=I (cd; lux
                         for directional) range=R inner=RAD outer=RAD. A glTF file's own lights are used
                         unless --light or --lights replaces them
display:
  --exposure EV          multiply the lit colour by 2^EV before the tone map (default 0)
  --tonemap NAME         none, khr-pbr-neutral, aces (default: khr-pbr-neutral for glTF files, as
                         glTF-Sample-Viewer; none for the procedural scenes, whose lecture light stays below 1)
material:
  --base-color R,G,B     linear albedo (default 0.8,0.3,0.2; multiplies an albedo texture, then default 1,1,1)
  --metallic M           Cook-Torrance metallic in [0,1] (default 0)
  --roughness R          Cook-Torrance roughness in [0.02,1] (default 0.35)
  --specular S           Blinn-Phong specular weight (default 0.5)
  --shininess N          Blinn-Phong exponent (default 64)
textures (used by bump, normalmap-*, debug-* and, for the albedo, fragment):
  --texture NAME         a pattern wrinkle makes with its exact normal map: rivets, bricks, sine, noise, none
                         (default: rivets for the texture-space modes, none otherwise)
  --texture-size N       side of the procedural textures in texels (default 256)
  --albedo FILE          base colour texture (sRGB), any format OpenImageIO reads
  --height FILE          height map (channel 0, white = high)
  --normal FILE          tangent-space normal map (data, never sRGB)
  --normal-convention C  gl (+Y up: OpenGL, glTF; default) or dx (DirectX: green flipped on load)
  --normal-scale S       glTF normal scale: normalize((n*2-1) * (S, S, 1)) (default 1)
  --height-strength S    height of white above black in texels (default 4: the same quantity and default as
                         height2normal --height-strength, so bump mapping agrees with the map it bakes)
  --height-scale H       the parallax modes' depth of black below white, in scene units (default 0: the
                         --height-strength texels of the height map, the height the bump and normal modes see)
)";
}

std::vector<std::string> proceduralSceneNames() { return {"sphere", "torus", "plane", "cube"}; }

namespace {
std::shared_ptr<const Mesh> proceduralMesh(const std::string& name, int tessellation, AssetCache& assets) {
    return assets.get<Mesh>("mesh:" + name + ":" + std::to_string(tessellation), [&]() -> std::shared_ptr<const Mesh> {
        timings::Scope timed("mesh");
        if (name == "sphere") return std::make_shared<Mesh>(makeUvSphere(2 * tessellation, tessellation));
        if (name == "torus") return std::make_shared<Mesh>(makeTorus(2 * tessellation, tessellation));
        if (name == "plane") return std::make_shared<Mesh>(makePlane(tessellation));
        return std::make_shared<Mesh>(makeCube());
    });
}

float clampedFloat(const Args& args, const std::string& name, float fallback, float min, float max) {
    float value = args.getFloat(name, fallback);
    if (value < min || value > max)
        throw UsageError("--" + name + " must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return value;
}
Image8 toRgba8(const Image8& image) {
    if (image.channels == 4) return image;
    Image8 out(image.width, image.height, 4, 255);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = image.at(x, y, image.channels >= 3 ? c : 0);
    return out;
}

render::MaterialMaps proceduralMaps(const Args& args, bool textured, AssetCache& assets) {
    render::MaterialMaps maps = textureFileFlags(args, assets);
    std::string fallback = textured && !args.has("normal") && !args.has("height") ? "rivets" : "none";
    std::vector<std::string> choices = patternNames();
    choices.emplace_back("none");
    std::string pattern = args.getChoice("texture", fallback, choices);
    if (pattern == "none") return maps;
    Pattern p = parsePattern(pattern);
    int size = args.getInt("texture-size", 256, 4, 8192);
    std::string key = pattern + ":" + std::to_string(size);
    if (!maps.height)
        maps.height = assets.get<ImageF>("pattern-height:" + key,
                                         [&] { return std::make_shared<ImageF>(makePatternHeight(p, size)); });
    if (!maps.normal)
        maps.normal = assets.get<Image8>("pattern-normal:" + key + ":" + std::to_string(maps.heightStrength), [&] {
            return std::make_shared<Image8>(makePatternNormalMap(p, size, maps.heightStrength));
        });
    if (!maps.baseColor)
        maps.baseColor = assets.get<Image8>("pattern-albedo:" + key,
                                            [&] { return std::make_shared<Image8>(makePatternAlbedo(p, size)); });
    return maps;
}
} // namespace

void applyLightFlags(const Args& args, render::Scene& scene, glm::vec3 defaultLight) {
    scene.light.position = args.getVec3("light", defaultLight);
    scene.light.color = args.getVec3("light-color", {1.0f, 1.0f, 1.0f});
    scene.light.intensity = clampedFloat(args, "intensity", 3.0f, 0.0f, 1e6f);
    scene.ambient = glm::vec3(clampedFloat(args, "ambient", 0.03f, 0.0f, 1e6f));
    if (auto lights = args.get("lights")) {
        if (args.has("light")) throw UsageError("--light and --lights cannot be given together");
        scene.lights = parseLightList(*lights);
        if (scene.lights.size() > std::size_t(kMaxLights))
            throw UsageError("--lights: at most " + std::to_string(kMaxLights) + " lights");
    }
}

void applyDisplayFlags(const Args& args, render::Scene& scene, Tonemap fallback) {
    scene.exposureEv = clampedFloat(args, "exposure", 0.0f, -64.0f, 64.0f);
    scene.tonemap = parseTonemap(args.getChoice("tonemap", tonemapName(fallback), tonemapNames()));
}

float fieldOfViewFlag(const Args& args) { return clampedFloat(args, "fov", 40.0f, 1.0f, 170.0f); }

void applyCameraFlags(const Args& args, Camera& camera) {
    camera.fovYDegrees = fieldOfViewFlag(args);
    camera.eye = args.getVec3("eye", camera.eye);
    camera.target = args.getVec3("target", camera.target);
    if (glm::length(camera.eye - camera.target) < 1e-4f) throw UsageError("--eye and --target must differ");
}

Material materialFlags(const Args& args) {
    Material material;
    material.baseColor = args.getVec3("base-color", {0.8f, 0.3f, 0.2f});
    material.metallic = clampedFloat(args, "metallic", 0.0f, 0.0f, 1.0f);
    material.roughness = clampedFloat(args, "roughness", 0.35f, 0.02f, 1.0f);
    material.specular = clampedFloat(args, "specular", 0.5f, 0.0f, 1e3f);
    material.shininess = clampedFloat(args, "shininess", 64.0f, 1.0f, 1e4f);
    return material;
}

render::MaterialMaps textureFileFlags(const Args& args, AssetCache& assets) {
    render::MaterialMaps maps;
    maps.normalScale = args.getFloat("normal-scale", 1.0f);
    maps.heightStrength = clampedFloat(args, "height-strength", kDefaultHeightStrength, 0.0f, 1e6f);
    maps.heightScale = clampedFloat(args, "height-scale", 0.0f, 0.0f, 1e6f);
    if (auto file = args.get("albedo"))
        maps.baseColor = assets.get<Image8>("albedo:" + *file,
                                            [&] { return std::make_shared<Image8>(toRgba8(io::readImage8(*file))); });
    if (auto file = args.get("height"))
        maps.height = assets.get<ImageF>("height:" + *file,
                                         [&] { return std::make_shared<ImageF>(io::readImageFloat(*file)); });
    if (auto file = args.get("normal")) {
        const bool dx = args.getChoice("normal-convention", "gl", {"gl", "dx"}) == "dx";
        maps.normal = assets.get<Image8>("normal:" + std::string(dx ? "dx:" : "gl:") + *file, [&] {
            const Image8 stored = io::readImage8(*file);
            if (auto warning = conventionWarning(stored, *file, dx ? GreenAxis::YDown : GreenAxis::YUp))
                std::fprintf(stderr, "wrinkle: warning: %s\n", warning->c_str());
            Image8 normal = toRgba8(stored);
            if (dx)
                for (std::size_t i = 1; i < normal.pixels.size(); i += 4) normal.pixels[i] = uint8_t(255 - normal.pixels[i]);
            return std::make_shared<Image8>(std::move(normal));
        });
    }
    return maps;
}

render::Scene buildScene(const Args& args, const SceneReads& reads, float aspect, AssetCache* cache) {
    AssetCache forThisRequest;
    AssetCache& assets = cache ? *cache : forThisRequest;
    std::string name = args.get("scene", "sphere");
    if (isGltfPath(name)) return buildGltfScene(args, name, reads, aspect, assets);
    std::vector<std::string> choices = proceduralSceneNames();
    choices.emplace_back("a .gltf or .glb file");
    if (std::find(choices.begin(), choices.end() - 1, name) == choices.end() - 1)
        throw UsageError("unknown --scene '" + name + "'; valid: " + joinChoices(choices));
    int tessellation = args.getInt("tessellation", 64, 3, 2048);

    render::Scene scene;
    scene.camera.eye = {0.0f, 0.8f, 3.2f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    applyCameraFlags(args, scene.camera);
    applyLightFlags(args, scene, {3.0f, 4.0f, 5.0f});
    applyDisplayFlags(args, scene, Tonemap::None);

    render::SceneObject object;
    object.mesh = proceduralMesh(name, tessellation, assets);
    object.material = materialFlags(args);
    object.maps = proceduralMaps(args, reads.textures, assets);
    if (object.maps.baseColor) object.material.baseColor = args.getVec3("base-color", {1.0f, 1.0f, 1.0f});
    scene.objects.push_back(std::move(object));
    return scene;
}

} // namespace wrinkle::request
