#include "support/test_env.h"

#include "core/error.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <sys/wait.h>

namespace wrinkle::test {
namespace {
std::filesystem::path requiredEnv(const char* name) {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0')
        throw std::runtime_error(std::string("environment variable ") + name +
                                 " is not set: run the tests through ctest");
    return value;
}
} // namespace

std::filesystem::path sharedAssets() {
    auto dir = requiredEnv("WRINKLE_SHARED_ASSETS");
    if (!std::filesystem::is_directory(dir))
        throw std::runtime_error("shared assets missing: " + dir.string());
    return dir;
}

std::filesystem::path sharedAsset(const std::string& relative) {
    auto path = sharedAssets() / relative;
    if (!std::filesystem::exists(path)) throw std::runtime_error("shared asset missing: " + path.string());
    return path;
}

std::filesystem::path sourceDir() { return requiredEnv("WRINKLE_SOURCE_DIR"); }
std::filesystem::path wrinkleBinary() { return requiredEnv("WRINKLE_BINARY"); }

std::filesystem::path outputDir(const std::string& testName) {
    auto dir = requiredEnv("WRINKLE_TEST_OUTPUT") / testName;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

int runCommand(const std::string& command, std::string* output) {
    std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) throw std::runtime_error("popen failed: " + command);
    std::array<char, 4096> buffer{};
    std::string text;
    while (std::fgets(buffer.data(), int(buffer.size()), pipe) != nullptr) text += buffer.data();
    int status = pclose(pipe);
    if (output != nullptr) *output = text;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

std::vector<std::string> filesIn(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

CliRun runWrinkle(const std::string& arguments) {
    CliRun r;
    r.code = runCommand(quoted(wrinkleBinary()) + " " + arguments, &r.output);
    return r;
}

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

std::string errorOf(const std::function<void()>& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

} // namespace wrinkle::test
