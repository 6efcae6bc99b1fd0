#pragma once
// The world window of a stance figure: parsing --view, fitting a window around what the figure must show,
// and widening it to a readable page shape. Doubles [m] in W.

#include <string>
#include <vector>

namespace poise::viz {

/// A rectangle of the world frame W [m].
struct View {
  double xmin = 0, ymin = 0, xmax = 1, ymax = 1;
};

/// Parses "xmin,ymin,xmax,ymax" [m]. \throws poise::InvalidArgument naming `option` unless xmin < xmax, ymin < ymax.
View parse_view(const std::string& text, const std::string& option);

/// A point of W [m] for view fitting.
struct ViewPoint {
  double x = 0, y = 0;
};

/// What a window should show: `required` points always; `optional` points and the full `circles` (centre,
/// radius) only when they are near the required ones (within 2.5 spans of their centre; circles only when
/// their radius is below 1.5 spans), so that a far pole or a huge inflection circle does not shrink the stance.
struct ViewHints {
  std::vector<ViewPoint> required;
  std::vector<ViewPoint> optional;
  struct Circle {
    ViewPoint centre;
    double radius = 0;
  };
  std::vector<Circle> circles;
};

/// The window: the bounding box of the hints (at least 0.6 m each way) padded by 20 % (at least 0.12 m), kept
/// between 1:2.2 and 1.25:1 (height:width).
View fit_view(const ViewHints& hints);

/// `v` widened about its centre so that height:width lies in [0.3, 1.6] (equal scales on both axes need it).
View page_shape(View v);

}  // namespace poise::viz
