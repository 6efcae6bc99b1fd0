#pragma once
// What a reader or builder says about one input: bad input throws InputError(source, path, expected, found);
// warnings and notes are collected as "SOURCE: PATH: what". The source is the file name, or the name a C++
// caller gives its input.

#include <string>
#include <utility>
#include <vector>

#include "poise/core/input_error.hpp"

namespace poise::io {

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  std::vector<std::string> warnings, notes;

  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& path, const std::string& expected, const std::string& found) const;
  void warn(const std::string& path, const std::string& what);
  void note(const std::string& path, const std::string& what);

 private:
  std::string file_;
};

}  // namespace poise::io
