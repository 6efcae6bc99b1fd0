#include "poise/core/input_file.hpp"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "poise/core/input_error.hpp"
#include "poise/core/limits.hpp"

using Catch::Matchers::Contains;

namespace {
std::string error_of(const std::string& path) {
  try {
    poise::read_input_file(path, "a readable test file");
  } catch (const poise::InputError& e) {
    CHECK(e.file() == path);
    return e.what();
  }
  FAIL("no InputError for " << path);
  return "";
}
}  // namespace

TEST_CASE("read_input_file: contents, and a limit on the size checked before reading", "[core]") {
  const std::string dir = std::string(POISE_BINARY_DIR) + "/tests/core_input_file";
  std::filesystem::create_directories(dir);
  const std::string small = dir + "/small.txt", big = dir + "/big.txt";
  std::ofstream(small, std::ios::binary) << "abc\n";
  CHECK(poise::read_input_file(small, "x") == "abc\n");
  {
    std::ofstream f(big, std::ios::binary);
    f << std::string(poise::limits::max_input_bytes, ' ') << "x";
  }
  CHECK_THAT(error_of(big), Contains("expected a file of at most 16777216 bytes, found 16777217 bytes"));
  std::filesystem::remove(big);
  CHECK_THAT(error_of(dir), Contains("found a directory"));
  CHECK_THAT(error_of(dir + "/missing.txt"), Contains("cannot be opened"));
}
