#include "poise/viz/stick_figure.hpp"

#include <string>

#include "poise/core/check.hpp"

namespace poise::viz {

void draw_stick_figure(Page& page, const Axes& ax, const StickFigure& s) {
  POISE_CHECK_ARG(s.x.size() == s.y.size(), "stick figure: " + std::to_string(s.x.size()) + " x and " +
                                                std::to_string(s.y.size()) + " y joint coordinates");
  const auto at = [&](int j) {
    POISE_CHECK_ARG(j >= 0 && static_cast<std::size_t>(j) < s.x.size(),
                    "stick figure: joint index " + std::to_string(j) + " out of range");
    return ax.page(s.x[static_cast<std::size_t>(j)], s.y[static_cast<std::size_t>(j)]);
  };
  for (const StickChain& c : s.chains) {
    if (c.joints.size() < 2) {
      continue;
    }
    page.move_to(at(c.joints[0]));
    for (std::size_t i = 1; i < c.joints.size(); ++i) {
      page.line_to(at(c.joints[i]));
    }
    page.stroke(c.stroke);
  }
  for (int j : s.dots) {
    page.circle(at(j), s.dot_radius);
    page.fill(s.dot_colour);
  }
}

}  // namespace poise::viz
