// A `wrinkle view` process under Xvfb (xvfb-run), driven through its --control file and watched through
// its output — the hand and eye of a person at the window, without sleeps that guess.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace wrinkle::test {

class ViewerProcess {
  public:
    // Starts `wrinkle view ARGS --control <dir>/control` in the background; its output goes to <dir>/out.txt.
    ViewerProcess(const std::filesystem::path& dir, const std::string& args);
    ~ViewerProcess(); // sends quit and waits (then kills) if still running

    // Appends one command line, then waits until the viewer printed "done LINE" (false on timeout).
    bool command(const std::string& line, std::chrono::seconds timeout = std::chrono::seconds(60));
    // Waits until the output contains `text` at or after the offset given (false on timeout).
    bool waitFor(const std::string& text, std::size_t from = 0, std::chrono::seconds timeout = std::chrono::seconds(60));
    std::string output() const;
    // Waits for the process to end and returns its exit code (-1 on timeout).
    int wait(std::chrono::seconds timeout = std::chrono::seconds(60));

  private:
    std::filesystem::path dir_;
    bool finished_ = false;
};

// Every test here needs a real X server: xvfb-run from Debian's xvfb.
bool haveXvfb();

// The fixture of every viewer test: fails at once, saying what to install, where there is no xvfb-run.
class XvfbTest : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!haveXvfb()) FAIL() << "xvfb-run is missing: apt-get install xvfb (scripts/setup.sh does)";
    }
};

} // namespace wrinkle::test
