// The heat map: a matrix of values in [0, 1] as viridis cells, e.g. a MAC matrix between the
// modes of two sweep points, with the chosen assignment outlined.
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "figure_internal.hpp"

namespace chladni::figures {
namespace {

using detail::Canvas;

constexpr Rgb kMissing{0.80, 0.80, 0.82};  // non-finite values: neither 0 nor 1
constexpr Rgb kMarkRim{1.0, 1.0, 1.0};
constexpr Rgb kMark{0.86, 0.10, 0.12};

void validate(const HeatMap& map) {
  if (map.rows < 1 || map.cols < 1 ||
      static_cast<unsigned long long>(map.rows) * static_cast<unsigned long long>(map.cols) !=
          map.values.size()) {
    throw std::invalid_argument(
        fmt::format("chladni::figures: heat map '{}' is {}x{} but has {} values", map.title,
                    map.rows, map.cols, map.values.size()));
  }
}

// Fills the plot area pixel by pixel with the colour of the cell under each pixel centre: no
// anti-aliased seams between cells, and each cell is one flat colour that tests can sample.
void paint_cells(cairo_t* cr, const HeatMap& map, const PlotArea& a) {
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, a.width, a.height);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  auto byte = [](double v) { return static_cast<std::uint32_t>(std::lround(255.0 * v)); };
  for (int y = 0; y < a.height; ++y) {
    const auto r = static_cast<long long>((y + 0.5) / a.height * static_cast<double>(map.rows));
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < a.width; ++x) {
      const auto c = static_cast<long long>((x + 0.5) / a.width * static_cast<double>(map.cols));
      const double v = map.values[static_cast<std::size_t>(r * map.cols + c)];
      const Rgb col = std::isfinite(v) ? viridis(v) : kMissing;
      row[x] = (byte(col.r) << 16) | (byte(col.g) << 8) | byte(col.b);
    }
  }
  cairo_surface_mark_dirty(img);
  cairo_set_source_surface(cr, img, a.x, a.y);
  cairo_rectangle(cr, a.x, a.y, a.width, a.height);
  cairo_fill(cr);
  cairo_surface_destroy(img);
}

