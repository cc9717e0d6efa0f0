// The viewer's control file: commands appended to a file, one per line — the scripted hand on the controls
// for tests and automation. Reading never blocks and never fails the viewer: a bad line is reported and
// skipped.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace wrinkle::viewer {

class ControlFile {
  public:
    explicit ControlFile(std::filesystem::path path) : path_(std::move(path)) {}
    // The complete lines appended since the last call (a line without its newline yet waits).
    std::vector<std::string> newLines();

  private:
    std::filesystem::path path_;
    std::size_t offset_ = 0;
};

struct ControlCommand {
    std::string verb; // screenshot, reload, resize, mode, brdf, variant, set, frames, quit, split, split-at,
                      // animation, time, play, pause, speed
    std::vector<std::string> args; // checked for count; numbers in `numbers`
    std::vector<int> numbers;      // resize: width, height; frames: count
    double fraction = 0.0;         // split-at: the divider's place, 0..1
};

// Parses one line; a string (the reason, for a person) when the line is not a command.
std::variant<ControlCommand, std::string> parseControlLine(const std::string& line);

const char* controlFileHelp();

} // namespace wrinkle::viewer
