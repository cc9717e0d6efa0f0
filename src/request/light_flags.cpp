// --lights: the command-line form of KHR_lights_punctual lights (see light_flags.h for the syntax).
#include "request/light_flags.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "request/args.h"

namespace wrinkle::request {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, separator)) parts.push_back(part);
    return parts;
}

std::vector<float> numbers(const std::string& value, std::size_t count, const std::string& what) {
    std::vector<float> out;
    for (const std::string& piece : split(value, ',')) {
        std::size_t used = 0;
        float v = 0.0f;
        try {
            v = std::stof(piece, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != piece.size() || !std::isfinite(v)) throw UsageError("--lights: " + what + " is not a number list");
        out.push_back(v);
    }
    if (out.size() != count) throw UsageError("--lights: " + what + " needs " + std::to_string(count) + " numbers");
    return out;
}

PunctualLight parseOne(const std::string& text) {
    std::istringstream in(text);
    std::string type, token;
    in >> type;
    PunctualLight light;
    light.intensity = 1.0f;
    if (type == "point") light.type = LightType::Point;
    else if (type == "spot") light.type = LightType::Spot;
    else if (type == "directional") light.type = LightType::Directional;
    else throw UsageError("--lights: '" + type + "' is not a light type (point, spot, directional)");
    while (in >> token) {
        const auto eq = token.find('=');
        if (eq == std::string::npos) throw UsageError("--lights: '" + token + "' is not key=value");
        const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
        auto vec3 = [&] { auto v = numbers(value, 3, key); return glm::vec3(v[0], v[1], v[2]); };
        auto one = [&] { return numbers(value, 1, key)[0]; };
        if (key == "pos") light.position = vec3();
        else if (key == "dir") light.direction = vec3();
        else if (key == "color") light.color = vec3();
        else if (key == "intensity") light.intensity = one();
        else if (key == "range") light.range = one();
        else if (key == "inner") light.innerConeAngle = one();
        else if (key == "outer") light.outerConeAngle = one();
        else throw UsageError("--lights: unknown key '" + key + "' (pos, dir, color, intensity, range, inner, outer)");
    }
    if (!(glm::length(light.direction) > 0.0f)) throw UsageError("--lights: dir must not be zero");
    light.direction = glm::normalize(light.direction);
    if (light.intensity < 0.0f || light.range < 0.0f) throw UsageError("--lights: intensity and range must be >= 0");
    if (!(light.innerConeAngle >= 0.0f && light.innerConeAngle < light.outerConeAngle && light.outerConeAngle <= 1.5708f))
        throw UsageError("--lights: a spot needs 0 <= inner < outer <= pi/2");
    return light;
}

std::string vec(glm::vec3 v) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%.9g,%.9g,%.9g", double(v.x), double(v.y), double(v.z));
    return buffer;
}

std::string number(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", double(v));
    return buffer;
}

} // namespace

std::vector<PunctualLight> parseLightList(const std::string& text) {
    std::vector<PunctualLight> lights;
    for (const std::string& part : split(text, ';')) {
        if (part.find_first_not_of(" \t") == std::string::npos) continue;
        lights.push_back(parseOne(part));
    }
    if (lights.empty()) throw UsageError("--lights: no light given");
    return lights;
}

std::string formatLightList(const std::vector<PunctualLight>& lights) {
    std::string out;
    for (const PunctualLight& l : lights) {
        if (!out.empty()) out += "; ";
        out += l.type == LightType::Spot ? "spot" : l.type == LightType::Directional ? "directional" : "point";
        if (l.type != LightType::Directional) out += " pos=" + vec(l.position);
        if (l.type != LightType::Point) out += " dir=" + vec(l.direction);
        out += " color=" + vec(l.color) + " intensity=" + number(l.intensity);
        if (l.range > 0.0f) out += " range=" + number(l.range);
        if (l.type == LightType::Spot) out += " inner=" + number(l.innerConeAngle) + " outer=" + number(l.outerConeAngle);
    }
    return out;
}

} // namespace wrinkle::request
