#pragma once
// Shared, private helpers of the figure library: a Cairo canvas with PNG output, text and
// colour-bar drawing, and lattice-field sampling / contouring. Not installed, not public API.

#include <cairo.h>

#include <array>
#include <string>
#include <vector>

#include "chladni/figures.hpp"

namespace chladni::figures {

/// The colour of text, axes and outlines in every figure.
inline constexpr Rgb kInk{0.12, 0.12, 0.14};

}  // namespace chladni::figures

namespace chladni::figures::detail {

/// Writes an opaque ARGB32 image surface as an RGB PNG (fast zlib level); throws with the path.
void write_surface_png(cairo_surface_t* surface, const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& text = {});

/// Owns an ARGB32 image surface and its drawing context.
class Canvas {
 public:
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  cairo_surface_t* surface() const { return surface_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Fills the whole canvas with one colour.
  void clear(Rgb colour) const;
  /// Writes the canvas as PNG; throws std::runtime_error naming the path on failure.
  void write_png(const std::string& path,
                 const std::vector<std::pair<std::string, std::string>>& text = {}) const;

 private:
  int width_;
  int height_;
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

/// Layout unit: 1.0 for a 640-pixel figure, so margins and fonts scale with the image.
double layout_scale(int width, int height);

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0);

/// Draws UTF-8 text with Cairo's toy API; (x, y) is the anchor, ax/ay in [0,1] place the anchor
/// at the left/centre/right and top/middle/bottom of the text's ink box.
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size, double ax,
               double ay, Rgb colour, bool bold = false);

/// Centred title with its middle at height y.
void draw_title(cairo_t* cr, const std::string& title, double centre_x, double y, double size,
                Rgb colour);

/// A colour bar with its tick labels on the right; ticks are (t in [0,1], label) from bottom.
struct ColourBar {
  double x, y, width, height;
  Rgb (*map)(double);
  std::vector<std::pair<double, std::string>> ticks;
  std::string caption;
  Rgb text_colour;
};
void draw_colour_bar(cairo_t* cr, const ColourBar& bar, double scale);

/// Spring node marker: a red disc with a white rim so it stands out on any background.
void draw_spring_marker(cairo_t* cr, double x, double y, double scale);

/// Throws std::invalid_argument unless values.size() == nx*ny with nx, ny >= 1.
void validate(const LatticeField& field);

double max_abs(const std::vector<double>& values);

/// Bilinear value at continuous lattice coordinates s in [0, nx-1], t in [0, ny-1] (0 = node 1).
double sample_bilinear(const LatticeField& field, double s, double t);

/// A straight piece of a contour in continuous lattice coordinates.
struct Segment {
  double s0, t0, s1, t1;
};

/// Zero level set of the signed field by marching squares (linear interpolation along cell edges,
/// saddle cells resolved by the cell-centre average). Zero counts as positive so that exact zeros
/// on nodes give one line instead of two. values[(j)*nx + i] with 0-based i, j.
std::vector<Segment> zero_contour(const std::vector<double>& values, long long nx, long long ny);

inline std::vector<Segment> zero_contour(const LatticeField& f) {
  return zero_contour(f.values, f.nx, f.ny);
}

}  // namespace chladni::figures::detail
