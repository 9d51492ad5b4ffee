// Output files are written to a temporary sibling and renamed into place, so a crash never
// leaves a half-written file behind.
#pragma once
#include <string>
#include <string_view>

namespace cdem {

// Throws RunError naming the path when it cannot be written.
void write_file_atomically(const std::string& path, std::string_view content);

// Creates the directory (and parents) if needed; throws RunError when it cannot.
void ensure_directory(const std::string& path);

// The whole file (empty when it cannot be read: for files the caller has opened before).
std::string read_file_bytes(const std::string& path);

}  // namespace cdem
