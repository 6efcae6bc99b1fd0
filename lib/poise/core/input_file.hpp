#pragma once
// Reading a user's input file whole, with the size limit checked before any byte is read.

#include <string>

namespace poise {

/// The contents of `path`. `expected` names the file kind for messages ("a readable scene file").
/// \throws InputError(path, "", expected, ...) when it is a directory, cannot be opened or read, or is larger
///         than limits::max_input_bytes.
std::string read_input_file(const std::string& path, const std::string& expected);

}  // namespace poise
