#include "viewer/viewer_process.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/test_env.h"

namespace wrinkle::test {

namespace {
std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}
} // namespace

bool haveXvfb() { return runCommand("command -v xvfb-run") == 0; }

ViewerProcess::ViewerProcess(const std::filesystem::path& dir, const std::string& args) : dir_(dir) {
    std::ofstream(dir_ / "control").close();
    std::filesystem::remove(dir_ / "rc");
    // -a: a free display number; the process's exit code lands in rc when it ends.
    std::string cmd = "(xvfb-run -a -s '-screen 0 1280x1024x24' " + wrinkleBinary().string() + " view " + args +
                      " --control " + (dir_ / "control").string() + " > " + (dir_ / "out.txt").string() +
                      " 2>&1; echo $? > " + (dir_ / "rc.tmp").string() + " && mv " + (dir_ / "rc.tmp").string() +
                      " " + (dir_ / "rc").string() + ") &";
    std::system(cmd.c_str());
}

ViewerProcess::~ViewerProcess() {
    if (finished_) return;
    std::ofstream(dir_ / "control", std::ios::app) << "quit\n";
    if (wait(std::chrono::seconds(20)) < 0) runCommand("pkill -f '" + (dir_ / "control").string() + "'");
}

std::string ViewerProcess::output() const { return readFile(dir_ / "out.txt"); }

bool ViewerProcess::waitFor(const std::string& text, std::size_t from, std::chrono::seconds timeout) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        std::string out = output();
        if (out.size() > from && out.find(text, from) != std::string::npos) return true;
        if (std::filesystem::exists(dir_ / "rc")) return false; // it ended without saying it
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

bool ViewerProcess::command(const std::string& line, std::chrono::seconds timeout) {
    std::size_t from = output().size();
    std::ofstream(dir_ / "control", std::ios::app) << line << "\n";
    return waitFor("done " + line, from, timeout);
}

int ViewerProcess::wait(std::chrono::seconds timeout) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (std::filesystem::exists(dir_ / "rc")) {
            finished_ = true;
            return std::atoi(readFile(dir_ / "rc").c_str());
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
}

} // namespace wrinkle::test
