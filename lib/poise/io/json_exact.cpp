#include "poise/io/json_exact.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

#include <nlohmann/json.hpp>

#include "poise/core/input_error.hpp"
#include "poise/core/limits.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::io {

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& m : members) {
    if (m.first == key) {
      return &m.second;
    }
  }
  return nullptr;
}

namespace {

using json = nlohmann::json;

// -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
bool is_json_number(const std::string& t) {
  std::size_t i = 0, n = t.size();
  auto digits = [&]() {
    std::size_t s = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(t[i]))) {
      ++i;
    }
    return i - s;
  };
  if (i < n && t[i] == '-') {
    ++i;
  }
  if (i < n && t[i] == '0') {
    ++i;
  } else if (digits() == 0) {
    return false;
  }
  if (i < n && t[i] == '.') {
    ++i;
    if (digits() == 0) {
      return false;
    }
  }
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) {
      ++i;
    }
    if (digits() == 0) {
      return false;
    }
  }
  return i == n;
}

// One number literal of the document, in document order.
struct NumberLiteral {
  std::string text;
  bool replaced = false;  // overflowed a double: the parser saw "0" padded with blanks instead
};

// nlohmann-json's lexer turns every non-integer (and every integer beyond 64 bits) into a double and stops
// with "number overflow" beyond ±1.8e308, although the exact reader needs only the text. So literals that
// overflow are replaced by "0" and blanks (same length: byte offsets in messages stay right) before
// parsing, and the SAX handler puts their text back: the k-th number event is the k-th literal.
std::vector<NumberLiteral> hide_overflowing_numbers(std::string& text) {
  std::vector<NumberLiteral> literals;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < n && text[i] != '"'; ++i) {
        if (text[i] == '\\') {
          ++i;
        }
      }
      ++i;
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < n && std::strchr("+-0123456789.eE", text[j]) && text[j] != '\0') {
        ++j;
      }
      NumberLiteral lit{text.substr(i, j - i), false};
      if (is_json_number(lit.text) && !std::isfinite(std::strtod(lit.text.c_str(), nullptr))) {
        lit.replaced = true;
        text[i] = '0';
        std::fill(text.begin() + static_cast<std::ptrdiff_t>(i) + 1, text.begin() + static_cast<std::ptrdiff_t>(j),
                  ' ');
      }
      literals.push_back(std::move(lit));
      i = j;
    } else {
      ++i;
    }
  }
  return literals;
}

// SAX handler that builds the exact document; stops (returns false) at the first problem and keeps it
class ExactDomBuilder : public nlohmann::json_sax<json> {
 public:
  struct Problem {
    std::string path, expected, found;
  };

  ExactDomBuilder(const std::string& text, std::vector<NumberLiteral> literals)
      : text_(text), literals_(std::move(literals)) {}

  std::optional<JsonValue> root;
  std::optional<Problem> problem;

  bool null() override { return add(JsonValue{}); }

  bool boolean(bool val) override {
    JsonValue v;
    v.kind = JsonValue::Kind::Bool;
    v.boolean = val;
    return add(std::move(v));
  }

  bool number_integer(number_integer_t val) override { return add_number(std::to_string(val)); }

  bool number_unsigned(number_unsigned_t val) override { return add_number(std::to_string(val)); }

  // the literal text, not the double: 0.1 stays 1/10; integers beyond 64 bits arrive here too
  bool number_float(number_float_t /*val*/, const string_t& s) override { return add_number(s); }

  bool string(string_t& val) override {
    JsonValue v;
    v.kind = JsonValue::Kind::String;
    v.text = val;
    return add(std::move(v));
  }

  bool binary(binary_t& /*val*/) override {
    problem = Problem{path(), "JSON text", "binary data"};
    return false;
  }

  bool start_object(std::size_t /*elements*/) override {
    JsonValue v;
    v.kind = JsonValue::Kind::Object;
    return open(std::move(v));
  }

  bool key(string_t& val) override {
    Frame& f = stack_.back();
    if (!f.keys.insert(val).second) {
      f.key = val;
      problem = Problem{path(), "each key at most once in an object", "a second " + quote_json(val)};
      return false;
    }
    f.key = val;
    return true;
  }

  bool end_object() override { return close(); }

  bool start_array(std::size_t /*elements*/) override {
    JsonValue v;
    v.kind = JsonValue::Kind::Array;
    return open(std::move(v));
  }

