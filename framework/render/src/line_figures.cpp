// 1-D figures: the x-y line plot (string/beam mode shapes) and the oblique ring view.
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "figure_internal.hpp"

namespace chladni::figures {
namespace {

using detail::Canvas;

constexpr Rgb kGrid{0.90, 0.90, 0.92};
// Tableau-10: distinguishable, print-safe series colours.
constexpr std::array<Rgb, 10> kSeries{{{0.122, 0.467, 0.706},
                                       {1.000, 0.498, 0.055},
                                       {0.173, 0.627, 0.173},
                                       {0.839, 0.153, 0.157},
                                       {0.580, 0.404, 0.741},
                                       {0.549, 0.337, 0.294},
                                       {0.890, 0.467, 0.761},
                                       {0.498, 0.498, 0.498},
                                       {0.737, 0.741, 0.133},
                                       {0.090, 0.745, 0.812}}};

struct Range {
  double lo, hi;
};

// Data range of finite values; a degenerate range is widened so the axis still has a scale.
Range widen(Range r, double pad_fraction) {
  if (!(r.lo <= r.hi)) return {0.0, 1.0};
  if (r.hi - r.lo <= 1e-300) {
    const double d = std::max(1e-12, std::abs(r.lo) * 0.1);
    return {r.lo - d, r.hi + d};
  }
  const double pad = (r.hi - r.lo) * pad_fraction;
  return {r.lo - pad, r.hi + pad};
}

Range data_range(const LineFigure& fig, bool x_axis) {
  Range r{1e300, -1e300};
  for (const auto& sr : fig.series) {
    for (double v : x_axis ? sr.x : sr.y) {
      if (std::isfinite(v)) r = {std::min(r.lo, v), std::max(r.hi, v)};
    }
  }
  return r;
}

double log10_or_gap(double v) { return v > 0.0 ? std::log10(v) : std::nan(""); }

// A figure with log axes is drawn as a linear one of log10(x) and/or log10(y); non-positive
// values become gaps (NaN), which the curve, label and spring code already skip.
LineFigure to_log_axes(const LineFigure& fig) {
  LineFigure out = fig;
  for (auto& sr : out.series) {
    if (fig.log_x) std::transform(sr.x.begin(), sr.x.end(), sr.x.begin(), log10_or_gap);
    if (fig.log_y) std::transform(sr.y.begin(), sr.y.end(), sr.y.begin(), log10_or_gap);
    // A point left out at x <= 0 must not stretch the y range either.
    for (std::size_t i = 0; fig.log_x && i < std::min(sr.x.size(), sr.y.size()); ++i)
      if (std::isnan(sr.x[i])) sr.y[i] = std::nan("");
  }
  for (auto& l : out.labels) {
    if (fig.log_x) l.x = log10_or_gap(l.x);
    if (fig.log_y) l.y = log10_or_gap(l.y);
  }
  if (fig.log_x)
    std::transform(out.marked_x.begin(), out.marked_x.end(), out.marked_x.begin(), log10_or_gap);
  return out;
}

// Ticks at 1, 2 or 5 times a power of ten, about `target` of them inside the range.
std::vector<double> nice_ticks(Range r, int target) {
  const double raw = (r.hi - r.lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
  std::vector<double> ticks;
  for (double k = std::ceil(r.lo / step); k * step <= r.hi + step * 1e-9; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);  // print 0, not 1e-17
  }
  return ticks;
}

struct Axes {
  PlotArea a;
  Range x, y;
  double px(double v) const { return a.x + (v - x.lo) / (x.hi - x.lo) * a.width; }
  double py(double v) const { return a.y + a.height - (v - y.lo) / (y.hi - y.lo) * a.height; }
};

// Tick label: the value, or 10^value on a log axis (at whole decades only).
std::string tick_label(double t, bool log) {
  if (!log) return fmt::format("{:g}", t);
  return fmt::format("1e{:d}", static_cast<int>(std::lround(t)));
}

std::vector<double> axis_ticks(Range r, bool log) {
  std::vector<double> ticks = nice_ticks(r, 6);
  if (!log) return ticks;
  std::vector<double> decades;
  for (double t : ticks)
    if (std::abs(t - std::round(t)) < 1e-9) decades.push_back(std::round(t));
  if (decades.empty())
    for (double t = std::ceil(r.lo); t <= r.hi; t += 1.0) decades.push_back(t);
  return decades;
}

void draw_axes(cairo_t* cr, const Axes& ax, const LineFigure& fig, double s) {
  const double font = 11 * s + 2;
  cairo_save(cr);
  cairo_set_line_width(cr, 1.0);
  for (double t : axis_ticks(ax.x, fig.log_x)) {
    const double x = std::round(ax.px(t)) + 0.5;
    detail::set_colour(cr, kGrid);
    cairo_move_to(cr, x, ax.a.y);
    cairo_line_to(cr, x, ax.a.y + ax.a.height);
    cairo_stroke(cr);
    detail::set_colour(cr, kInk);
    cairo_move_to(cr, x, ax.a.y + ax.a.height);
    cairo_line_to(cr, x, ax.a.y + ax.a.height + 5 * s);
    cairo_stroke(cr);
    detail::draw_text(cr, tick_label(t, fig.log_x), x, ax.a.y + ax.a.height + 9 * s, font, 0.5, 0.0,
                      kInk);
  }
  for (double t : axis_ticks(ax.y, fig.log_y)) {
    const double y = std::round(ax.py(t)) + 0.5;
    detail::set_colour(cr, t == 0.0 && !fig.log_y ? Rgb{0.70, 0.70, 0.73} : kGrid);
    cairo_move_to(cr, ax.a.x, y);
    cairo_line_to(cr, ax.a.x + ax.a.width, y);
    cairo_stroke(cr);
    detail::set_colour(cr, kInk);
    cairo_move_to(cr, ax.a.x - 5 * s, y);
    cairo_line_to(cr, ax.a.x, y);
    cairo_stroke(cr);
    detail::draw_text(cr, tick_label(t, fig.log_y), ax.a.x - 8 * s, y, font, 1.0, 0.5, kInk);
  }
  detail::set_colour(cr, kInk);
  cairo_rectangle(cr, ax.a.x - 0.5, ax.a.y - 0.5, ax.a.width + 1.0, ax.a.height + 1.0);
  cairo_stroke(cr);
  detail::draw_text(cr, fig.xlabel, ax.a.x + ax.a.width / 2.0, ax.a.y + ax.a.height + 34 * s,
                    font + 1, 0.5, 0.0, kInk);
  // The y label is rotated so that it reads bottom to top along the axis.
  cairo_translate(cr, ax.a.x - 56 * s, ax.a.y + ax.a.height / 2.0);
  cairo_rotate(cr, -M_PI / 2);
  detail::draw_text(cr, fig.ylabel, 0, 0, font + 1, 0.5, 0.5, kInk);
  cairo_restore(cr);
}

void draw_curve(cairo_t* cr, const Axes& ax, const LineSeries& sr) {
  const std::size_t n = std::min(sr.x.size(), sr.y.size());
  bool pen_down = false;  // NaN breaks the line instead of drawing to (0, 0)
  cairo_new_path(cr);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(sr.x[i]) || !std::isfinite(sr.y[i])) {
      pen_down = false;
      continue;
    }
    (pen_down ? cairo_line_to : cairo_move_to)(cr, ax.px(sr.x[i]), ax.py(sr.y[i]));
    pen_down = true;
  }
  cairo_stroke(cr);
}

