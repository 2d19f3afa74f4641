#include "no_system_calls.hpp"

#include <linux/filter.h>
#include <linux/seccomp.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/syscall.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace telenano::test {
namespace {

volatile long* slot() {
  static volatile long* const s = [] {
    void* m = mmap(nullptr, sizeof(long), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) std::abort();
    auto* p = static_cast<volatile long*>(m);
    *p = -1;
    return p;
  }();
  return s;
}

// SIGSYS from SECCOMP_RET_TRAP: note which call it was and leave. Only
// exit_group is allowed from here (the filter lets it through).
void on_forbidden_call(int, siginfo_t* info, void*) {
  *slot() = info->si_syscall;
  syscall(SYS_exit_group, kForbiddenCallExit);
}

}  // namespace

volatile long& forbidden_call() { return *slot(); }

void exit_without_cleanup(int code) noexcept {
  syscall(SYS_exit_group, code);
  __builtin_unreachable();
}

bool forbid_system_calls_on_this_thread() {
  (void)slot();  // made before the filter (mmap is a system call)
  struct sigaction sa {};
  sa.sa_sigaction = on_forbidden_call;
  sa.sa_flags = SA_SIGINFO;
  if (sigaction(SIGSYS, &sa, nullptr) != 0) return false;
  sock_filter filter[] = {
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, static_cast<std::uint32_t>(offsetof(seccomp_data, nr))),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_exit_group, 5, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_exit, 4, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_clock_gettime, 3, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_rt_sigreturn, 2, 0),
      // AddressSanitizer's hook before a noreturn call asks whether it runs
      // on the signal stack: a query that neither blocks nor does I/O.
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_sigaltstack, 1, 0),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_TRAP),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
  };
  sock_fprog prog{static_cast<unsigned short>(sizeof(filter) / sizeof(filter[0])), filter};
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return false;
  return syscall(SYS_seccomp, SECCOMP_SET_MODE_FILTER, 0, &prog) == 0;
}

}  // namespace telenano::test
