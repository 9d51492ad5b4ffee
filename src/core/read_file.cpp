#include "core/read_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace cdem {

std::string try_read_file(const std::string& path, std::string& bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::strerror(EISDIR);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::strerror(errno != 0 ? errno : ENOENT);
  // To the end of the stream, whatever the size said: a pipe has none, and a file may grow.
  bytes.clear();
  if (const auto size = std::filesystem::file_size(path, ec); !ec) bytes.reserve(size);
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) bytes.append(buffer, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return "read error";
  return "";
}

std::string read_file(const std::string& path) {
  std::string bytes;
  if (const std::string why = try_read_file(path, bytes); !why.empty())
    throw InputError(fmt::format("cannot read '{}': {}", path, why));
  return bytes;
}

}  // namespace cdem
