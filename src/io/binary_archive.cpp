#include "io/binary_archive.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.hpp"

namespace cdem {

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(data_, size_);
}

std::string MappedFile::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  struct stat st {};
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    why = std::strerror(EISDIR);
  } else if (!S_ISREG(st.st_mode)) {
    why = "not a regular file";
  } else if (st.st_size > 0) {
    void* const p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      why = std::strerror(errno);
    } else {
      data_ = p;
      size_ = static_cast<std::size_t>(st.st_size);
      ::madvise(data_, size_, MADV_SEQUENTIAL);
    }
  }
  ::close(fd);
  return why;
}

BinaryReader::BinaryReader(std::string_view bytes, std::string path, std::string what, std::string hint)
    : bytes_(bytes), path_(std::move(path)), what_(std::move(what)), hint_(std::move(hint)) {}

const char* BinaryReader::take(std::size_t n) {
  if (n > remaining()) fail(fmt::format("{} bytes needed at offset {}, {} left", n, offset_, remaining()));
  const char* at = bytes_.data() + offset_;
  offset_ += n;
  return at;
}

std::size_t BinaryReader::get_count(std::size_t min_element_bytes) {
  const auto n = get<std::uint64_t>();
  if (min_element_bytes > 0 && n > remaining() / min_element_bytes)
    fail(fmt::format("a length of {} at offset {} exceeds the {} bytes left", n, offset_ - sizeof n, remaining()));
  return static_cast<std::size_t>(n);
}

void BinaryReader::expect_end() const {
  if (remaining() > 0) fail(fmt::format("{} unexpected bytes at offset {}", remaining(), offset_));
}

void BinaryReader::fail(std::string_view why) const {
  throw InputError(fmt::format("{}: {} is truncated or corrupt ({}){}{}", path_, what_, why, hint_.empty() ? "" : ": ",
                               hint_));
}

}  // namespace cdem
