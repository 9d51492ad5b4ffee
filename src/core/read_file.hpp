// Reading a whole file, the one way every stage does it: a directory, a missing file, no
// permission or a short read are reported, never taken for an empty file.
#pragma once
#include <string>

namespace cdem {

// Fills `bytes` with the file and returns ""; or returns why it cannot (strerror's words).
std::string try_read_file(const std::string& path, std::string& bytes);

// The file's bytes; throws InputError "cannot read '<path>': <why>".
std::string read_file(const std::string& path);

}  // namespace cdem
