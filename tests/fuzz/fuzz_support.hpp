// What the harnesses share: the input written to a file (every reader takes a path), and the rule
// that a reader may fail only with InputError or RunError.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "core/error.hpp"

namespace cdem::fuzz {

// A private folder for the input files of this process, removed at exit. Readers resolve paths in
// a case against the case's folder, so a fresh folder keeps runs from seeing each other's files.
class Scratch {
 public:
  Scratch() {
    std::string pattern = (std::filesystem::temp_directory_path() / "cdem-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    dir_ = pattern;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  std::string write(const char* name, std::string_view bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) std::abort();  // a full disk is no finding
    return path;
  }

 private:
  std::filesystem::path dir_;
};

inline const Scratch& scratch() {
  static const Scratch s;
  return s;
}

inline std::string_view bytes_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Lines "#set key.path=value" of a YAML input, as --set overrides: YAML comments, so the file
// parses the same, while the mutations also reach the override parser.
inline std::vector<std::string> overrides_in(std::string_view text) {
  constexpr std::string_view tag = "#set ";
  std::vector<std::string> out;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (const std::string_view line = text.substr(at, end - at); line.starts_with(tag))
      out.emplace_back(line.substr(tag.size()));
    at = end + 1;
  }
  return out;
}

// Runs a reader: its documented failures are expected outcomes, anything else escaping is a
// finding, reported with its type before libFuzzer records the input (abort is its crash signal).
template <class F>
void expect_reader_errors(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const RunError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "==fuzz== unexpected exception %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "==fuzz== unexpected exception of a non-std type\n");
    std::abort();
  }
}

}  // namespace cdem::fuzz
