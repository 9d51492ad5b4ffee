// The one file reader: the whole content whatever the size the file system reports (a /proc file
// says 0), and a reason, never an empty string, for what cannot be read.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/read_file.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

TEST(ReadFile, ReadsTheBytesExactly) {
  test::TempDir dir;
  std::string bytes(200000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7 % 256);
  const std::string path = dir.write("data.bin", bytes);
  EXPECT_EQ(read_file(path), bytes);
}

TEST(ReadFile, ReadsAFileWhoseSizeIsUnknown) {
  const std::string status = read_file("/proc/self/status");  // the file system gives its size as 0
  EXPECT_NE(status.find("Pid:"), std::string::npos);
}

TEST(ReadFile, SaysWhyItCannot) {
  test::TempDir dir;
  std::string bytes = "kept";
  EXPECT_EQ(try_read_file(dir.path().string(), bytes), "Is a directory");
  EXPECT_EQ(try_read_file(dir.path().string() + "/absent", bytes), "No such file or directory");
  try {
    read_file(dir.path().string() + "/absent");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/absent': No such file or directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cdem
