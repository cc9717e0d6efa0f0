#include "core/timings.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace wrinkle::timings {

namespace {
std::atomic<bool> on{false};
std::mutex lock;
std::vector<Entry>& entries() {
    static std::vector<Entry> list;
    return list;
}
} // namespace

void enable(bool value) { on.store(value, std::memory_order_relaxed); }
bool enabled() { return on.load(std::memory_order_relaxed); }

void add(const char* phase, double milliseconds) {
    if (!enabled()) return;
    std::lock_guard guard(lock);
    for (Entry& e : entries())
        if (e.phase == phase) {
            e.milliseconds += milliseconds;
            ++e.count;
            return;
        }
    entries().push_back({phase, milliseconds, 1});
}

Scope::Scope(const char* phase) : phase_(phase), on_(enabled()) {
    if (on_) start_ = std::chrono::steady_clock::now();
}

Scope::~Scope() {
    if (on_) add(phase_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
}

std::vector<Entry> report() {
    std::lock_guard guard(lock);
    return entries();
}

std::string describe(const std::vector<Entry>& list) {
    std::string out;
    for (const Entry& e : list) {
        char text[128];
        if (e.count > 1) std::snprintf(text, sizeof text, "%s %.1f ms (%lldx)", e.phase.c_str(), e.milliseconds, e.count);
        else std::snprintf(text, sizeof text, "%s %.1f ms", e.phase.c_str(), e.milliseconds);
        out += (out.empty() ? "" : ", ") + std::string(text);
    }
    return out.empty() ? "nothing timed" : out;
}

} // namespace wrinkle::timings
