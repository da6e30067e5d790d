// Ctrl-C or SIGTERM during a command that writes files: what must not outlive it is undone first.
#pragma once

#include <cstdint>
#include <functional>

namespace hamilton {

/// From here on SIGINT and SIGTERM are taken by a watcher thread: on one, it waits for any
/// InterruptDeferred scope to end, runs every registered OnInterrupt cleanup (the newest
/// first), says so on stderr in one line, and ends the process with status 128 + the
/// signal, as a shell reports it. Call it before any other thread starts, since threads
/// inherit the blocked signals. Idempotent.
void stop_cleanly_on_interrupt();

/// True once an interrupt is being handled: a worker starts nothing new.
bool interrupted();

/// A cleanup registered for as long as this guard lives (a staging folder to remove, a
/// child process group to kill). Without stop_cleanly_on_interrupt it is never run.
class OnInterrupt {
public:
    explicit OnInterrupt(std::function<void()> cleanup);
    ~OnInterrupt();
    OnInterrupt(const OnInterrupt&) = delete;
    OnInterrupt& operator=(const OnInterrupt&) = delete;

private:
    std::uint64_t id_;
};

/// While one lives, an interrupt waits: for the few renames that put a finished output in
/// place, which must all happen or none, or for a child process to be started and its
/// OnInterrupt registered. One at a time across threads; not nested.
class InterruptDeferred {
public:
    InterruptDeferred();
    ~InterruptDeferred();
    InterruptDeferred(const InterruptDeferred&) = delete;
    InterruptDeferred& operator=(const InterruptDeferred&) = delete;
};

}  // namespace hamilton
