// The ring mode in an oblique 3-D view, after the seed's Figures 22-26: a cyan zero circle, the
// displacement as height (red), springs as asterisks.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "figure_internal.hpp"

namespace chladni::figures {
namespace {

using detail::Canvas;

constexpr Rgb kCyan{0.0, 0.72, 0.85};
constexpr Rgb kRed{0.85, 0.10, 0.12};
constexpr double kAmplitude = 0.3;  // max |displacement| as a fraction of the radius

// Orthographic view from elevation el: x to the right, y recedes, z up.
struct RingView {
  double scale, cx, cy, se, ce;
  double px(double x, double /*y*/) const { return cx + scale * x; }
  double py(double y, double z) const { return cy - scale * (se * y + ce * z); }
};

void draw_asterisk(cairo_t* cr, double x, double y, double s) {
  const double r = std::max(3.0, 6.0 * s);
  cairo_save(cr);
  cairo_set_line_width(cr, std::max(1.2, 1.6 * s));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_source_rgb(cr, 0.10, 0.15, 0.45);
  for (int k = 0; k < 4; ++k) {
    const double a = k * M_PI / 4;
    cairo_move_to(cr, x - r * std::cos(a), y - r * std::sin(a));
    cairo_line_to(cr, x + r * std::cos(a), y + r * std::sin(a));
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

// Height along the ring at angle theta, linear between neighbouring nodes (periodic).
double height_at(const std::vector<double>& z, double theta) {
  const double n = static_cast<double>(z.size());
  const double pos = theta / (2 * M_PI) * n;
  const auto k = static_cast<std::size_t>(std::floor(pos)) % z.size();
  const double w = pos - std::floor(pos);
  return (1.0 - w) * z[k] + w * z[(k + 1) % z.size()];
}

std::vector<double> scaled_heights(const RingField& ring) {
  const double m = detail::max_abs(ring.values);
  std::vector<double> z(ring.values.size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double v = ring.values[k];
    z[k] = m > 0.0 && std::isfinite(v) ? kAmplitude * v / m : 0.0;
  }
  return z;
}

// One row, centred at (centre_x, y); entries are spaced by their measured text widths so the
// legend stays tidy at any font size.
void draw_legend(cairo_t* cr, double centre_x, double y, double s) {
  const double font = 11 * s + 2, swatch = 22 * s, gap = 6 * s, spacing = 18 * s;
  const char* labels[3] = {"zero circle", "displacement", "spring"};
  double widths[3], total = 0.0;
  cairo_save(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font);
  for (int k = 0; k < 3; ++k) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, labels[k], &e);
    widths[k] = swatch + gap + e.x_advance;
    total += widths[k] + (k < 2 ? spacing : 0.0);
  }
  double x0 = centre_x - total / 2.0;
  cairo_set_line_width(cr, std::max(1.5, 2.2 * s));
  for (int k = 0; k < 3; ++k) {
    if (k < 2) {
      detail::set_colour(cr, k == 0 ? kCyan : kRed);
      cairo_move_to(cr, x0, y);
      cairo_line_to(cr, x0 + swatch, y);
      cairo_stroke(cr);
    } else {
      draw_asterisk(cr, x0 + swatch / 2.0, y, s);
    }
    detail::draw_text(cr, labels[k], x0 + swatch + gap, y, font, 0.0, 0.5, kInk);
    x0 += widths[k] + spacing;
  }
  cairo_restore(cr);
}

}  // namespace

void render_ring(const RingField& ring, const FigureOptions& options, const std::string& png_path) {
  if (ring.values.empty()) {
    throw std::invalid_argument("chladni::figures: ring '" + ring.title + "' has no values");
  }
  Canvas canvas(options.width, options.height);
  cairo_t* cr = canvas.cr();
  const double s = detail::layout_scale(options.width, options.height);
  canvas.clear({1.0, 1.0, 1.0});
  const double el = 34.0 * M_PI / 180.0;
  const double avail_w = options.width - 150 * s, avail_h = options.height - 140 * s;
  const double half_h = std::sin(el) + std::cos(el) * kAmplitude;  // projected half height
  const RingView v{std::min(avail_w / 2.0, avail_h / (2.0 * half_h)), options.width / 2.0,
                   60 * s + avail_h / 2.0, std::sin(el), std::cos(el)};
  const auto z = scaled_heights(ring);
  const std::size_t n = z.size();
  auto node_theta = [n](std::size_t k) { return 2 * M_PI * static_cast<double>(k) / n; };

  // The floor disc gives the circle a plane to sit in.
  cairo_save(cr);
  cairo_translate(cr, v.cx, v.cy);
  cairo_scale(cr, v.scale, v.scale * v.se);
  cairo_arc(cr, 0, 0, 1.0, 0, 2 * M_PI);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.955, 0.965, 0.975);
  cairo_fill(cr);

  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgb(cr, 0.62, 0.64, 0.68);
  if (n <= 240) {  // stems show which height belongs to which node, unreadable when dense
    for (std::size_t k = 0; k < n; ++k) {
      const double c = std::cos(node_theta(k)), sn = std::sin(node_theta(k));
      cairo_move_to(cr, v.px(c, sn), v.py(sn, 0.0));
      cairo_line_to(cr, v.px(c, sn), v.py(sn, z[k]));
    }
    cairo_stroke(cr);
  }
  const int steps = 720;
  auto trace = [&](bool lifted) {
    cairo_new_path(cr);
    for (int k = 0; k <= steps; ++k) {
      const double th = 2 * M_PI * k / steps;
      const double h = lifted ? height_at(z, std::fmod(th, 2 * M_PI)) : 0.0;
      (k == 0 ? cairo_move_to : cairo_line_to)(cr, v.px(std::cos(th), 0), v.py(std::sin(th), h));
    }
    cairo_close_path(cr);
    cairo_stroke(cr);
  };
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, std::max(1.5, 2.2 * s));
  detail::set_colour(cr, kCyan);
  trace(false);
  detail::set_colour(cr, kRed);
  trace(true);
  if (n <= 96) {
    for (std::size_t k = 0; k < n; ++k) {
      const double c = std::cos(node_theta(k)), sn = std::sin(node_theta(k));
      cairo_arc(cr, v.px(c, sn), v.py(sn, z[k]), std::max(1.5, 2.6 * s), 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  for (long long m : ring.marked) {
    if (m < 1 || m > static_cast<long long>(n)) continue;
    const std::size_t k = static_cast<std::size_t>(m - 1);
    const double c = std::cos(node_theta(k)), sn = std::sin(node_theta(k));
    draw_asterisk(cr, v.px(c, sn), v.py(sn, z[k]), s);
  }
  detail::draw_text(cr, "node 1", v.px(1.0, 0) + 8 * s, v.py(0.0, 0.0), 11 * s + 2, 0.0, 0.5, kInk);
  detail::draw_title(cr, ring.title, options.width / 2.0, 28 * s, 17 * s + 3, kInk);
  draw_legend(cr, options.width / 2.0, options.height - 30 * s, s);
  canvas.write_png(png_path, options.text);
}

}  // namespace chladni::figures
