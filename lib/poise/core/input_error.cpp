#include "poise/core/input_error.hpp"

namespace poise {

namespace {
std::string message(const std::string& file, const std::string& path, const std::string& expected,
                    const std::string& found) {
  std::string m = file + ": ";
  if (!path.empty()) {
    m += path + ": ";
  }
  return m + "expected " + expected + ", found " + found;
}
}  // namespace

InputError::InputError(std::string file, std::string path, std::string expected, std::string found)
    : std::runtime_error(message(file, path, expected, found)),
      file_(std::move(file)),
      path_(std::move(path)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

std::string without_library_tag(const std::string& what) {
  const std::size_t close = what.find("] ");
  if (!what.empty() && what[0] == '[' && close != std::string::npos) {
    return what.substr(close + 2);
  }
  return what;
}

}  // namespace poise