double marker_radius(double s) { return std::max(2.5, 3.5 * s); }

// One filled path of dots: a curve of a single point has no line to stroke at all.
void draw_points(cairo_t* cr, const Axes& ax, const LineSeries& sr, double s) {
  const std::size_t n = std::min(sr.x.size(), sr.y.size());
  cairo_new_path(cr);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(sr.x[i]) || !std::isfinite(sr.y[i])) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, ax.px(sr.x[i]), ax.py(sr.y[i]), marker_radius(s), 0, 2 * M_PI);
  }
  cairo_fill(cr);
}

void draw_springs(cairo_t* cr, const Axes& ax, const LineFigure& fig, double s) {
  const double y0 = ax.y.lo <= 0.0 && 0.0 <= ax.y.hi ? ax.py(0.0) : ax.a.y + ax.a.height;
  for (double x : fig.marked_x) {
    if (!std::isfinite(x) || x < ax.x.lo || x > ax.x.hi) continue;
    const double X = ax.px(x);
    cairo_set_source_rgba(cr, 0.86, 0.10, 0.12, 0.35);
    cairo_set_line_width(cr, 1.0);
    const double dash[] = {4.0 * s, 3.0 * s};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_move_to(cr, X, ax.a.y);
    cairo_line_to(cr, X, ax.a.y + ax.a.height);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    detail::draw_spring_marker(cr, X, y0, s);
  }
}

