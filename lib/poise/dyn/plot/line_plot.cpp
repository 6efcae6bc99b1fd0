#include "poise/dyn/plot/line_plot.hpp"
namespace poise::dyn::plot {
void write_svg(const std::string&, const std::string&, const std::vector<Panel>&, double, double) {}
}
