#include "poise/io/diagnostics.hpp"

namespace poise::io {

void Diagnostics::fail(const std::string& path, const std::string& expected, const std::string& found) const {
  throw InputError(file_, path, expected, found);
}

void Diagnostics::warn(const std::string& path, const std::string& what) {
  warnings.push_back(file_ + ": " + path + ": " + what);
}

void Diagnostics::note(const std::string& path, const std::string& what) {
  notes.push_back(file_ + ": " + path + ": " + what);
}

}  // namespace poise::io