void draw_series(cairo_t* cr, const Axes& ax, const LineFigure& fig, double s) {
  cairo_save(cr);
  cairo_rectangle(cr, ax.a.x, ax.a.y, ax.a.width, ax.a.height);
  cairo_clip(cr);
  cairo_set_line_width(cr, std::max(1.2, 2.0 * s));
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t k = 0; k < fig.series.size(); ++k) {
    detail::set_colour(cr, kSeries[k % kSeries.size()]);
    draw_curve(cr, ax, fig.series[k]);
    if (fig.markers) draw_points(cr, ax, fig.series[k], s);
  }
  draw_springs(cr, ax, fig, s);
  cairo_restore(cr);
}

void draw_labels(cairo_t* cr, const Axes& ax, const LineFigure& fig, double s) {
  for (const auto& l : fig.labels) {
    if (!std::isfinite(l.x) || !std::isfinite(l.y) || l.x < ax.x.lo || l.x > ax.x.hi) continue;
    const double X = ax.px(l.x), Y = ax.py(l.y);
    detail::set_colour(cr, kInk);
    cairo_arc(cr, X, Y, 2.5 * s + 0.5, 0, 2 * M_PI);
    cairo_fill(cr);
    detail::draw_text(cr, l.text, X, Y - 6 * s, 9 * s + 2, 0.5, 1.0, kInk);
  }
}

void draw_legend(cairo_t* cr, const Axes& ax, const LineFigure& fig, double s) {
  std::vector<std::size_t> shown;
  for (std::size_t k = 0; k < fig.series.size(); ++k) {
    if (!fig.series[k].label.empty()) shown.push_back(k);
  }
  if (shown.empty() && fig.marked_x.empty()) return;
  const double font = 11 * s + 2, row = font * 1.5, swatch = 22 * s;
  double text_w = 0.0;
  cairo_save(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font);
  auto widen_for = [&](const std::string& t) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.c_str(), &e);
    text_w = std::max(text_w, e.x_advance);
  };
  for (std::size_t k : shown) widen_for(fig.series[k].label);
  if (!fig.marked_x.empty()) widen_for("spring");
  const std::size_t rows = shown.size() + (fig.marked_x.empty() ? 0 : 1);
  const double w = swatch + text_w + 24 * s, h = rows * row + 10 * s;
  const double x = ax.a.x + ax.a.width - w - 8 * s, y = ax.a.y + 8 * s;
  cairo_rectangle(cr, x, y, w, h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.78);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t r = 0; r < rows; ++r) {
    const double cy = y + 5 * s + row * (r + 0.5);
    if (r < shown.size()) {
      detail::set_colour(cr, kSeries[shown[r] % kSeries.size()]);
      cairo_set_line_width(cr, std::max(1.2, 2.0 * s));
      cairo_move_to(cr, x + 8 * s, cy);
      cairo_line_to(cr, x + 8 * s + swatch, cy);
      cairo_stroke(cr);
      if (fig.markers) {
        cairo_arc(cr, x + 8 * s + swatch / 2, cy, marker_radius(s), 0, 2 * M_PI);
        cairo_fill(cr);
      }
    } else {
      detail::draw_spring_marker(cr, x + 8 * s + swatch / 2, cy, s);
    }
    const std::string& label = r < shown.size() ? fig.series[shown[r]].label : "spring";
    detail::draw_text(cr, label, x + 16 * s + swatch, cy, font, 0.0, 0.5, kInk);
  }
  cairo_restore(cr);
}

}  // namespace

void render_line_plot(const LineFigure& linear_or_log, const FigureOptions& options,
                      const std::string& png_path) {
  const LineFigure figure =
      linear_or_log.log_x || linear_or_log.log_y ? to_log_axes(linear_or_log) : linear_or_log;
  Canvas canvas(options.width, options.height);
  cairo_t* cr = canvas.cr();
  const double s = detail::layout_scale(options.width, options.height);
  canvas.clear({1.0, 1.0, 1.0});
  const int left = static_cast<int>(78 * s), top = static_cast<int>(56 * s);
  const PlotArea a{left, top, options.width - left - static_cast<int>(24 * s),
                   options.height - top - static_cast<int>(66 * s)};
  // Markers at the ends of the x range would be cut in half by the frame without some padding.
  const double x_pad = figure.markers ? 0.04 : 0.0;
  const Axes ax{a, widen(data_range(figure, true), x_pad), widen(data_range(figure, false), 0.08)};
  draw_axes(cr, ax, figure, s);
  draw_series(cr, ax, figure, s);
  draw_labels(cr, ax, figure, s);
  draw_legend(cr, ax, figure, s);
  detail::draw_title(cr, figure.title, options.width / 2.0, 28 * s, 17 * s + 3, kInk);
  canvas.write_png(png_path, options.text);
}

}  // namespace chladni::figures
