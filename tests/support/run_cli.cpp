#include "run_cli.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>

extern char** environ;

namespace telenano::test {

CliProcess start_cli(const std::string& exe, const std::vector<std::string>& args) {
  int out_pipe[2];
  int err_pipe[2];
  // Close-on-exec: a command started meanwhile by another thread must not
  // inherit these ends (its copy would keep the pipe open after this one exits).
  if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  posix_spawn_file_actions_addclose(&actions, err_pipe[0]);

  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (rc != 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    throw std::runtime_error("cannot start " + exe);
  }
  return CliProcess{pid, out_pipe[0], err_pipe[0], {}, {}};
}

namespace {

// One poll of the command's two pipes (at most `timeout_ms`, -1: until one
// is ready): what is there goes to `out_seen` and `err_seen`; a closed pipe
// is closed here too. False when both are closed.
bool read_some(CliProcess& p, int timeout_ms) {
  std::array<pollfd, 2> fds{{{p.out_fd, POLLIN, 0}, {p.err_fd, POLLIN, 0}}};
  if (p.out_fd < 0 && p.err_fd < 0) return false;
  if (poll(fds.data(), fds.size(), timeout_ms) < 0) return false;
  std::array<int*, 2> fd{&p.out_fd, &p.err_fd};
  std::array<std::string*, 2> sinks{&p.out_seen, &p.err_seen};
  std::array<char, 65536> buf{};
  for (std::size_t i = 0; i < fds.size(); ++i) {
    if (fds[i].fd < 0 || (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
    const ssize_t n = read(fds[i].fd, buf.data(), buf.size());
    if (n > 0) {
      sinks[i]->append(buf.data(), static_cast<std::size_t>(n));
    } else {
      close(*fd[i]);
      *fd[i] = -1;
    }
  }
  return p.out_fd >= 0 || p.err_fd >= 0;
}

}  // namespace

bool wait_for_stderr(CliProcess& p, const std::string& needle, double seconds, std::size_t from) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    if (p.err_seen.size() > from && p.err_seen.find(needle, from) != std::string::npos) return true;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    if (left.count() <= 0 || !read_some(p, static_cast<int>(std::min<long long>(left.count(), 100)))) {
      return p.err_seen.size() > from && p.err_seen.find(needle, from) != std::string::npos;
    }
  }
}

void drain_output(CliProcess& p) {
  for (std::size_t before = p.out_seen.size() + p.err_seen.size() + 1; before != p.out_seen.size() + p.err_seen.size();) {
    before = p.out_seen.size() + p.err_seen.size();
    if (!read_some(p, 0)) break;
  }
}

CliResult finish_cli(CliProcess& p) {
  while (read_some(p, -1)) {
  }
  CliResult result;
  result.out = std::move(p.out_seen);
  result.err = std::move(p.err_seen);
  int status = 0;
  waitpid(p.pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  p = CliProcess{};
  return result;
}

CliResult run_cli(const std::string& exe, const std::vector<std::string>& args) {
  CliProcess p = start_cli(exe, args);
  return finish_cli(p);
}

}  // namespace telenano::test
