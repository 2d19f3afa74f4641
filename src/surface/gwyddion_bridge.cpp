#include "telenano/surface/gwyddion_bridge.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/read_gwy.hpp"

extern char** environ;

namespace telenano::surface {
namespace {

// Removes the scratch folder however the conversion ends.
struct ScratchDir {
  std::filesystem::path path;
  ~ScratchDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

std::optional<std::filesystem::path> find_gwyddion() {
  if (const char* forced = std::getenv("TELENANO_GWYDDION")) {
    if (*forced == '\0') return std::nullopt;
    return std::filesystem::path(forced);
  }
  const char* path_env = std::getenv("PATH");
  std::string_view dirs = path_env != nullptr ? path_env : "/usr/bin:/bin";
  while (true) {
    const auto colon = dirs.find(':');
    const std::string dir(dirs.substr(0, colon));
    if (!dir.empty()) {
      const auto candidate = std::filesystem::path(dir) / "gwyddion";
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    if (colon == std::string_view::npos) break;
    dirs.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

SurfaceFile read_via_gwyddion(const std::filesystem::path& path) {
  const std::string in = path.string();
  const auto exe = find_gwyddion();
  if (!exe) {
    throw FileError(in,
                    "format not read by telenano itself, and the gwyddion program that converts the ~100 formats "
                    "it knows is not installed (Debian/Ubuntu: apt install gwyddion; or set TELENANO_GWYDDION)");
  }
  if (::access(in.c_str(), R_OK) != 0) throw FileError(in, fmt::format("cannot open: {}", std::strerror(errno)));

  ScratchDir scratch;
  {
    std::string tmpl = (std::filesystem::temp_directory_path() / "telenano-gwy-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr)
      throw FileError(in, fmt::format("cannot create a scratch folder: {}", std::strerror(errno)));
    scratch.path = tmpl;
  }
  const std::string out = (scratch.path / "converted.gwy").string();
  const std::string log = (scratch.path / "gwyddion.log").string();
  const std::string arg_out = "--convert-to-gwy=" + out;
  const std::string abs_in = std::filesystem::absolute(path).string();

  // Environment: the caller's, with HOME replaced by the scratch folder.
  std::vector<std::string> env_store;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "HOME=", 5) != 0) env_store.emplace_back(*e);
  }
  env_store.push_back("HOME=" + scratch.path.string());
  std::vector<char*> envp;
  for (auto& s : env_store) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string exe_s = exe->string();
  std::string arg_in = abs_in;
  std::vector<char*> argv{exe_s.data(), const_cast<char*>(arg_out.c_str()), arg_in.data(), nullptr};

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, exe_s.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw FileError(in, fmt::format("cannot run {}: {}", exe_s, std::strerror(rc)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw FileError(in, fmt::format("waiting for gwyddion: {}", std::strerror(errno)));
  }
  auto tail_of_log = [&]() {
    std::ifstream f(log);
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (text.size() > 400) text = "..." + text.substr(text.size() - 400);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text.empty() ? std::string("(no output)") : text;
  };
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok || !std::filesystem::exists(out)) {
    throw FileError(in,
                    fmt::format("gwyddion could not convert it ({}): {}",
                                WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status)) : std::string("killed"),
                                tail_of_log()));
  }
  SurfaceFile f = read_gwy_file(out);
  f.format = "gwyddion:gwy";
  return f;
}

}  // namespace telenano::surface
