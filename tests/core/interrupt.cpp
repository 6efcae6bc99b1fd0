#include "poise/core/interrupt.hpp"

#include <csignal>

#include <catch2/catch.hpp>

TEST_CASE("interrupt: SIGINT sets the flag, check_interrupt throws once it is set", "[core]") {
  poise::clear_interrupt();
  CHECK_FALSE(poise::interrupt_requested());
  CHECK_NOTHROW(poise::check_interrupt());
  poise::install_interrupt_handler();
  std::raise(SIGINT);  // handled: sets the flag, the process goes on
  CHECK(poise::interrupt_requested());
  CHECK_THROWS_AS(poise::check_interrupt(), poise::Interrupted);
  poise::clear_interrupt();
  CHECK_NOTHROW(poise::check_interrupt());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

TEST_CASE("interrupt: the same Ctrl-C delivered twice at once (timeout(1), a terminal's group) is one request",
          "[core]") {
  poise::clear_interrupt();
  poise::install_interrupt_handler();
  // timeout(1) signals its child and then the child's process group: two SIGINTs microseconds apart; the
  // second must neither kill the process nor cut the unwinding short
  std::raise(SIGINT);
  std::raise(SIGINT);
  std::raise(SIGTERM);
  CHECK(poise::interrupt_requested());
  CHECK_THROWS_AS(poise::check_interrupt(), poise::Interrupted);
  poise::clear_interrupt();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
