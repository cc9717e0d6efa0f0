// A small command-line reader shared by every sub-command: "--name value", "--name=value", switches,
// positionals. Misuse throws UsageError, which main() turns into exit code 2 with the message.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace wrinkle::request {

class UsageError : public std::runtime_error {
  public:
    explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

class Args {
  public:
    // `switches` take no value (e.g. "--invert"); every other "--name" takes one.
    Args(const std::vector<std::string>& argv, std::set<std::string> switches, std::set<std::string> options);

    bool has(const std::string& name) const { return values_.count(name) != 0 || flags_.count(name) != 0; }
    bool flag(const std::string& name) const { return flags_.count(name) != 0; }
    std::optional<std::string> get(const std::string& name) const;
    std::string get(const std::string& name, const std::string& fallback) const;
    int getInt(const std::string& name, int fallback, int min, int max) const;
    float getFloat(const std::string& name, float fallback) const;
    glm::vec3 getVec3(const std::string& name, glm::vec3 fallback) const; // "X,Y,Z"
    // "WxH", each side in [1, maxSide].
    glm::ivec2 getSize(const std::string& name, glm::ivec2 fallback, int maxSide) const;
    // One of `choices`; otherwise a UsageError listing them.
    std::string getChoice(const std::string& name, const std::string& fallback,
                          const std::vector<std::string>& choices) const;
    const std::vector<std::string>& positionals() const { return positionals_; }

  private:
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
    std::vector<std::string> positionals_;
};

std::string joinChoices(const std::vector<std::string>& choices);

// True when any argument is -h or --help (checked before parsing, so help works beside any mistake).
bool wantsHelp(const std::vector<std::string>& argv);

} // namespace wrinkle::request
