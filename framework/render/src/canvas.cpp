// Cairo canvas, text and colour-bar helpers shared by all PNG figures.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "figure_internal.hpp"

namespace chladni::figures::detail {

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 16384 || height > 16384) {
    throw std::invalid_argument(
        fmt::format("chladni::figures: image size {}x{} out of range [16, 16384]", width, height));
  }
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cr_ = cairo_create(surface_);
  if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_status(cr_));
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
    throw std::runtime_error("chladni::figures: cannot create a Cairo canvas: " + why);
  }
  // Pin the font options so that output does not depend on the desktop's font settings.
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr_, fo);
  cairo_font_options_destroy(fo);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::clear(Rgb colour) const {
  cairo_save(cr_);
  set_colour(cr_, colour);
  cairo_paint(cr_);
  cairo_restore(cr_);
}

void Canvas::write_png(const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& text) const {
  write_surface_png(surface_, path, text);
}

double layout_scale(int width, int height) { return std::min(width, height) / 640.0; }

void set_colour(cairo_t* cr, Rgb c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size, double ax,
               double ay, Rgb colour, bool bold) {
  if (text.empty()) return;
  cairo_save(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  // Vertical placement uses the font's cap height rather than the ink box, so that labels with
  // and without descenders line up.
  cairo_font_extents_t fext;
  cairo_font_extents(cr, &fext);
  const double cap = fext.ascent * 0.72;
  const double left = x - ext.x_bearing - ax * ext.width;
  const double baseline = y + cap * (1.0 - ay);
  set_colour(cr, colour);
  cairo_move_to(cr, left, baseline);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

void draw_title(cairo_t* cr, const std::string& title, double centre_x, double y, double size,
                Rgb colour) {
  draw_text(cr, title, centre_x, y, size, 0.5, 0.5, colour, true);
}

void draw_colour_bar(cairo_t* cr, const ColourBar& bar, double scale) {
  cairo_save(cr);
  // Many stops make a non-linear map (viridis) look right; a linear gradient per stop pair.
  cairo_pattern_t* grad = cairo_pattern_create_linear(0, bar.y + bar.height, 0, bar.y);
  constexpr int kStops = 64;
  for (int k = 0; k <= kStops; ++k) {
    const double t = static_cast<double>(k) / kStops;
    const Rgb c = bar.map(t);
    cairo_pattern_add_color_stop_rgb(grad, t, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, bar.x, bar.y, bar.width, bar.height);
  cairo_set_source(cr, grad);
  cairo_fill(cr);
  cairo_pattern_destroy(grad);

  cairo_set_line_width(cr, 1.0);
  set_colour(cr, bar.text_colour, 0.8);
  cairo_rectangle(cr, bar.x + 0.5, bar.y + 0.5, bar.width - 1.0, bar.height - 1.0);
  cairo_stroke(cr);
  const double font = 11.0 * scale + 2.0;
  for (const auto& [t, label] : bar.ticks) {
    const double y = std::round(bar.y + bar.height * (1.0 - t)) + 0.5;
    cairo_move_to(cr, bar.x + bar.width, y);
    cairo_line_to(cr, bar.x + bar.width + 4.0 * scale, y);
    cairo_stroke(cr);
    draw_text(cr, label, bar.x + bar.width + 6.0 * scale, y, font, 0.0, 0.5, bar.text_colour);
  }
  if (!bar.caption.empty()) {
    // Left-aligned with the bar: a centred caption would run into the plot on its left.
    draw_text(cr, bar.caption, bar.x, bar.y - 10.0 * scale, font, 0.0, 1.0, bar.text_colour);
  }
  cairo_restore(cr);
}

void draw_spring_marker(cairo_t* cr, double x, double y, double scale) {
  const double r = std::max(2.5, 4.5 * scale);
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0.0, 2.0 * M_PI);
  cairo_set_source_rgb(cr, 0.86, 0.10, 0.12);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_set_line_width(cr, std::max(1.0, 1.2 * scale));
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace chladni::figures::detail
