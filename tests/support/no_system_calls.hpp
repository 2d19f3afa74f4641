// A seccomp sandbox for the tests that prove a loop makes no system call (so
// no I/O, no blocking lock, no sleep).
//
// The filter is installed on the calling thread only: other threads of the
// process (DDS's receive threads, say) keep working.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

namespace telenano::test {

// The number of the first system call a sandboxed thread was stopped at,
// -1 while there is none. It lives in memory shared across fork(): call this
// once before forking the child, read it after the child ended.
volatile long& forbidden_call();

// Installs the filter on the calling thread: every system call but reading
// the clock, exiting, returning from the trap's handler and querying the
// signal stack (AddressSanitizer does) is trapped; the
// trap records the call in forbidden_call() and exits the process with code
// kForbiddenCallExit. False when the kernel refuses the filter.
bool forbid_system_calls_on_this_thread();
inline constexpr int kForbiddenCallExit = 4;

// exit_group(code): the one way out of a sandboxed thread (no destructors,
// no atexit handlers: they would make system calls).
[[noreturn]] void exit_without_cleanup(int code) noexcept;

struct SandboxResult {
  int status = 0;       // the child's wait status
  long forbidden = -1;  // the system call it was stopped at, -1 if none
  bool clean() const { return WIFEXITED(status) && WEXITSTATUS(status) == 0 && forbidden < 0; }
};

// Runs `body` in a forked child under forbid_system_calls_on_this_thread().
template <class F>
SandboxResult run_without_system_calls(F body) {
  forbidden_call() = -1;
  const pid_t pid = fork();
  if (pid == 0) {
    if (!forbid_system_calls_on_this_thread()) _exit(3);
    body();
    exit_without_cleanup(0);
  }
  SandboxResult r;
  waitpid(pid, &r.status, 0);
  r.forbidden = forbidden_call();
  return r;
}

}  // namespace telenano::test
