// What every test binary needs from its environment: paths to the shared assets, the wrinkle binary,
// and a scratch folder. Each getter fails the test with a message naming the variable when it is unset.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace wrinkle::test {

// ../shared/assets beside the checkout; a test that needs it and finds it missing fails, naming the path.
std::filesystem::path sharedAssets();
std::filesystem::path sharedAsset(const std::string& relative);
std::filesystem::path sourceDir();
std::filesystem::path wrinkleBinary();
// A fresh folder under the build tree for this test's outputs (kept after the run for inspection).
std::filesystem::path outputDir(const std::string& testName);

// Runs a shell command, returns its exit code; stdout+stderr captured into `output` when given.
int runCommand(const std::string& command, std::string* output = nullptr);

// A run of the real wrinkle binary: `arguments` as a shell would split them, stdout+stderr captured.
struct CliRun {
    int code;
    std::string output;
};
CliRun runWrinkle(const std::string& arguments);
// A path in single quotes, for the shell.
std::string quoted(const std::filesystem::path& path);

// The message of the wrinkle::Error that `call` throws, or "no error".
std::string errorOf(const std::function<void()>& call);

// Whole files as bytes, and a folder's file names sorted: for tests that check what was (not) written.
std::string readBytes(const std::filesystem::path& path);
void writeBytes(const std::filesystem::path& path, const std::string& bytes);
std::vector<std::string> filesIn(const std::filesystem::path& dir);

} // namespace wrinkle::test
