#include "poise/viz/view.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "poise/core/check.hpp"
#include "poise/geom/exact_input.hpp"

namespace poise::viz {

using geom::to_double;

View parse_view(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    auto x = geom::parse_exact(part);
    POISE_CHECK_ARG(x.has_value(), option + ": expected numbers xmin,ymin,xmax,ymax, found '" + text + "'");
    v.push_back(to_double(*x));
  }
  POISE_CHECK_ARG(v.size() == 4, option + ": expected 4 numbers xmin,ymin,xmax,ymax, found '" + text + "'");
  POISE_CHECK_ARG(v[0] < v[2] && v[1] < v[3], option + ": expected xmin < xmax and ymin < ymax, found '" + text + "'");
  return View{v[0], v[1], v[2], v[3]};
}


View fit_view(const ViewHints& h) {
  std::vector<ViewPoint> pts = h.required;
  if (pts.empty()) {
    pts.push_back({0, 0});
  }
  ViewPoint lo = pts[0], hi = pts[0];
  auto grow = [&](ViewPoint p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  for (ViewPoint p : pts) {
    grow(p);
  }
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 0.5});
  const ViewPoint mid{0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y)};
  auto near = [&](ViewPoint p) { return std::fabs(p.x - mid.x) < 2.5 * span && std::fabs(p.y - mid.y) < 2.5 * span; };
  std::vector<ViewPoint> extra = h.optional;
  for (const auto& c : h.circles) {
    // the whole circle when it is not much larger than the stance
    if (c.radius > 0 && c.radius < 1.5 * span) {
      for (ViewPoint off : {ViewPoint{c.radius, 0}, ViewPoint{-c.radius, 0}, ViewPoint{0, c.radius},
                            ViewPoint{0, -c.radius}}) {
        extra.push_back({c.centre.x + off.x, c.centre.y + off.y});
      }
    }
  }
  for (ViewPoint p : extra) {
    if (near(p)) {
      grow(p);
    }
  }
  double w = std::max(hi.x - lo.x, 0.6), ht = std::max(hi.y - lo.y, 0.6);
  const double pad = std::max(0.2 * std::max(w, ht), 0.12);
  View v{lo.x - pad, lo.y - pad, hi.x + pad, hi.y + pad};
  // keep the picture between 1:2.2 and 2:1 (height:width)
  w = v.xmax - v.xmin;
  ht = v.ymax - v.ymin;
  if (ht > 1.25 * w) {
    const double add = (ht / 1.25 - w) / 2;
    v.xmin -= add;
    v.xmax += add;
  } else if (ht < 0.45 * w) {
    const double add = (0.45 * w - ht) / 2;
    v.ymin -= add;
    v.ymax += add;
  }
  return v;
}

View page_shape(View view) {
  const double w = view.xmax - view.xmin, h = view.ymax - view.ymin;
  if (h > 1.6 * w) {
    view.xmin -= (h / 1.6 - w) / 2;
    view.xmax += (h / 1.6 - w) / 2;
  } else if (h < 0.3 * w) {
    view.ymin -= (0.3 * w - h) / 2;
    view.ymax += (0.3 * w - h) / 2;
  }
  return view;
}

}  // namespace poise::viz
