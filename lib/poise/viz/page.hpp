#pragma once
// One drawing page (SVG or PNG) behind which Cairo stays: every figure of poise is drawn on a Page, in page
// coordinates (points; origin top left, y downwards). Axes (axes.hpp) map data to the page; charts
// (chart.hpp), stick figures (stick_figure.hpp) and the stance plotter (plot.hpp) draw through it.
//
// Drawing follows Cairo's model: build a path (move_to, line_to, arc, rectangle, ...), then fill() or
// stroke() it (which clears it). The page is painted white when it is created.
//
// Output is deterministic: the same calls give the same bytes, also for the n-th page of a process (Cairo
// numbers SVG surfaces with a process-wide counter; the SVG is kept in memory and those ids are renumbered
// in order of appearance before it is written).
//
//   viz::Page page(640, 420);
//   page.rectangle({10, 10, 100, 50});
//   page.fill(viz::palette(0));
//   page.text({60, 80}, "label", viz::Font{12}, viz::kBlack, 0.5, 0.5);  // centred
//   page.write("out.svg");

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace poise::viz {

/// An RGB colour, channels in [0, 1].
struct Rgb {
  double r = 0, g = 0, b = 0;
};
constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{1, 1, 1};

/// The i-th colour of the series palette (6 colours: blue, orange, green, purple, grey, red), cyclic; a
/// negative i counts from the end.
Rgb palette(int i);

/// A point on the page [pt], y downwards.
struct Pt {
  double x = 0, y = 0;
};

/// A rectangle on the page [pt]: top-left corner and size.
struct Box {
  double left = 0, top = 0, width = 0, height = 0;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

/// How a path is stroked. `dash` is the on/off pattern [pt] (empty: solid).
struct Stroke {
  Rgb colour;
  double width = 1;
  double alpha = 1;
  std::vector<double> dash;
  Stroke(const Rgb& c = {}, double w = 1, double a = 1, std::vector<double> d = {})
      : colour(c), width(w), alpha(a), dash(std::move(d)) {}
};

/// The dash pattern of dashed curves (6 on, 4 off).
inline const std::vector<double>& dashed() {
  static const std::vector<double> d{6, 4};
  return d;
}

/// Text: size [pt], weight. The face is DejaVu Sans everywhere.
struct Font {
  double size = 11;
  bool bold = false;
};

enum class Format { Svg, Png };

class Page {
 public:
  /// A white page of `width` x `height` [pt] (PNG: pixels, rounded up).
  /// \throws poise::InvalidArgument unless 0 < width, height <= 20000.
  Page(double width, double height, Format format = Format::Svg);
  ~Page();
  Page(const Page&) = delete;
  Page& operator=(const Page&) = delete;
  Page(Page&&) noexcept;
  Page& operator=(Page&&) noexcept;

  double width() const;
  double height() const;
  Format format() const;

  // path construction (page coordinates)
  void move_to(Pt p);
  void line_to(Pt p);
  /// Polyline through `pts` (a new sub-path); closed when `close`.
  void polyline(const std::vector<Pt>& pts, bool close = false);
  void rectangle(const Box& b);
  /// Circle of radius r about c as a new sub-path.
  void circle(Pt c, double r);
  /// Arc about c from angle a0 to a1 [rad], increasing angles turn clockwise on the page (Cairo's sense).
  void arc(Pt c, double r, double a0, double a1);
  /// The same, counter-clockwise on the page.
  void arc_negative(Pt c, double r, double a0, double a1);
  void new_sub_path();
  void close_path();
  /// Even-odd instead of non-zero winding for the following fills (holes).
  void set_even_odd(bool on);

  // painting: fill/stroke use the current path and clear it (keep = true keeps it for one more call)
  void fill(const Rgb& colour, double alpha = 1, bool keep = false);
  void stroke(const Stroke& s, bool keep = false);
  /// Line cap and join: round (default) or butt/miter.
  void set_round_caps(bool round);

  // state
  /// Clips what follows to `b` (or to the current path) until the matching pop().
  void push_clip(const Box& b);
  void push_clip_path();
  /// Moves the origin to `origin` and rotates by `angle` [rad, clockwise on the page] until pop().
  void push_transform(Pt origin, double angle);
  void pop();

  // text
  /// Draws `s` with its anchor at `at`: align_x = 0 left, 0.5 centre, 1 right of the advance width;
  /// align_y = 0 baseline, 0.5 middle, 1 top of the capitals (0.72 of the size).
  void text(Pt at, const std::string& s, const Font& font, const Rgb& colour, double align_x = 0,
            double align_y = 0);
  /// The same, over a white halo (readable over lines and fills).
  void text_halo(Pt at, const std::string& s, const Font& font, const Rgb& colour);
  /// Advance width of `s` [pt].
  double text_width(const std::string& s, const Font& font);
  /// The largest size in [min_size, font.size] (steps of 0.5) at which `s` fits `width`.
  double fit_text(const std::string& s, const Font& font, double width, double min_size);

  /// Finishes the page and returns the file's bytes (SVG text with renumbered ids, or PNG). The page cannot
  /// be drawn on afterwards. \throws poise::InvalidArgument when Cairo reports an error.
  std::string finish();
  /// finish() and write to `path`. \throws poise::InvalidArgument naming the path when it cannot be written.
  void write(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Renumbers Cairo's SVG surface ids (id="surfaceN", #surfaceN) in order of first appearance, so that the
/// bytes of a page do not depend on how many pages the process drew before.
std::string renumber_svg_ids(const std::string& svg);

}  // namespace poise::viz
