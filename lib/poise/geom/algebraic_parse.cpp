#include "poise/geom/algebraic_parse.hpp"

#include <cctype>

#include "poise/core/limits.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::geom {

namespace {

struct Term {
  FT coefficient;
  std::optional<FT> radicand;  // none: a rational term
};

class Scanner {
 public:
  explicit Scanner(const std::string& t) : text_(t) {}

  void skip_space() {
    while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t')) {
      ++i_;
    }
  }
  bool done() const { return i_ >= text_.size(); }
  bool take(char c) {
    if (i_ < text_.size() && text_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool take(const char* word) {
    const std::string w(word);
    if (text_.compare(i_, w.size(), w) == 0) {
      i_ += w.size();
      return true;
    }
    return false;
  }
  char peek() const { return i_ < text_.size() ? text_[i_] : '\0'; }
  std::size_t at() const { return i_ + 1; }  // 1-based, for people

  // the characters of a number as parse_exact reads it: digits, '.', '/', and an exponent's sign after e/E
  std::string number_token() {
    const std::size_t start = i_;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '/' || c == 'e' || c == 'E') {
        ++i_;
      } else if ((c == '+' || c == '-') && i_ > start && (text_[i_ - 1] == 'e' || text_[i_ - 1] == 'E')) {
        ++i_;
      } else {
        break;
      }
    }
    return text_.substr(start, i_ - start);
  }

 private:
  const std::string& text_;
  std::size_t i_ = 0;
};

std::size_t digit_count(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) {
    n += std::isdigit(static_cast<unsigned char>(c)) ? 1 : 0;
  }
  return n;
}

}  // namespace


std::optional<ParsedRoot> parse_root(const std::string& text, std::string& error) {
  if (text.size() > limits::max_algebraic_chars) {
    error = "at most " + std::to_string(limits::max_algebraic_chars) + " characters, found " +
            std::to_string(text.size());
    return std::nullopt;
  }
  Scanner s(text);
  auto malformed = [&](const std::string& what) {
    error = "malformed at character " + std::to_string(s.at()) + ": expected " + what;
    return std::nullopt;
  };
  // a rational; `what` names it in errors
  auto number = [&](const std::string& what, std::size_t max_digits, std::optional<FT>& out) -> bool {
    const std::string tok = s.number_token();
    if (tok.empty()) {
      return false;
    }
    if (digit_count(tok) > max_digits) {
      error = what + " of at most " + std::to_string(max_digits) + " digits, found " +
              std::to_string(digit_count(tok));
      return false;
    }
    out = parse_exact(tok);
    if (!out) {
      error = what + " (an exact decimal or a/b), found \"" + (tok.size() > 40 ? tok.substr(0, 40) + "..." : tok) + "\"";
    }
    return out.has_value();
  };
  std::vector<Term> terms;
  s.skip_space();
  bool negative = s.take('-');
  for (;;) {
    if (terms.size() >= limits::max_algebraic_text_terms) {
      error = "at most " + std::to_string(limits::max_algebraic_text_terms) + " terms";
      return std::nullopt;
    }
    s.skip_space();
    Term t{FT(1), std::nullopt};
    bool need_sqrt = true;  // a term without a coefficient is sqrt(m)
    if (s.peek() != 's') {
      std::optional<FT> a;
      error.clear();
      if (!number("a coefficient", limits::max_number_digits, a)) {
        return error.empty() ? malformed("a number or sqrt(m)") : std::nullopt;
      }
      t.coefficient = *a;
      need_sqrt = s.take('*');
    }
    if (need_sqrt) {
      if (!s.take("sqrt(")) {
        return malformed("sqrt(");
      }
      s.skip_space();
      if (s.peek() == '-') {
        s.take('-');
        std::string tok = s.number_token();
        error = "a radicand m > 0, found the negative radicand -" + (tok.size() > 40 ? tok.substr(0, 40) + "..." : tok);
        return std::nullopt;
      }
      std::optional<FT> m;
      error.clear();
      if (!number("a radicand", limits::max_radicand_digits, m)) {
        return error.empty() ? malformed("a radicand (a number > 0) after 'sqrt('") : std::nullopt;
      }
      if (!CGAL::is_positive(*m)) {
        error = "a radicand m > 0, found " + to_rational_string(*m);
        return std::nullopt;
      }
      s.skip_space();
      if (!s.take(')')) {
        return malformed("')' closing sqrt(");
      }
      t.radicand = *m;
    }
    if (negative) {
      t.coefficient = -t.coefficient;
    }
    terms.push_back(t);
    s.skip_space();
    if (s.done()) {
      break;
    }
    if (s.take('+')) {
      negative = false;
    } else if (s.take('-')) {
      negative = true;
    } else {
      return malformed("'+', '-' or the end");
    }
  }
  ParsedRoot out{Root(0), {}};
  for (const Term& t : terms) {
    FT r;
    if (t.radicand && !exact_sqrt(*t.radicand, r)) {
      out.radicands.push_back(*t.radicand);
    }
  }
  for (const Term& t : terms) {
    out.value = out.value + (t.radicand ? sqrt_root(*t.radicand) * t.coefficient : Root(t.coefficient));
  }
  return out;
}

}  // namespace poise::geom