  bool end_array() override { return close(); }

  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& ex) override {
    // `position` counts the bytes read, the offending one included; report its 0-based offset, line, column
    std::size_t offset = position > 0 ? position - 1 : 0;
    offset = std::min(offset, text_.size());
    std::size_t line = 1, line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text_[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    // ex.what(): "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..."
    std::string msg = ex.what();
    std::size_t bracket = msg.find("] ");
    if (msg.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos) {
      msg = msg.substr(bracket + 2);
    }
    if (msg.rfind("parse error at line ", 0) == 0) {
      std::size_t colon = msg.find(": ");
      if (colon != std::string::npos) {
        msg = msg.substr(colon + 2);
      }
    }
    // the message quotes the input: keep it printable, valid UTF-8
    std::string clean = json(msg).dump(-1, ' ', false, json::error_handler_t::replace);
    msg = clean.substr(1, clean.size() - 2);
    syntax_error = "invalid JSON at line " + std::to_string(line) + ", column " +
                   std::to_string(offset - line_start + 1) + " (byte offset " + std::to_string(offset) +
                   "): " + msg;
    return false;
  }

  std::string syntax_error;

 private:
  struct Frame {
    JsonValue value;
    std::string key;             // objects: key of the member being read
    std::set<std::string> keys;  // objects: keys seen so far
  };
  std::vector<Frame> stack_;
  const std::string& text_;
  std::vector<NumberLiteral> literals_;
  std::size_t numbers_seen_ = 0;

  // JSON path of the value being read now (or of the container on top when it is complete)
  std::string path() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (f.value.kind == JsonValue::Kind::Array) {
        p += "[" + std::to_string(f.value.items.size()) + "]";
      } else {
        p = json_path_member(p, f.key);
      }
    }
    return p;
  }

  bool add_number(const std::string& parsed_text) {
    const std::size_t k = numbers_seen_++;
    const bool replaced = k < literals_.size() && literals_[k].replaced;
    JsonValue v;
    v.kind = JsonValue::Kind::Number;
    v.text = replaced ? literals_[k].text : parsed_text;
    v.number = exact_number(v.text);  // nullopt beyond the digit/exponent limits
    return add(std::move(v));
  }

  bool add(JsonValue v) {
    if (stack_.empty()) {
      root = std::move(v);
      return true;
    }
    Frame& f = stack_.back();
    if (f.value.kind == JsonValue::Kind::Array) {
      f.value.items.push_back(std::move(v));
    } else {
      f.value.members.emplace_back(f.key, std::move(v));
    }
    return true;
  }

  bool open(JsonValue v) {
    if (stack_.size() >= limits::max_json_depth) {
      problem = Problem{path(), "arrays/objects nested at most " + std::to_string(limits::max_json_depth) + " deep",
                        "deeper nesting"};
      return false;
    }
    stack_.push_back(Frame{std::move(v), {}, {}});
    return true;
  }

  bool close() {
    JsonValue v = std::move(stack_.back().value);
    stack_.pop_back();
    return add(std::move(v));
  }
};

}  // namespace


std::optional<geom::FT> exact_number(const std::string& text) {
  // significant digits of each side of "a/b" (of the mantissa of a decimal; the exponent has its own limit)
  std::size_t digits = 0;
  bool in_exponent = false;
  for (char c : text) {
    if (c == '/') {
      digits = 0;
      in_exponent = false;
      continue;
    }
    in_exponent = in_exponent || c == 'e' || c == 'E';
    digits += !in_exponent && std::isdigit(static_cast<unsigned char>(c)) ? 1 : 0;
    if (digits > limits::max_number_digits) {
      return std::nullopt;
    }
  }
  return geom::parse_exact(text);
}


JsonValue parse_json_exact(const std::string& text_in, const std::string& file) {
  std::string text = text_in;
  std::vector<NumberLiteral> literals = hide_overflowing_numbers(text);
  ExactDomBuilder builder(text, std::move(literals));
  bool ok = false;
  try {
    ok = json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true);
  } catch (const json::exception& e) {
    // not expected from the SAX parser, but never let a library exception escape untranslated
    throw InputError(file, "", "valid JSON", std::string("invalid JSON: ") + e.what());
  }
  if (builder.problem) {
    throw InputError(file, builder.problem->path, builder.problem->expected, builder.problem->found);
  }
  if (!ok || !builder.root) {
    throw InputError(file, "", "valid JSON",
                     builder.syntax_error.empty() ? std::string("invalid JSON") : builder.syntax_error);
  }
  return std::move(*builder.root);
}


