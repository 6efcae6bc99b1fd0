#include "poise/viz/page.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include <cairo-svg.h>
#include <cairo.h>

#include "poise/core/check.hpp"
#include "poise/core/constants.hpp"

namespace poise::viz {

Rgb palette(int i) {
  static const Rgb kPalette[] = {{0.12, 0.32, 0.62}, {0.84, 0.37, 0.0}, {0.0, 0.55, 0.35},
                                 {0.6, 0.1, 0.45},   {0.5, 0.5, 0.5},   {0.8, 0.15, 0.15}};
  return kPalette[((i % 6) + 6) % 6];
}

namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void select_font(cairo_t* cr, const Font& f) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         f.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, f.size);
}

}  // namespace

struct Page::Impl {
  double width = 0, height = 0;
  Format format = Format::Svg;
  std::string bytes;  // the SVG stream while drawing
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  bool finished = false;

  ~Impl() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }
  cairo_t* ctx() const {
    POISE_CHECK_ARG(!finished, "the page is finished; it cannot be drawn on");
    return cr;
  }
  void source(const Rgb& c, double alpha) const { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }
};

Page::Page(double width, double height, Format format) : impl_(std::make_unique<Impl>()) {
  POISE_CHECK_ARG(width > 0 && height > 0 && width <= 20000 && height <= 20000,
                  "a page must be between 0 and 20000 pt on each side");
  impl_->width = width;
  impl_->height = height;
  impl_->format = format;
  if (format == Format::Svg) {
    impl_->surface = cairo_svg_surface_create_for_stream(append_bytes, &impl_->bytes, width, height);
    cairo_svg_surface_restrict_to_version(impl_->surface, CAIRO_SVG_VERSION_1_1);
  } else {
    impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)),
                                                static_cast<int>(std::ceil(height)));
  }
  POISE_CHECK_ARG(cairo_surface_status(impl_->surface) == CAIRO_STATUS_SUCCESS, "cairo: cannot create a page");
  impl_->cr = cairo_create(impl_->surface);
  cairo_set_line_join(impl_->cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_ROUND);
  cairo_rectangle(impl_->cr, 0, 0, width, height);
  fill(kWhite);
}

Page::~Page() = default;
Page::Page(Page&&) noexcept = default;
Page& Page::operator=(Page&&) noexcept = default;

double Page::width() const { return impl_->width; }
double Page::height() const { return impl_->height; }
Format Page::format() const { return impl_->format; }

void Page::move_to(Pt p) { cairo_move_to(impl_->ctx(), p.x, p.y); }
void Page::line_to(Pt p) { cairo_line_to(impl_->ctx(), p.x, p.y); }

void Page::polyline(const std::vector<Pt>& pts, bool close) {
  if (pts.empty()) {
    return;
  }
  move_to(pts[0]);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    line_to(pts[i]);
  }
  if (close) {
    close_path();
  }
}

void Page::rectangle(const Box& b) { cairo_rectangle(impl_->ctx(), b.left, b.top, b.width, b.height); }

void Page::circle(Pt c, double r) {
  cairo_t* cr = impl_->ctx();
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x, c.y, r, 0, 2 * kPi);
}