// Outlines stay inside their cell, so they never cover a neighbour: a white rim along the cell's
// edge with a red line on its inner part, which stands out on both ends of viridis.
void draw_marked(cairo_t* cr, const HeatMap& map, const PlotArea& a, double s) {
  const double cw = static_cast<double>(a.width) / map.cols;
  const double ch = static_cast<double>(a.height) / map.rows;
  const double red = std::max(1.5, std::min(2.5 * s, std::min(cw, ch) / 8.0));
  const double rim = red + 2.0 * std::max(1.0, s);
  cairo_save(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  for (const auto& [lw, colour] : {std::pair{rim, kMarkRim}, std::pair{red, kMark}}) {
    cairo_new_path(cr);
    for (const auto& [r, c] : map.marked) {
      if (r < 0 || r >= map.rows || c < 0 || c >= map.cols) continue;  // stale selections
      const double inset = rim - lw / 2.0;  // both strokes end at the rim's inner edge
      cairo_rectangle(cr, a.x + c * cw + inset, a.y + r * ch + inset, cw - 2 * inset,
                      ch - 2 * inset);
    }
    cairo_set_line_width(cr, lw);
    detail::set_colour(cr, colour);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// Every label up to ~25 cells; beyond that (or when labels would collide) a 1-2-5 step, so that
// the labels still name cells (1-based) rather than fractions.
long long tick_step(long long n, double cell_px, double min_gap_px) {
  auto fits = [&](long long step) { return n / step <= 25 && step * cell_px >= min_gap_px; };
  for (long long mag = 1; mag <= n; mag *= 10) {
    for (long long m : {1LL, 2LL, 5LL}) {
      if (fits(m * mag)) return m * mag;
    }
  }
  return n;
}

std::vector<long long> cell_ticks(long long n, double cell_px, double min_gap_px) {
  const long long step = tick_step(n, cell_px, min_gap_px);
  std::vector<long long> ticks;
  if (step == 1 || step >= 5) ticks.push_back(1);  // "1, 2, 4" would crowd the first cells
  for (long long k = step == 1 ? 2 : step; k <= n; k += step) ticks.push_back(k);
  if (ticks.empty()) ticks.push_back(1);
  return ticks;
}

void tick_mark(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

void draw_axes(cairo_t* cr, const HeatMap& map, const PlotArea& a, double s) {
  const double font = 11 * s + 2;
  const double cw = static_cast<double>(a.width) / map.cols;
  const double ch = static_cast<double>(a.height) / map.rows;
  const double bottom = a.y + a.height;
  cairo_save(cr);
  detail::set_colour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, a.x - 0.5, a.y - 0.5, a.width + 1.0, a.height + 1.0);
  cairo_stroke(cr);
  // Labels sit at cell centres; x labels need more room than y labels as numbers are wide.
  for (long long c : cell_ticks(map.cols, cw, 2.2 * font)) {
    const double x = std::round(a.x + (c - 0.5) * cw) + 0.5;
    tick_mark(cr, x, bottom, x, bottom + 5 * s);
    detail::draw_text(cr, fmt::format("{}", c), x, bottom + 9 * s, font, 0.5, 0.0, kInk);
  }
  for (long long r : cell_ticks(map.rows, ch, 1.5 * font)) {
    const double y = std::round(a.y + (r - 0.5) * ch) + 0.5;
    tick_mark(cr, a.x - 5 * s, y, a.x, y);
    detail::draw_text(cr, fmt::format("{}", r), a.x - 8 * s, y, font, 1.0, 0.5, kInk);
  }
  detail::draw_text(cr, map.xlabel, a.x + a.width / 2.0, bottom + 34 * s, font + 1, 0.5, 0.0, kInk);
  // The y label is rotated so that it reads bottom to top along the axis.
  cairo_translate(cr, a.x - 50 * s, a.y + a.height / 2.0);
  cairo_rotate(cr, -M_PI / 2);
  detail::draw_text(cr, map.ylabel, 0, 0, font + 1, 0.5, 0.5, kInk);
  cairo_restore(cr);
}

}  // namespace

PlotArea heat_map_plot_area(const FigureOptions& options, long long rows, long long cols) {
  const double s = detail::layout_scale(options.width, options.height);
  const int top = static_cast<int>(std::lround(56 * s));
  const int left = static_cast<int>(std::lround(78 * s));
  const int bottom = static_cast<int>(std::lround(66 * s));
  const int right = static_cast<int>(std::lround(104 * s));  // colour bar and its labels
  const int avail_w = std::max(1, options.width - left - right);
  const int avail_h = std::max(1, options.height - top - bottom);
  // Square-ish cells: a long thin matrix may stretch its cells up to 3:2, no further, so that a
  // 3x30 map does not turn into a strip of slivers or a wall of tall bars.
  double cw = static_cast<double>(avail_w) / std::max(1LL, cols);
  double ch = static_cast<double>(avail_h) / std::max(1LL, rows);
  cw = std::min(cw, 1.5 * ch);
  ch = std::min(ch, 1.5 * cw);
  const int w = std::clamp(static_cast<int>(std::lround(cw * cols)), 1, avail_w);
  const int h = std::clamp(static_cast<int>(std::lround(ch * rows)), 1, avail_h);
  return {left + (avail_w - w) / 2, top + (avail_h - h) / 2, w, h};
}

void render_heat_map(const HeatMap& map, const FigureOptions& options,
                     const std::string& png_path) {
  validate(map);
  Canvas canvas(options.width, options.height);
  cairo_t* cr = canvas.cr();
  const double s = detail::layout_scale(options.width, options.height);
  const PlotArea a = heat_map_plot_area(options, map.rows, map.cols);
  canvas.clear({1.0, 1.0, 1.0});
  paint_cells(cr, map, a);
  draw_marked(cr, map, a, s);
  draw_axes(cr, map, a, s);
  detail::draw_title(cr, map.title, options.width / 2.0, 28 * s, 17 * s + 3, kInk);
  const double bar_h = std::min<double>(a.height, 420 * s);
  detail::ColourBar bar{a.x + a.width + 20 * s,
                        a.y + (a.height - bar_h) / 2.0,
                        16 * s,
                        bar_h,
                        &viridis,
                        {{0.0, "0"}, {0.25, "0.25"}, {0.5, "0.5"}, {0.75, "0.75"}, {1.0, "1"}},
                        "",
                        kInk};
  detail::draw_colour_bar(cr, bar, s);
  canvas.write_png(png_path, options.text);
}

}  // namespace chladni::figures
