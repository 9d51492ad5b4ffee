// Output files are written to a temporary sibling and renamed into place, so a crash never
// leaves a half-written file behind.
#pragma once
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace cdem {

// Throws RunError naming the path when it cannot be written.
void write_file_atomically(const std::string& path, std::string_view content);

// A file written piece by piece (a long law.csv) that appears at `path` only when commit()
// succeeds; until then it is `path`.tmp.<pid>, removed if the writer is destroyed uncommitted.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);  // throws RunError when the file cannot be created
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void append(std::string_view text);  // throws RunError on a write error (disk full)
  void commit();                       // flushed to disk, then renamed into place

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

// Removes the temporary files (*.tmp.<pid>) that an interrupted write of a process no longer
// running left in `dir` and its sub-folders; returns how many.
std::size_t remove_orphaned_temporaries(const std::string& dir);

// Creates the directory (and parents) if needed; throws InputError when it cannot (a file of that
// name, no permission: the -o given is wrong).
void ensure_directory(const std::string& path);

}  // namespace cdem
