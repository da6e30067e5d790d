// A watcher thread waits for SIGINT and SIGTERM (blocked in every other thread) and runs the cleanups.
#include "common/interrupt.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <thread>

namespace hamilton {

namespace {

std::atomic<bool> g_interrupted{false};
std::mutex g_cleanups_mu;
std::map<std::uint64_t, std::function<void()>> g_cleanups;  // by registration, oldest first
std::uint64_t g_next_id = 0;
std::mutex g_deferred_mu;  // held by InterruptDeferred, and by the watcher before it cleans up
std::mutex g_install_mu;
bool g_installed = false;

void watch(sigset_t signals) {
    int sig = 0;
    if (sigwait(&signals, &sig) != 0) return;
    g_interrupted = true;
    {
        // a commit under way finishes first; then nothing registered changes any more
        std::lock_guard<std::mutex> deferred(g_deferred_mu);
        std::lock_guard<std::mutex> lock(g_cleanups_mu);
        for (auto c = g_cleanups.rbegin(); c != g_cleanups.rend(); ++c) {
            try {
                c->second();
            } catch (...) {
                // the others still run
            }
        }
        const char* name = sig == SIGINT ? "SIGINT" : "SIGTERM";
        char line[128];
        const int n = std::snprintf(line, sizeof line, "hamilton: stopped by %s; what was being written was removed\n", name);
        if (n > 0) (void)!::write(2, line, static_cast<std::size_t>(n));
        std::_Exit(128 + sig);
    }
}

}  // namespace

void stop_cleanly_on_interrupt() {
    std::lock_guard<std::mutex> lock(g_install_mu);
    if (g_installed) return;
    g_installed = true;
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    std::thread(watch, signals).detach();
}

bool interrupted() { return g_interrupted; }

OnInterrupt::OnInterrupt(std::function<void()> cleanup) {
    std::lock_guard<std::mutex> lock(g_cleanups_mu);
    id_ = g_next_id++;
    g_cleanups.emplace(id_, std::move(cleanup));
}

OnInterrupt::~OnInterrupt() {
    std::lock_guard<std::mutex> lock(g_cleanups_mu);
    g_cleanups.erase(id_);
}

InterruptDeferred::InterruptDeferred() { g_deferred_mu.lock(); }

InterruptDeferred::~InterruptDeferred() { g_deferred_mu.unlock(); }

}  // namespace hamilton
