#pragma once
// Exact algebraic numbers read from text in the grammar geom::to_exact_string prints: a sum of terms, each
// a rational "a" or "a*sqrt(m)" / "sqrt(m)" with rationals a and m > 0 ("1/2 - 3/5*sqrt(5)", "-sqrt(2)",
// "0.25 + 2*sqrt(3/7)"). Rationals are read as geom::parse_exact reads them (decimals, fractions, exponents),
// never through a double. Every limit (core/limits.hpp: length, terms, radicand digits) is checked before
// the value is built.

#include <optional>
#include <string>
#include <vector>

#include "poise/geom/algebraic.hpp"

namespace poise::geom {

/// A parsed number: its value and the radicands m of its terms that are not rational squares.
struct ParsedRoot {
  Root value;
  std::vector<FT> radicands;
};

/// Parses `text`. \return nullopt with `error` saying what is wrong and where ("malformed at character 7:
/// expected a number after 'sqrt('", "negative radicand -5", "at most 64 terms", ...).
std::optional<ParsedRoot> parse_root(const std::string& text, std::string& error);

}  // namespace poise::geom
