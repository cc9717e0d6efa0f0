#include "request/args.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace wrinkle::request {

std::string joinChoices(const std::vector<std::string>& choices) {
    std::string out;
    for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
    return out;
}

Args::Args(const std::vector<std::string>& argv, std::set<std::string> switches, std::set<std::string> options) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& arg = argv[i];
        if (arg.size() < 3 || arg.rfind("--", 0) != 0) {
            positionals_.push_back(arg);
            continue;
        }
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (switches.count(name) != 0) {
            if (inlineValue) throw UsageError("--" + name + " takes no value");
            flags_.insert(name);
        } else if (options.count(name) != 0) {
            if (!inlineValue) {
                if (i + 1 >= argv.size()) throw UsageError("--" + name + " needs a value");
                inlineValue = argv[++i];
            }
            values_[name] = *inlineValue;
        } else {
            throw UsageError("unknown option --" + name + " (see --help)");
        }
    }
}

std::optional<std::string> Args::get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
    return get(name).value_or(fallback);
}

namespace {
template <typename T>
bool parseNumber(const std::string& text, T& out) {
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end;
}

float parseFloat(const std::string& name, const std::string& text) {
    // from_chars for float is missing in some libstdc++ builds of Debian 12's era: use strtof strictly.
    char* end = nullptr;
    float value = std::strtof(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
        throw UsageError("--" + name + " expects a finite number, got '" + text + "'");
    return value;
}
} // namespace

int Args::getInt(const std::string& name, int fallback, int min, int max) const {
    auto text = get(name);
    if (!text) return fallback;
    int value = 0;
    if (!parseNumber(*text, value) || value < min || value > max)
        throw UsageError("--" + name + " expects an integer in [" + std::to_string(min) + ", " +
                         std::to_string(max) + "], got '" + *text + "'");
    return value;
}

float Args::getFloat(const std::string& name, float fallback) const {
    auto text = get(name);
    return text ? parseFloat(name, *text) : fallback;
}

glm::vec3 Args::getVec3(const std::string& name, glm::vec3 fallback) const {
    auto text = get(name);
    if (!text) return fallback;
    std::vector<std::string> parts;
    std::stringstream stream(*text);
    for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
    if (parts.size() != 3) throw UsageError("--" + name + " expects X,Y,Z, got '" + *text + "'");
    return {parseFloat(name, parts[0]), parseFloat(name, parts[1]), parseFloat(name, parts[2])};
}

glm::ivec2 Args::getSize(const std::string& name, glm::ivec2 fallback, int maxSide) const {
    auto text = get(name);
    if (!text) return fallback;
    auto x = text->find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || !parseNumber(text->substr(0, x), w) || !parseNumber(text->substr(x + 1), h))
        throw UsageError("--" + name + " expects WIDTHxHEIGHT, got '" + *text + "'");
    if (w < 1 || h < 1 || w > maxSide || h > maxSide)
        throw UsageError("--" + name + " " + *text + " is out of range: each side must be in [1, " +
                         std::to_string(maxSide) + "]");
    return {w, h};
}

std::string Args::getChoice(const std::string& name, const std::string& fallback,
                            const std::vector<std::string>& choices) const {
    std::string value = get(name, fallback);
    for (const auto& c : choices)
        if (c == value) return value;
    throw UsageError("unknown --" + name + " '" + value + "'; valid: " + joinChoices(choices));
}

bool wantsHelp(const std::vector<std::string>& argv) {
    for (const auto& a : argv)
        if (a == "-h" || a == "--help") return true;
    return false;
}

} // namespace wrinkle::request
