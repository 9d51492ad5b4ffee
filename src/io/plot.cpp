#include "io/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

extern char** environ;

namespace cdem {
namespace {

// The last non-empty line of the script's output: plot_curve.py reports an error in one line,
// and a Python traceback ends with the exception.
std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  const std::size_t newline = text.rfind('\n', end);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  return text.substr(begin, end + 1 - begin);
}

struct ChildResult {
  int spawn_error = 0;  // errno of posix_spawn, 0 when the child started
  int status = 0;       // waitpid status
  std::string output;   // stdout and stderr together
};

// posix_spawn rather than std::system: no shell, so no quoting, and the output comes back by a pipe.
ChildResult run_child(std::vector<std::string> args) {
  ChildResult r;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {  // close-on-exec: no other child inherits the pipe
    r.spawn_error = errno;
    return r;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  pid_t pid = 0;
  r.spawn_error = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (r.spawn_error == 0) {
    char buffer[4096];
    for (;;) {
      const ssize_t got = ::read(fds[0], buffer, sizeof buffer);
      if (got > 0) r.output.append(buffer, static_cast<std::size_t>(got));
      else if (got == 0 || errno != EINTR) break;
    }
    while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
    }
  }
  ::close(fds[0]);
  return r;
}

}  // namespace

std::string find_scripts_dir(const std::string& override_dir, const std::string& exe_path, const std::string& relative,
                             const std::string& source_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto has_script = [&ec](const fs::path& dir) { return fs::is_regular_file(dir / "plot_curve.py", ec); };
  if (!override_dir.empty()) return override_dir;  // asked for: used even when wrong, so the message names it
  const fs::path installed = exe_path.empty() ? fs::path() : (fs::path(exe_path).parent_path() / relative).lexically_normal();
  if (!installed.empty() && has_script(installed)) return installed.string();
  if (has_script(source_dir)) return source_dir;
  return installed.empty() ? source_dir : installed.string();
}

std::string plot_curve_script() {
  static const std::string dir = [] {
    const char* env = std::getenv("CDEM_SCRIPTS_DIR");
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe", ec);
    return find_scripts_dir(env != nullptr ? env : "", ec ? std::string() : exe.string(), CDEM_SCRIPTS_RELATIVE,
                            CDEM_SCRIPTS_DIR);
  }();
  return dir + "/plot_curve.py";
}

bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments, const std::string& png,
                     std::string& message) {
  const std::string failed = png + " not written: ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec)) {
    message = failed + fmt::format("the plot script '{}' is missing", script);
    return false;
  }
  std::vector<std::string> args = {plot_python, script};
  args.insert(args.end(), arguments.begin(), arguments.end());
  const ChildResult r = run_child(std::move(args));
  if (r.spawn_error == ENOENT) {
    message = failed + fmt::format("{} with matplotlib is missing (apt-get install python3-matplotlib)", plot_python);
    return false;
  }
  if (r.spawn_error != 0) {
    message = failed + fmt::format("cannot start {}: {}", plot_python, std::strerror(r.spawn_error));
    return false;
  }
  if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0) {
    std::string why = last_line(r.output);
    if (why.empty())
      why = WIFSIGNALED(r.status) ? fmt::format("{} killed by signal {}", script, WTERMSIG(r.status))
                                  : fmt::format("{} exited with status {}", script, WEXITSTATUS(r.status));
    message = failed + why;
    return false;
  }
  if (!std::filesystem::is_regular_file(png, ec)) {
    message = failed + fmt::format("{} succeeded but wrote no file", script);
    return false;
  }
  message.clear();
  return true;
}

bool plot_curves(const std::string& script, const std::string& png,
                 const std::vector<std::pair<std::string, std::string>>& csv_and_labels, std::string& message,
                 const std::vector<std::string>& options) {
  std::vector<std::string> args = options;
  args.push_back(png);
  for (const auto& [csv, label] : csv_and_labels) {
    args.push_back(csv);
    args.push_back(label);
  }
  return run_plot_script(script, args, png, message);
}

}  // namespace cdem
