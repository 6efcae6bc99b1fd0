#include "poise/core/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "poise/core/input_error.hpp"
#include "poise/core/limits.hpp"

namespace poise {

std::string read_input_file(const std::string& path, const std::string& expected) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, "", expected, "a directory");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int e = errno;
    throw InputError(path, "", expected,
                     std::string("a file that cannot be opened (") + (e ? std::strerror(e) : "unknown error") + ")");
  }
  // regular files: refuse by size before reading; others (pipes): stop reading one byte past the limit
  const auto size = std::filesystem::file_size(path, ec);
  const auto too_big = [&](const std::string& found) {
    return InputError(path, "", "a file of at most " + std::to_string(limits::max_input_bytes) + " bytes", found);
  };
  if (!ec && size > limits::max_input_bytes) {
    throw too_big(std::to_string(size) + " bytes");
  }
  std::string text;
  char buf[65536];
  while (in) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limits::max_input_bytes) {
      throw too_big("more");
    }
  }
  if (in.bad()) {
    throw InputError(path, "", expected, "a read error");
  }
  return text;
}

}  // namespace poise