void Page::arc(Pt c, double r, double a0, double a1) { cairo_arc(impl_->ctx(), c.x, c.y, r, a0, a1); }
void Page::arc_negative(Pt c, double r, double a0, double a1) {
  cairo_arc_negative(impl_->ctx(), c.x, c.y, r, a0, a1);
}
void Page::new_sub_path() { cairo_new_sub_path(impl_->ctx()); }
void Page::close_path() { cairo_close_path(impl_->ctx()); }
void Page::set_even_odd(bool on) {
  cairo_set_fill_rule(impl_->ctx(), on ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
}

void Page::fill(const Rgb& colour, double alpha, bool keep) {
  cairo_t* cr = impl_->ctx();
  impl_->source(colour, alpha);
  keep ? cairo_fill_preserve(cr) : cairo_fill(cr);
}

void Page::stroke(const Stroke& s, bool keep) {
  cairo_t* cr = impl_->ctx();
  impl_->source(s.colour, s.alpha);
  cairo_set_line_width(cr, s.width);
  if (!s.dash.empty()) {
    cairo_set_dash(cr, s.dash.data(), static_cast<int>(s.dash.size()), 0);
  }
  keep ? cairo_stroke_preserve(cr) : cairo_stroke(cr);
  if (!s.dash.empty()) {
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

void Page::set_round_caps(bool round) {
  cairo_t* cr = impl_->ctx();
  cairo_set_line_cap(cr, round ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, round ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
}

void Page::push_clip(const Box& b) {
  cairo_t* cr = impl_->ctx();
  cairo_save(cr);
  cairo_rectangle(cr, b.left, b.top, b.width, b.height);
  cairo_clip(cr);
}

void Page::push_clip_path() {
  cairo_t* cr = impl_->ctx();
  cairo_save(cr);
  cairo_clip(cr);
}

void Page::push_transform(Pt origin, double angle) {
  cairo_t* cr = impl_->ctx();
  cairo_save(cr);
  cairo_translate(cr, origin.x, origin.y);
  cairo_rotate(cr, angle);
}

void Page::pop() { cairo_restore(impl_->ctx()); }

void Page::text(Pt at, const std::string& s, const Font& font, const Rgb& colour, double align_x, double align_y) {
  cairo_t* cr = impl_->ctx();
  select_font(cr, font);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  impl_->source(colour, 1);
  cairo_move_to(cr, at.x - align_x * e.x_advance, at.y + align_y * font.size * 0.72);
  cairo_show_text(cr, s.c_str());
}

void Page::text_halo(Pt at, const std::string& s, const Font& font, const Rgb& colour) {
  cairo_t* cr = impl_->ctx();
  select_font(cr, font);
  cairo_move_to(cr, at.x, at.y);
  cairo_text_path(cr, s.c_str());
  stroke({kWhite, 3, 0.85, {}});
  text(at, s, font, colour);
}

double Page::text_width(const std::string& s, const Font& font) {
  cairo_t* cr = impl_->ctx();
  select_font(cr, font);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

double Page::fit_text(const std::string& s, const Font& font, double width, double min_size) {
  Font f = font;
  for (; f.size > min_size; f.size -= 0.5) {
    if (text_width(s, f) <= width) {
      break;
    }
  }
  return f.size;
}

std::string Page::finish() {
  Impl& m = *impl_;
  POISE_CHECK_ARG(!m.finished, "the page is already finished");
  cairo_show_page(m.cr);
  const cairo_status_t st = cairo_status(m.cr);
  POISE_CHECK_ARG(st == CAIRO_STATUS_SUCCESS, std::string("cairo: ") + cairo_status_to_string(st));
  cairo_destroy(m.cr);
  m.cr = nullptr;
  m.finished = true;
  std::string out;
  if (m.format == Format::Svg) {
    cairo_surface_finish(m.surface);
    POISE_CHECK_ARG(cairo_surface_status(m.surface) == CAIRO_STATUS_SUCCESS, "cairo: cannot finish the SVG page");
    out = renumber_svg_ids(m.bytes);
  } else {
    const cairo_status_t ps = cairo_surface_write_to_png_stream(m.surface, append_bytes, &out);
    POISE_CHECK_ARG(ps == CAIRO_STATUS_SUCCESS, "cairo: cannot encode the PNG page");
  }
  cairo_surface_destroy(m.surface);
  m.surface = nullptr;
  return out;
}

void Page::write(const std::string& path) {
  const std::string bytes = finish();
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  out.close();
  POISE_CHECK_ARG(static_cast<bool>(out), "cannot write the file " + path);
}

std::string renumber_svg_ids(const std::string& in) {
  std::map<std::string, int> ids;
  std::string out;
  out.reserve(in.size());
  const std::string key = "surface";
  std::size_t i = 0;
  while (i < in.size()) {
    const std::size_t k = in.find(key, i);
    if (k == std::string::npos) {
      out.append(in, i, std::string::npos);
      break;
    }
    std::size_t e = k + key.size();
    while (e < in.size() && std::isdigit(static_cast<unsigned char>(in[e]))) {
      ++e;
    }
    out.append(in, i, k + key.size() - i);
    // only ids and references: id="surfaceN" or #surfaceN (text on the page is left alone)
    const bool is_id = (k >= 4 && in.compare(k - 4, 4, "id=\"") == 0) || (k >= 1 && in[k - 1] == '#');
    if (e > k + key.size() && is_id) {
      const std::string num = in.substr(k + key.size(), e - k - key.size());
      const auto it = ids.emplace(num, static_cast<int>(ids.size()) + 1).first;
      out += std::to_string(it->second);
    } else {
      out.append(in, k + key.size(), e - k - key.size());
    }
    i = e;
  }
  return out;
}

}  // namespace poise::viz
