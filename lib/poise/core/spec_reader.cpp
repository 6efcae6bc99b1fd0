#include "poise/core/spec_reader.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "poise/core/limits.hpp"

namespace poise {

using nlohmann::json;

std::string spec_member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string spec_index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string describe_spec_value(const json& v) {
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    return "string \"" + (s.size() > 60 ? s.substr(0, 60) + "..." : s) + "\"";
  }
  if (v.is_number() || v.is_boolean()) {
    return std::string(v.type_name()) + " " + v.dump();
  }
  return v.type_name();
}

std::string spec_number_text(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string spec_file_stem(const std::string& path) {
  const std::string stem = path.substr(path.find_last_of('/') + 1);
  return stem.substr(0, stem.find_last_of('.'));
}

json SpecReader::parse(const std::string& text) const {
  // the callback sees every depth before the value is built: nesting beyond the limit stops the parser at once
  const json::parser_callback_t depth_limit = [this](int depth, json::parse_event_t, json&) {
    if (depth > static_cast<int>(limits::max_json_depth)) {
      fail("", "arrays/objects nested at most " + std::to_string(limits::max_json_depth) + " deep", "deeper nesting");
    }
    return true;
  };
  json doc;
  try {
    doc = json::parse(text, depth_limit);
  } catch (const json::exception& e) {
    fail("", "valid JSON", std::string("a syntax error (") + without_library_tag(e.what()) + ")");
  }
  if (!doc.is_object()) {
    fail("", "a JSON object", describe_spec_value(doc));
  }
  return doc;
}

void SpecReader::require_format(const json& doc, const std::string& tag) const {
  const auto it = doc.find("format");
  if (it == doc.end()) {
    fail("format", "\"" + tag + "\"", "nothing (missing field)");
  }
  if (!it->is_string() || it->get_ref<const std::string&>() != tag) {
    fail("format", "\"" + tag + "\"", describe_spec_value(*it));
  }
}

void SpecReader::fail(const std::string& path, const std::string& expected, const std::string& found) const {
  throw InputError(file_, path, expected, found);
}

void SpecReader::warn(const std::string& path, const std::string& what) const {
  warnings_->push_back(file_ + ": " + path + ": " + what);
}

void SpecReader::warn_unknown(const json& obj, const std::string& path, std::initializer_list<const char*> known) const {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool is_known = false;
    for (const char* k : known) {
      is_known = is_known || it.key() == k;
    }
    if (!is_known) {
      warn(spec_member(path, it.key()), "unknown field (ignored)");
    }
  }
}

const json& SpecReader::object(const json& parent, const std::string& key, const std::string& path,
                               bool required) const {
  static const json empty = json::object();
  const auto it = parent.find(key);
  if (it == parent.end()) {
    if (required) {
      fail(spec_member(path, key), "an object", "nothing (missing field)");
    }
    return empty;
  }
  if (!it->is_object()) {
    fail(spec_member(path, key), "an object", describe_spec_value(*it));
  }
  return *it;
}

double SpecReader::number(const json& v, const std::string& path, const std::string& what) const {
  if (!v.is_number()) {
    fail(path, "a number" + what, describe_spec_value(v));
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) {
    fail(path, "a finite number" + what, v.dump());
  }
  return x;
}

double SpecReader::number_in(const json& v, const std::string& path, double lo, double hi, bool open_lo) const {
  const std::string range = std::string(" in ") + (open_lo ? "(" : "[") + spec_number_text(lo) + ", " +
                            spec_number_text(hi) + "]";
  const double x = number(v, path, range);
  if (x < lo || x > hi || (open_lo && x == lo)) {
    fail(path, "a number" + range, v.dump());
  }
  return x;
}

double SpecReader::number_in(const json& obj, const std::string& key, const std::string& path, double def, double lo,
                             double hi, bool open_lo) const {
  const auto it = obj.find(key);
  return it == obj.end() ? def : number_in(*it, spec_member(path, key), lo, hi, open_lo);
}

std::string SpecReader::string(const json& v, const std::string& path, std::size_t max_chars) const {
  if (!v.is_string()) {
    fail(path, "a string", describe_spec_value(v));
  }
  const std::string& s = v.get_ref<const std::string&>();
  if (max_chars > 0 && (s.empty() || s.size() > max_chars)) {
    fail(path, "a string of 1.." + std::to_string(max_chars) + " characters", std::to_string(s.size()) + " characters");
  }
  return s;
}

std::string SpecReader::string(const json& obj, const std::string& key, const std::string& path,
                               std::size_t max_chars) const {
  const auto it = obj.find(key);
  if (it == obj.end()) {
    fail(spec_member(path, key), "a string", "nothing (missing field)");
  }
  return string(*it, spec_member(path, key), max_chars);
}

bool SpecReader::boolean(const json& obj, const std::string& key, const std::string& path, bool def) const {
  const auto it = obj.find(key);
  if (it == obj.end()) {
    return def;
  }
  if (!it->is_boolean()) {
    fail(spec_member(path, key), "true or false", describe_spec_value(*it));
  }
  return it->get<bool>();
}

}  // namespace poise
