// wrinkle: the normal-mapping lecture, executable. Dispatches to one sub-command per verb.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "request/args.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/timings.h"

namespace {
constexpr const char* kUsage = R"(usage: wrinkle COMMAND [options]   (wrinkle COMMAND --help for its options)

commands:
  render         render a scene headless to an image (PNG, EXR, TIFF)
  height2normal  convert a height map into a normal map
  normal2height  integrate a normal map back into a height map (the inverse of height2normal)
  inspect        a normal map's green convention (OpenGL/DirectX) and encoding faults; --fix converts it
  tangents       write a glTF model back with wrinkle's tangent frames (TANGENT attributes)
  compare        compare two images: metrics, thresholds, diff pictures (exit 1 when over)
  bench          GPU time per frame of each mode, against flat in the same run
  check          image CI: render a suite of scenes, compare with goldens, JUnit XML, HTML report
  view           interactive viewer (GLFW window): orbit camera, mode keys, hot reload, screenshots

every command takes --timings: at the end it prints where its time went, phase by phase, on stderr
)";

// Runs the command; prints "--timings" at the end, whatever way it ends.
struct TimingsReport {
    std::string command;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    ~TimingsReport() {
        if (!wrinkle::timings::enabled()) return;
        double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        auto entries = wrinkle::timings::report();
        double timed = 0.0;
        for (const auto& e : entries) timed += e.milliseconds;
        std::fprintf(stderr, "wrinkle %s: timings: %s; other %.1f ms; total %.1f ms from main (phases run on worker "
                     "threads add up over the threads)\n",
                     command.c_str(), wrinkle::timings::describe(entries).c_str(), std::max(0.0, total - timed), total);
    }
};
} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::fputs(kUsage, args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    std::string command = args[0];
    args.erase(args.begin());
    if (auto at = std::find(args.begin(), args.end(), "--timings"); at != args.end()) {
        args.erase(at);
        wrinkle::timings::enable(true);
    }
    TimingsReport timingsReport{command};
    try {
        if (command == "render") return wrinkle::app::runRender(args);
        if (command == "height2normal") return wrinkle::app::runHeight2Normal(args);
        if (command == "normal2height") return wrinkle::app::runNormal2Height(args);
        if (command == "inspect") return wrinkle::app::runInspect(args);
        if (command == "tangents") return wrinkle::app::runTangents(args);
        if (command == "compare") return wrinkle::app::runCompare(args);
        if (command == "bench") return wrinkle::app::runBench(args);
        if (command == "view") return wrinkle::app::runView(args);
        if (command == "check") return wrinkle::app::runCheck(args);
        std::fprintf(stderr, "wrinkle: unknown command '%s'\n%s", command.c_str(), kUsage);
        return 2;
    } catch (const wrinkle::request::UsageError& e) {
        std::fprintf(stderr, "wrinkle %s: %s\n", command.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "wrinkle %s: %s\n", command.c_str(), e.what());
        return 1;
    }
}
