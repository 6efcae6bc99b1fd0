// poise: exact equilibrium and stability regions of a planar body on curved contacts (and the bundled thesis
// pipeline). Subcommands register themselves (command.hpp).

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <mutex>
#include <sstream>

#include "command.hpp"
#include "poise/core/check.hpp"
#include "poise/core/interrupt.hpp"

namespace poise::cli {

std::vector<std::pair<std::string, CommandSetup>>& registered_commands() {
  static std::vector<std::pair<std::string, CommandSetup>> commands;
  return commands;
}


bool register_command(const std::string& name, CommandSetup setup) {
  registered_commands().emplace_back(name, std::move(setup));
  return true;
}


std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  return parts;
}


double parse_finite(const std::string& text, const std::string& option, double max_abs) {
  std::ostringstream lim;
  lim << max_abs;
  const std::string expected = option + ": expected a finite number of magnitude at most " + lim.str();
  // strtod: overflow gives ±HUGE_VAL (not finite, refused below), underflow the nearest tiny double
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const std::size_t used = static_cast<std::size_t>(end - text.c_str());
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || used != text.size()) {
    throw BadInput(expected + ", found '" + text + "'");
  }
  if (!std::isfinite(v) || std::abs(v) > max_abs) {
    throw BadInput(expected + ", found " + text);
  }
  return v;
}

namespace {
std::mutex g_progress_mutex;
bool g_progress_open = false;  // a progress line without its newline is on stderr
}  // namespace

void progress_line(const std::string& text, bool last) {
  std::lock_guard<std::mutex> lock(g_progress_mutex);
  std::cerr << "\r" << text << (last ? "\n" : "") << std::flush;
  g_progress_open = !last;
}

void end_progress_line() {
  std::lock_guard<std::mutex> lock(g_progress_mutex);
  if (g_progress_open) {
    std::cerr << "\n";
    g_progress_open = false;
  }
}

}  // namespace poise::cli


int main(int argc, char** argv) {
  CLI::App app{"poise — exact equilibrium and stability regions of a planar body touching fixed curves"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "poise 0.1.0");
  auto& commands = poise::cli::registered_commands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [name, setup] : commands) {
    setup(app);
  }
  poise::install_interrupt_handler();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    // usage errors are bad input
    return code == 0 ? 0 : 2;
  } catch (const poise::cli::ExitStatus& s) {
    return s.code;
  } catch (const poise::cli::BadInput& e) {
    poise::cli::end_progress_line();
    std::cerr << "poise: error: " << e.what() << "\n";
    return 2;
  } catch (const poise::InvalidArgument& e) {
    poise::cli::end_progress_line();
    std::cerr << "poise: error: " << e.what() << "\n";
    return 2;
  } catch (const poise::Interrupted&) {
    poise::cli::end_progress_line();
    std::cerr << "poise: interrupted\n";
    return 130;  // the shell's status for death by SIGINT
  } catch (const std::exception& e) {
    poise::cli::end_progress_line();
    std::cerr << "poise: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
