// A small little-endian binary archive over a byte string, for files that only cdem reads back
// (checkpoints). The writer appends; the reader checks every read against the end, so a file cut
// short or a corrupt length is an InputError naming the file, never a read past the buffer.
#pragma once
#include <bit>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace cdem {

// Values are copied as the host lays them out, which is the file's little-endian layout on
// every machine cdem builds for; a big-endian port would byte-swap in put/get.
static_assert(std::endian::native == std::endian::little, "binary_archive: add byte swapping for a big-endian host");

template <class T>
concept ArchiveScalar = std::is_arithmetic_v<T>;

class BinaryWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  BinaryWriter() = default;  // keeps every byte: bytes()
  // Hands the bytes to `sink` in pieces as they come, so that a large archive is never whole in
  // memory; flush() hands the rest. bytes() then holds only what is not handed yet.
  explicit BinaryWriter(Sink sink) : sink_(std::move(sink)) {}

  template <ArchiveScalar T>
  void put(T value) {
    append(&value, sizeof value);
  }
  void put_bytes(std::string_view bytes) { append(bytes.data(), bytes.size()); }  // no length prefix (a magic)
  void put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    put_bytes(s);
  }
  // A length prefix, then the elements' bytes. T must have no padding, or the file holds
  // indeterminate bytes (and two writes of one state differ).
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }

  const std::string& bytes() const { return bytes_; }
  void flush() {
    if (!sink_ || bytes_.empty()) return;
    sink_(bytes_);
    bytes_.clear();
  }

 private:
  static constexpr std::size_t kPiece = std::size_t{1} << 20;
  void append(const void* data, std::size_t n) {
    if (sink_ && n >= kPiece) {  // a large array goes straight to the sink, never copied
      flush();
      sink_(std::string_view(static_cast<const char*>(data), n));
      return;
    }
    bytes_.append(static_cast<const char*>(data), n);
    if (sink_ && bytes_.size() >= kPiece) flush();
  }
  Sink sink_;
  std::string bytes_;
};

// A file mapped read-only, for a reader over a large archive: its pages stay in the page cache
// (shared by the ranks of one machine, dropped under pressure) instead of a private copy. A
// checkpoint is replaced by a rename, never rewritten in place, so a mapped one cannot change.
class MappedFile {
 public:
  MappedFile() = default;
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  // Maps the file; returns "" or why it cannot (strerror's words: a missing file, a directory).
  std::string open(const std::string& path);
  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

class BinaryReader {
 public:
  // `path` and `what` name the archive in messages ("<path>: <what> is truncated or corrupt (...)"),
  // `hint` says what the user can do about it. The bytes must outlive the reader.
  BinaryReader(std::string_view bytes, std::string path, std::string what = "file", std::string hint = "");

  template <ArchiveScalar T>
  T get() {
    const char* at = take(sizeof(T));
    if constexpr (std::is_same_v<T, bool>) {  // any byte but 0 and 1 is not a bool
      if (static_cast<unsigned char>(*at) > 1) fail("a flag is neither 0 nor 1");
      return *at != 0;
    } else {
      T value;
      std::memcpy(&value, at, sizeof value);
      return value;
    }
  }
  std::string_view get_bytes(std::size_t n) { return {take(n), n}; }
  std::string get_string() { return std::string(get_bytes(get_count(1))); }
  template <class T>
    requires std::is_trivially_copyable_v<T> && std::is_default_constructible_v<T>
  std::vector<T> get_vector() {
    std::vector<T> v(get_count(sizeof(T)));
    if (!v.empty()) std::memcpy(v.data(), take(v.size() * sizeof(T)), v.size() * sizeof(T));
    return v;
  }
  // A length prefix, refused when the bytes left cannot hold that many elements of at least
  // `min_element_bytes` each (so a corrupt length never allocates gigabytes).
  std::size_t get_count(std::size_t min_element_bytes);

  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return bytes_.size() - offset_; }
  void expect_end() const;                         // trailing bytes mean a corrupt file
  [[noreturn]] void fail(std::string_view why) const;  // InputError in this archive's words

 private:
  const char* take(std::size_t n);

  std::string_view bytes_;
  std::size_t offset_ = 0;
  std::string path_, what_, hint_;
};

}  // namespace cdem
