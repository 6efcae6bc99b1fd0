#pragma once
// The one error type for bad user input in files (scenes, walker specs, models): which file, where in it,
// what was expected and what was found. Readers throw it; the CLI turns it into exit status 2.

#include <stdexcept>
#include <string>

namespace poise {

/// Bad input in a user's file; what() is "FILE: PATH: expected EXPECTED, found FOUND" ("FILE: expected ..."
/// when PATH is empty, i.e. the whole document). Messages never name poise's own source files.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string path, std::string expected, std::string found);
  /// the file as the user named it (or the stand-in name of a string source)
  const std::string& file() const { return file_; }
  /// where in the file: a JSON path ("contacts[1].friction"), a URDF element ("joint knee"); "" = the document
  const std::string& json_path() const { return path_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string file_, path_, expected_, found_;
};

/// A third-party parser's message without its internal tag: "[json.exception.parse_error.101] parse error at
/// line 1, column 2: ..." → "parse error at line 1, column 2: ...".
std::string without_library_tag(const std::string& what);

}  // namespace poise
