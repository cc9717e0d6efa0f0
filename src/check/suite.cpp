#include "check/suite.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>

#include <toml++/toml.h>

#include "request/render_request.h"
#include "request/scene_builder.h"

namespace wrinkle::check {

namespace fs = std::filesystem;

namespace {

// Where a node or key sits, for messages: "suite.toml:12: ".
struct Place {
    const fs::path& file;
    std::string at(const toml::source_region& region) const {
        return file.string() + ":" + std::to_string(region.begin.line) + ": ";
    }
};

std::string listOf(const std::set<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

void rejectUnknownKeys(const toml::table& table, const std::set<std::string>& known, const std::string& where,
                       const Place& place) {
    for (auto&& [key, node] : table)
        if (known.count(std::string(key.str())) == 0)
            throw SuiteError(place.at(key.source()) + "unknown key '" + std::string(key.str()) + "' in " + where +
                             " (valid: " + listOf(known) + ")");
}

const toml::table& tableAt(const toml::node& node, const std::string& what, const Place& place) {
    if (const toml::table* t = node.as_table()) return *t;
    throw SuiteError(place.at(node.source()) + what + " must be a table, e.g. " + what + " = { ... }");
}

std::string stringAt(const toml::node& node, const std::string& what, const Place& place) {
    if (auto s = node.value_exact<std::string>()) return *s;
    throw SuiteError(place.at(node.source()) + what + " must be a string");
}

std::string numberText(const toml::node& node) {
    if (auto i = node.value_exact<int64_t>()) return std::to_string(*i);
    char text[32];
    auto [end, ec] = std::to_chars(text, text + sizeof text, *node.value<double>());
    return std::string(text, ec == std::errc() ? end : text);
}

std::string shortest(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// A TOML value as the flag's text: strings as they are, numbers shortest, arrays joined by commas
// (light = [3, 4, 5] is --light 3,4,5); booleans switch a switch.
std::optional<std::string> flagText(const std::string& name, const toml::node& node, const Place& place) {
    const bool isSwitch = request::renderSwitchNames().count(name) != 0;
    if (auto b = node.value_exact<bool>()) {
        if (!isSwitch) throw SuiteError(place.at(node.source()) + "render flag '" + name + "' takes a value, not true/false");
        return *b ? std::optional<std::string>("") : std::nullopt;
    }
    if (isSwitch) throw SuiteError(place.at(node.source()) + "render switch '" + name + "' takes true or false");
    if (auto s = node.value_exact<std::string>()) return *s;
    if (node.is_number()) return numberText(node);
    if (const toml::array* array = node.as_array()) {
        std::string joined;
        for (const toml::node& item : *array) {
            if (!item.is_number() && !item.is_string())
                throw SuiteError(place.at(item.source()) + "render flag '" + name + "': array items must be numbers");
            joined += (joined.empty() ? "" : ",") + (item.is_string() ? *item.value<std::string>() : numberText(item));
        }
        return joined;
    }
    throw SuiteError(place.at(node.source()) + "render flag '" + name + "' must be a string, number, array or boolean");
}

// A file a flag names, made relative to the suite's folder; it must exist now.
std::string resolvedPath(const std::string& name, const std::string& value, const toml::node& node,
                         const Place& place) {
    const auto& procedural = request::proceduralSceneNames();
    if (name == "scene" && std::find(procedural.begin(), procedural.end(), value) != procedural.end()) return value;
    fs::path path = fs::path(value).is_absolute() ? fs::path(value) : place.file.parent_path() / value;
    if (!fs::is_regular_file(path))
        throw SuiteError(place.at(node.source()) + name + " file '" + value + "' does not exist (looked for " +
                         path.string() + ")");
    return path.string();
}

RenderFlags renderFlags(const toml::table& table, const std::string& where, const Place& place) {
    static const std::set<std::string> notInSuites = {"output", "all-modes"};
    RenderFlags flags;
    for (auto&& [key, node] : table) {
        std::string name(key.str());
        bool known = request::renderOptionNames().count(name) != 0 || request::renderSwitchNames().count(name) != 0;
        if (!known || notInSuites.count(name) != 0)
            throw SuiteError(place.at(key.source()) + (known ? "render flag '" + name + "' is not for suites (check " +
                                                                   "writes the images itself)"
                                                             : "unknown render flag '" + name + "' in " + where +
                                                                   " (the flags of `wrinkle render --help`, without --)"));
        auto text = flagText(name, node, place);
        if (!text) continue;
        const auto& files = request::renderFileOptionNames();
        if (std::find(files.begin(), files.end(), name) != files.end()) *text = resolvedPath(name, *text, node, place);
        flags[name] = *text;
    }
    return flags;
}

compare::Tolerances tolerances(const toml::table& table, const Place& place) {
    compare::Tolerances out;
    for (auto&& [key, node] : table) {
        std::string name(key.str());
        const compare::ToleranceInfo* info = compare::findTolerance(name);
        if (!info && name != "threshold") {
            std::set<std::string> names{"threshold"};
            for (const auto& t : compare::toleranceTable()) names.insert(t.name);
            throw SuiteError(place.at(key.source()) + "unknown tolerance '" + name + "' (valid: " + listOf(names) + ")");
        }
        auto value = node.value<double>();
        double lowest = info ? info->lowest : 0.0, highest = info ? info->highest : 255.0;
        if (!node.is_number() || !value || !(*value >= lowest && *value <= highest))
            throw SuiteError(place.at(node.source()) + "bad tolerance " + name + " = " +
                             (node.is_number() ? numberText(node) : std::string("(not a number)")) + ": must be a number in [" +
                             shortest(lowest) + ", " + shortest(highest) + "]");
        if (info) out[name] = *value;
        else out.threshold = *value;
    }
    return out;
}

struct Defaults {
    fs::path goldens;
    RenderFlags render;
    compare::Tolerances tolerances = builtInTolerances();
};

Defaults readDefaults(const toml::table* table, const Place& place) {
    Defaults d;
    d.goldens = place.file.parent_path();
    if (!table) return d;
    rejectUnknownKeys(*table, {"goldens", "render", "tolerance"}, "[defaults]", place);
    if (const toml::node* g = table->get("goldens")) d.goldens = place.file.parent_path() / stringAt(*g, "goldens", place);
    if (const toml::node* r = table->get("render")) d.render = renderFlags(tableAt(*r, "render", place), "[defaults]", place);
    if (const toml::node* t = table->get("tolerance"))
        d.tolerances = tolerances(tableAt(*t, "tolerance", place), place);
    return d;
}

bool validName(const std::string& name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '-' || c == '_' || c == '.';
    }) && name[0] != '.';
}

SuiteCase readCase(const toml::table& table, const Defaults& defaults, const Place& place) {
    SuiteCase c;
    c.line = int(table.source().begin.line);
    rejectUnknownKeys(table, {"name", "description", "render", "tolerance", "twin", "golden"}, "[[case]]", place);
    const toml::node* name = table.get("name");
    if (!name) throw SuiteError(place.at(table.source()) + "a [[case]] needs a name");
    c.name = stringAt(*name, "name", place);
    if (!validName(c.name))
        throw SuiteError(place.at(name->source()) + "case name '" + c.name +
                         "' must be letters, digits, '-', '_' or '.' (it names files)");
    if (const toml::node* d = table.get("description")) c.description = stringAt(*d, "description", place);
    c.render = defaults.render;
    if (const toml::node* r = table.get("render"))
        for (auto& [k, v] : renderFlags(tableAt(*r, "render", place), "case '" + c.name + "'", place)) c.render[k] = v;
    c.tolerances = defaults.tolerances;
    if (const toml::node* t = table.get("tolerance")) c.tolerances = tolerances(tableAt(*t, "tolerance", place), place).over(c.tolerances);
    if (const toml::node* t = table.get("twin")) {
        c.twin = renderFlags(tableAt(*t, "twin", place), "the twin of '" + c.name + "'", place);
        if (c.twin->empty()) throw SuiteError(place.at(t->source()) + "a twin must change at least one flag");
        c.twinLabel = describeFlags(*c.twin);
    }
    c.golden = defaults.goldens / (c.name + ".png");
    if (const toml::node* g = table.get("golden")) c.golden = place.file.parent_path() / stringAt(*g, "golden", place);
    return c;
}

} // namespace

// From scripts/check_robustness.sh on wrinkle's golden suite (goldens made at llvmpipe's defaults, 256-bit
// vectors): at 128-bit vectors one case of 18 moves, sphere-bump-bricks-ct, by mean 0.048 with 40 of 16384 pixels
// (0.0024) more than a step off, one of them by 105 — so no max-abs survives a change of CPU; one thread moves
// nothing. The weakest must-fail twin (msaa=1 on sphere-fragment-msaa4) is at mean 0.316 and 0.0212 over. The
// limits sit between: 2x and 4x above the drift, 3x and 2x below that twin.
compare::Tolerances builtInTolerances() {
    compare::Tolerances t;
    t["max-mean"] = 0.1;
    t["max-over"] = 0.01;
    return t;
}

Suite loadSuite(const fs::path& file) {
    Place place{file};
    toml::table root;
    try {
        root = toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        if (!fs::exists(file)) throw SuiteError(file.string() + ": no such suite file");
        throw SuiteError(place.at(e.source()) + std::string(e.description()));
    }
    rejectUnknownKeys(root, {"defaults", "case"}, "the suite (top level: [defaults] and [[case]])", place);
    const toml::node* defaultsNode = root.get("defaults");
    Defaults defaults = readDefaults(defaultsNode ? &tableAt(*defaultsNode, "defaults", place) : nullptr, place);
    Suite suite;
    suite.file = file;
    const toml::node* cases = root.get("case");
    if (!cases) throw SuiteError(file.string() + ": no [[case]] in the suite");
    const toml::array* array = cases->as_array();
    if (!array) throw SuiteError(place.at(cases->source()) + "cases are written [[case]] (an array of tables)");
    std::set<std::string> names;
    for (const toml::node& node : *array) {
        SuiteCase c = readCase(tableAt(node, "[[case]]", place), defaults, place);
        if (!names.insert(c.name).second)
            throw SuiteError(file.string() + ":" + std::to_string(c.line) + ": a second case named '" + c.name + "'");
        suite.cases.push_back(std::move(c));
    }
    return suite;
}

std::vector<std::string> renderArguments(const RenderFlags& flags) {
    std::vector<std::string> argv;
    for (const auto& [name, value] : flags) {
        argv.push_back("--" + name);
        if (request::renderSwitchNames().count(name) == 0) argv.push_back(value);
    }
    return argv;
}

std::string describeFlags(const RenderFlags& flags) {
    std::string out;
    for (const auto& [name, value] : flags) out += (out.empty() ? "" : " ") + name + (value.empty() ? "" : "=" + value);
    return out;
}

} // namespace wrinkle::check
