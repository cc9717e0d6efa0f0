#include "viewer/control_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

namespace wrinkle::viewer {

std::vector<std::string> ControlFile::newLines() {
    std::vector<std::string> lines;
    std::ifstream in(path_, std::ios::binary);
    if (!in) return lines;
    in.seekg(std::streamoff(offset_));
    std::string pending;
    for (char c; in.get(c);) {
        pending += c;
        if (c == '\n') {
            offset_ += pending.size();
            pending.pop_back();
            if (!pending.empty() && pending.back() == '\r') pending.pop_back();
            if (!pending.empty()) lines.push_back(pending);
            pending.clear();
        }
    }
    return lines;
}

namespace {
struct Arity {
    std::size_t words;    // arguments after the verb
    std::size_t numbers;  // how many of them are positive integers (checked)
    std::size_t most = 0; // more words allowed, up to this many (0: exactly `words`)
    bool fraction = false; // the first argument is a number from 0 to 1 (checked)
};

const std::map<std::string, Arity>& verbs() {
    static const std::map<std::string, Arity> table = {
        {"screenshot", {1, 0}}, {"reload", {0, 0}}, {"resize", {2, 2}},       {"mode", {1, 0}},
        {"brdf", {1, 0}},       {"variant", {1, 0}}, {"set", {2, 0}},         {"frames", {1, 1}},
        {"quit", {0, 0}},       {"split", {1, 0, 2}}, {"split-at", {1, 0, 0, true}},
        {"animation", {1, 0}},  {"time", {1, 0}},   {"play", {0, 0}},         {"pause", {0, 0}},
        {"speed", {1, 0}},      {"open", {1, 0, 64}}, {"specular-aa", {1, 0}}};
    return table;
}

std::optional<double> fraction(const std::string& word) {
    double value = 0;
    auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size() || !(value >= 0.0 && value <= 1.0)) return std::nullopt;
    return value;
}

std::optional<int> positiveInt(const std::string& word) {
    int value = 0;
    auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size() || value < 1 || value > 100000) return std::nullopt;
    return value;
}
} // namespace

std::variant<ControlCommand, std::string> parseControlLine(const std::string& line) {
    std::istringstream in(line);
    ControlCommand command;
    in >> command.verb;
    auto it = verbs().find(command.verb);
    if (it == verbs().end()) return "unknown command '" + command.verb + "' (see wrinkle view --help)";
    const Arity& arity = it->second;
    for (std::string word; in >> word;) command.args.push_back(word);
    // `set`'s value is the rest of the line: file names may contain spaces.
    if (command.verb == "set" && command.args.size() > 2) {
        std::string value = line.substr(line.find(command.args[1], line.find(command.args[0]) + command.args[0].size()));
        while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back()))) value.pop_back();
        command.args.resize(1);
        command.args.push_back(value);
    }
    std::size_t most = std::max(arity.words, arity.most);
    if (command.args.size() < arity.words || command.args.size() > most)
        return command.verb + " takes " + std::to_string(arity.words) +
               (most > arity.words ? " to " + std::to_string(most) : std::string()) + " argument(s), got " +
               std::to_string(command.args.size());
    if (arity.fraction) {
        auto value = fraction(command.args[0]);
        if (!value) return command.verb + ": '" + command.args[0] + "' is not a number from 0 to 1";
        command.fraction = *value;
    }
    for (std::size_t i = 0; i < arity.numbers; ++i) {
        auto value = positiveInt(command.args[i]);
        if (!value) return command.verb + ": '" + command.args[i] + "' is not a whole number from 1 to 100000";
        command.numbers.push_back(*value);
    }
    return command;
}

const char* controlFileHelp() {
    return R"(  --control FILE         read commands appended to FILE, one per line, and print "wrinkle view: done LINE"
                         after each (a command that fails prints why first, and the viewer keeps drawing
                         the last state that drew):
                           screenshot PATH | reload | resize W H | mode NAME | brdf NAME | variant NAME |
                           specular-aa none|toksvig|kaplanyan |
                           set OPTION VALUE (any scene flag of render, e.g. set normal map.png, set texture
                           bricks, set scene model.glb) | frames N (draw N more, then say done) | quit |
                           split off|MODE|brdf NAME|variant NAME|specular-aa NAME (the right half: the left's
                           settings with that one change; prints the two halves' mean difference) |
                           split-at X (0..1) |
                           open [model|albedo|normal|height] PATH (loads off the frame; the old scene draws
                           until the new one is ready, and stays when the file fails)
                         animated glTF files: animation N|NAME|off | time SECONDS | play | pause |
                           speed FACTOR (the first clip plays from the start unless --animation/--time)
)";
}

} // namespace wrinkle::viewer