std::string json_path_member(const std::string& path, const std::string& key) {
  bool identifier = !key.empty() && !std::isdigit(static_cast<unsigned char>(key[0]));
  for (char c : key) {
    identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  }
  if (!identifier) {
    return path + "[" + quote_json(key) + "]";
  }
  return path.empty() ? key : path + "." + key;
}


std::string quote_json(const std::string& s) {
  constexpr std::size_t kMax = 80;
  std::string cut = s.size() > kMax ? s.substr(0, kMax) : s;
  std::string q = json(cut).dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > kMax) {
    q += "...";
  }
  return q;
}


std::string describe_json(const JsonValue& v) {
  switch (v.kind) {
    case JsonValue::Kind::Null:
      return "null";
    case JsonValue::Kind::Bool:
      return v.boolean ? "true" : "false";
    case JsonValue::Kind::Number:
      return v.text.size() > 80 ? v.text.substr(0, 80) + "..." : v.text;
    case JsonValue::Kind::String:
      return quote_json(v.text);
    case JsonValue::Kind::Array:
      return "an array";
    case JsonValue::Kind::Object:
      return "an object";
  }
  return "an unknown value";
}


std::string json_path_index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }


void JsonChecker::warn_unknown(const JsonValue& obj, const std::string& path,
                               std::initializer_list<const char*> known) {
  for (const auto& m : obj.members) {
    bool ok = false;
    for (const char* k : known) {
      ok = ok || m.first == k;
    }
    if (!ok) {
      std::string shown = json_path_member("", m.first);  // the key itself, quoted when odd
      if (shown.size() >= 2 && shown.front() == '[') {
        shown = shown.substr(1, shown.size() - 2);
      }
      warnings.push_back(file() + ": " + json_path_member(path, m.first) + ": unknown field '" + shown +
                         "' (ignored)");
    }
  }
}


const JsonValue& JsonChecker::require(const JsonValue& obj, const std::string& path, const std::string& key,
                                      const std::string& expected) const {
  const JsonValue* v = obj.find(key);
  if (!v) {
    fail(json_path_member(path, key), expected, "missing");
  }
  return *v;
}


void JsonChecker::require_object(const JsonValue& v, const std::string& path, const std::string& expected) const {
  if (v.kind != JsonValue::Kind::Object) {
    fail(path, expected, describe_json(v));
  }
}


std::string number_limits() {
  return "a number of at most " + std::to_string(limits::max_number_digits) +
         " significant digits and a decimal exponent within +-" + std::to_string(limits::max_decimal_exponent);
}


geom::FT JsonChecker::number(const JsonValue& v, const std::string& path) const {
  if (v.kind == JsonValue::Kind::Number) {
    if (!v.number) {
      fail(path, number_limits(), describe_json(v));
    }
    return *v.number;
  }
  if (v.kind == JsonValue::Kind::String) {
    if (std::optional<geom::FT> x = exact_number(v.text)) {
      return *x;
    }
    if (v.text.size() <= 8 * limits::max_number_digits && geom::parse_exact(v.text)) {
      fail(path, number_limits(), describe_json(v));  // a well-formed number beyond the limits
    }
  }
  fail(path, "a number or a rational string \"a/b\"", describe_json(v));
}


geom::FT JsonChecker::positive(const JsonValue& v, const std::string& path) const {
  geom::FT x = number(v, path);
  if (!CGAL::is_positive(x)) {
    fail(path, "a number > 0", describe_json(v));
  }
  return x;
}


std::optional<geom::FT> JsonChecker::opt_number(const JsonValue& obj, const std::string& path,
                                                const char* key) const {
  if (const JsonValue* v = obj.find(key)) {
    return number(*v, json_path_member(path, key));
  }
  return std::nullopt;
}


std::pair<geom::FT, geom::FT> JsonChecker::pair(const JsonValue& v, const std::string& path,
                                                const std::string& shape) const {
  std::string expected = shape + ": an array of 2 numbers";
  if (v.kind != JsonValue::Kind::Array) {
    fail(path, expected, describe_json(v));
  }
  if (v.items.size() != 2) {
    fail(path, expected,
         "an array of " + std::to_string(v.items.size()) + " element" + (v.items.size() == 1 ? "" : "s"));
  }
  return {number(v.items[0], json_path_index(path, 0)), number(v.items[1], json_path_index(path, 1))};
}


geom::Point2 JsonChecker::point(const JsonValue& v, const std::string& path) const {
  auto xy = pair(v, path, "[x, y]");
  return geom::Point2(xy.first, xy.second);
}

}  // namespace poise::io
