// Runs the cdem binary in a folder and collects its exit status and output (end-to-end tests).
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace cdem {
namespace fs = std::filesystem;

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct CliRun {
  int status = -1;  // the exit status, -1 when killed by a signal
  std::string out, err;
};

// Runs `cdem ARGS` with `dir` as the working folder; ARGS is shell text (quote paths with quote()).
inline CliRun run_cdem(const fs::path& dir, const std::string& args) {
  const std::string cmd = "cd " + quote(dir.string()) + " && " + quote(CDEM_BINARY) + " " + args +
                          " >cdem.stdout 2>cdem.stderr";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(dir / "cdem.stdout");
  r.err = read_text(dir / "cdem.stderr");
  return r;
}

inline std::string describe(const CliRun& r) { return "exit " + std::to_string(r.status) + "\nstdout:\n" + r.out + "\nstderr:\n" + r.err; }

inline std::string example(const std::string& name) { return std::string(CDEM_SOURCE_DIR) + "/examples/" + name; }

}  // namespace cdem
