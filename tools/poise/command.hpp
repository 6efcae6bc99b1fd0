#pragma once
// Subcommand registry of the `poise` CLI: every cmd_<name>.cpp adds its CLI11 subcommand through a static
// registrar, so new commands need no edit of main.cpp.
//
// Exit status contract (scene-format.md): 0 answered, 1 a negative answer where a command defines one
// (e.g. `certify`: not certified), 2 bad input (file, field, expected vs found), 3 internal error.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace poise::cli {

/// Bad input from the user (file, JSON path, expected vs found): exit status 2.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A command's callback may throw this to exit with a given status after printing its answer.
struct ExitStatus {
  int code;
};

/// Adds one subcommand to `app`; called once at start-up.
using CommandSetup = std::function<void(CLI::App& app)>;

/// Registers a subcommand setup (sorted by name for --help).
bool register_command(const std::string& name, CommandSetup setup);

/// All registered setups.
std::vector<std::pair<std::string, CommandSetup>>& registered_commands();

/// Parses "x,y" (exact rational text per component) — the CLI's way to give points.
std::vector<std::string> split_commas(const std::string& text);

/// The number an option's text spells as a double: finite, |x| <= max_abs; otherwise BadInput
/// "OPTION: expected a finite number ..., found 'TEXT'" (nan, inf, 1e999 and trailing text included).
double parse_finite(const std::string& text, const std::string& option, double max_abs);

/// Rewrites the progress line on stderr ("\r" + text), ended by a newline when `last`; thread-safe.
void progress_line(const std::string& text, bool last);
/// Ends an unfinished progress line, so that the message printed next (an error, "poise: interrupted")
/// starts a line of its own.
void end_progress_line();

}  // namespace poise::cli

#define POISE_CONCAT_INNER(a, b) a##b
#define POISE_CONCAT(a, b) POISE_CONCAT_INNER(a, b)
/// Registers `setup` (a function void(CLI::App&)) as the subcommand `name`.
#define POISE_REGISTER_COMMAND(name, setup) \
  static const bool POISE_CONCAT(poise_cmd_registered_, __LINE__) = ::poise::cli::register_command(name, setup)
