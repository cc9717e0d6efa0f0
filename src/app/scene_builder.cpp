#include "app/scene_builder.h"

#include <memory>

#include "core/error.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "io/image_io.h"

namespace wrinkle::app {

const std::vector<std::string>& sceneOptionNames() {
    static const std::vector<std::string> names = {
        "scene",     "tessellation", "light",     "light-color", "intensity",    "ambient",
        "eye",       "target",       "fov",       "base-color",  "metallic",     "roughness",
        "specular",  "shininess",    "texture",   "texture-size", "albedo",      "height",
        "normal",    "normal-scale", "height-strength", "normal-convention"};
    return names;
}

const char* sceneOptionsHelp() {
    return R"(scene:
  --scene NAME           sphere (default), torus, plane, cube
  --tessellation N       rings of the sphere / tube segments of the torus (default 64; 3..2048)
camera and light (world space):
  --eye X,Y,Z            camera position (default 0,0.8,3.2)
  --target X,Y,Z         point the camera looks at (default 0,0,0)
  --fov DEGREES          vertical field of view (default 40)
  --light X,Y,Z          point light position (default 3,4,5)
  --light-color R,G,B    linear light colour (default 1,1,1)
  --intensity I          light radiance = colour x intensity, no distance fall-off (default 3)
  --ambient A            ambient radiance (default 0.03)
material:
  --base-color R,G,B     linear albedo (default 0.8,0.3,0.2; multiplies an albedo texture, then default 1,1,1)
  --metallic M           Cook-Torrance metallic in [0,1] (default 0)
  --roughness R          Cook-Torrance roughness in [0.02,1] (default 0.35)
  --specular S           Blinn-Phong specular weight (default 0.5)
  --shininess N          Blinn-Phong exponent (default 64)
textures (used by bump, normalmap-*, debug-* and, for the albedo, fragment):
  --texture NAME         a pattern wrinkle makes with its exact normal map: rivets, bricks, sine, none
                         (default: rivets for the texture-space modes, none otherwise)
  --texture-size N       side of the procedural textures in texels (default 256)
  --albedo FILE          base colour texture (sRGB), any format OpenImageIO reads
  --height FILE          height map (channel 0, white = high)
  --normal FILE          tangent-space normal map (data, never sRGB)
  --normal-convention C  gl (+Y up: OpenGL, glTF; default) or dx (DirectX: green flipped on load)
  --normal-scale S       glTF normal scale: normalize((n*2-1) * (S, S, 1)) (default 1)
  --height-strength S    height of white above black in texels (default 16; as height2normal --strength)
)";
}

std::vector<std::string> proceduralSceneNames() { return {"sphere", "torus", "plane", "cube"}; }

namespace {
std::shared_ptr<const Mesh> proceduralMesh(const std::string& name, int tessellation) {
    if (name == "sphere") return std::make_shared<Mesh>(makeUvSphere(2 * tessellation, tessellation));
    if (name == "torus") return std::make_shared<Mesh>(makeTorus(2 * tessellation, tessellation));
    if (name == "plane") return std::make_shared<Mesh>(makePlane(tessellation));
    return std::make_shared<Mesh>(makeCube());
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

render::MaterialMaps materialMaps(const Args& args, bool textured) {
    render::MaterialMaps maps;
    maps.normalScale = args.getFloat("normal-scale", 1.0f);
    maps.heightStrength = clampedFloat(args, "height-strength", 16.0f, 0.0f, 1e6f);
    std::string fallback = textured && !args.has("normal") && !args.has("height") ? "rivets" : "none";
    std::vector<std::string> choices = patternNames();
    choices.emplace_back("none");
    std::string pattern = args.getChoice("texture", fallback, choices);
    if (pattern != "none") {
        Pattern p = parsePattern(pattern);
        int size = args.getInt("texture-size", 256, 4, 8192);
        maps.height = std::make_shared<ImageF>(makePatternHeight(p, size));
        maps.normal = std::make_shared<Image8>(makePatternNormalMap(p, size, maps.heightStrength));
        maps.baseColor = std::make_shared<Image8>(makePatternAlbedo(p, size));
    }
    if (auto file = args.get("albedo")) maps.baseColor = std::make_shared<Image8>(toRgba8(io::readImage8(*file)));
    if (auto file = args.get("height")) maps.height = std::make_shared<ImageF>(io::readImageFloat(*file));
    if (auto file = args.get("normal")) {
        Image8 normal = toRgba8(io::readImage8(*file));
        if (args.getChoice("normal-convention", "gl", {"gl", "dx"}) == "dx")
            for (std::size_t i = 1; i < normal.pixels.size(); i += 4) normal.pixels[i] = uint8_t(255 - normal.pixels[i]);
        maps.normal = std::make_shared<Image8>(std::move(normal));
    }
    return maps;
}
} // namespace

render::Scene buildScene(const Args& args, bool textured) {
    render::Scene scene;
    std::string name = args.getChoice("scene", "sphere", proceduralSceneNames());
    int tessellation = args.getInt("tessellation", 64, 3, 2048);

    scene.camera.eye = args.getVec3("eye", {0.0f, 0.8f, 3.2f});
    scene.camera.target = args.getVec3("target", {0.0f, 0.0f, 0.0f});
    if (glm::length(scene.camera.eye - scene.camera.target) < 1e-4f)
        throw UsageError("--eye and --target must differ");
    scene.camera.fovYDegrees = clampedFloat(args, "fov", 40.0f, 1.0f, 170.0f);
    scene.light.position = args.getVec3("light", {3.0f, 4.0f, 5.0f});
    scene.light.color = args.getVec3("light-color", {1.0f, 1.0f, 1.0f});
    scene.light.intensity = clampedFloat(args, "intensity", 3.0f, 0.0f, 1e6f);
    scene.ambient = glm::vec3(clampedFloat(args, "ambient", 0.03f, 0.0f, 1e6f));

    Material material;
    material.baseColor = args.getVec3("base-color", {0.8f, 0.3f, 0.2f});
    material.metallic = clampedFloat(args, "metallic", 0.0f, 0.0f, 1.0f);
    material.roughness = clampedFloat(args, "roughness", 0.35f, 0.02f, 1.0f);
    material.specular = clampedFloat(args, "specular", 0.5f, 0.0f, 1e3f);
    material.shininess = clampedFloat(args, "shininess", 64.0f, 1.0f, 1e4f);

    render::SceneObject object;
    object.mesh = proceduralMesh(name, tessellation);
    object.material = material;
    object.maps = materialMaps(args, textured);
    if (object.maps.baseColor) object.material.baseColor = args.getVec3("base-color", {1.0f, 1.0f, 1.0f});
    scene.objects.push_back(std::move(object));
    return scene;
}

} // namespace wrinkle::app
