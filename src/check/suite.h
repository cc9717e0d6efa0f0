// A `wrinkle check` suite: cases read from a TOML file (toml++), each a name, the `render` flags that draw it,
// a golden image, tolerances and an optional must-fail twin, with suite-wide defaults. Every path in a suite
// is relative to the suite file. The format is documented in README.md ("wrinkle check") and by example in
// tests/golden/suite.toml.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "compare/tolerance.h"

namespace wrinkle::check {

// A suite that cannot be used: "FILE:LINE: what is wrong" (exit status 2).
class SuiteError : public std::runtime_error {
  public:
    explicit SuiteError(const std::string& message) : std::runtime_error(message) {}
};

// `render` flag name (without "--") -> value as a command line would give it; "" for a switch.
using RenderFlags = std::map<std::string, std::string>;

struct SuiteCase {
    std::string name;
    int line = 0; // of its [[case]] header, for messages
    std::string description;
    RenderFlags render; // the defaults' flags, then the case's own over them
    std::filesystem::path golden;
    compare::Tolerances tolerances;
    // The twin's flags over the case's; it must break the tolerance against the same golden.
    std::optional<RenderFlags> twin;
    std::string twinLabel; // "variant=flip-green", for messages
};

struct Suite {
    std::filesystem::path file;
    std::vector<SuiteCase> cases; // in file order
};

// The tolerances a case has when neither it nor the suite's defaults name any (README: "robust goldens").
compare::Tolerances builtInTolerances();

// Throws SuiteError naming the file and line: a TOML syntax error, an unknown key, a tolerance out of range, a
// render flag `wrinkle render` does not take, a scene or texture file that does not exist, a duplicate name.
Suite loadSuite(const std::filesystem::path& file);

// The flags as `render` arguments: "--name", "value", ... (switches without a value).
std::vector<std::string> renderArguments(const RenderFlags& flags);
std::string describeFlags(const RenderFlags& flags); // "variant=flip-green msaa=1"

} // namespace wrinkle::check
