// 3-D surface view of a lattice field (MATLAB surfc look-alike), drawn with the painter's
// algorithm under an orthographic oblique projection.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "figure_internal.hpp"

namespace chladni::figures {
namespace {

using detail::Canvas;

constexpr double kMaxQuads = 80.0;
constexpr double kHeight = 0.5;             // z of the field's maximum, box half-width is 1
constexpr double kFloor = -kHeight - 0.45;  // contour plane below the surface

struct Vec3 {
  double x, y, z;
};

// MATLAB's viewmtx(az, el): rows are screen-right, screen-up and towards-the-viewer.
struct View {
  double ca, sa, ce, se;
  double scale = 1.0, cx = 0.0, cy = 0.0;
  View(double az_deg, double el_deg)
      : ca(std::cos(az_deg * M_PI / 180)),
        sa(std::sin(az_deg * M_PI / 180)),
        ce(std::cos(el_deg * M_PI / 180)),
        se(std::sin(el_deg * M_PI / 180)) {}
  double right(Vec3 p) const { return ca * p.x + sa * p.y; }
  double up(Vec3 p) const { return -se * sa * p.x + se * ca * p.y + ce * p.z; }
  double depth(Vec3 p) const { return ce * sa * p.x - ce * ca * p.y + se * p.z; }
  double px(Vec3 p) const { return cx + scale * right(p); }
  double py(Vec3 p) const { return cy - scale * up(p); }
};

// Uniform scale and centre that fit the whole box (floor to top) into the plot rectangle.
void fit(View& v, double ax, double ay, const PlotArea& a) {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (double x : {-ax, ax}) {
    for (double y : {-ay, ay}) {
      for (double z : {kFloor, kHeight}) {
        const Vec3 p{x, y, z};
        xmin = std::min(xmin, v.right(p));
        xmax = std::max(xmax, v.right(p));
        ymin = std::min(ymin, v.up(p));
        ymax = std::max(ymax, v.up(p));
      }
    }
  }
  v.scale = std::min(a.width / (xmax - xmin), a.height / (ymax - ymin));
  v.cx = a.x + a.width / 2.0 - v.scale * (xmin + xmax) / 2.0;
  v.cy = a.y + a.height / 2.0 + v.scale * (ymin + ymax) / 2.0;
}

void path_polygon(cairo_t* cr, const View& v, std::initializer_list<Vec3> pts) {
  bool first = true;
  for (const Vec3& p : pts) {
    if (first) {
      cairo_move_to(cr, v.px(p), v.py(p));
    } else {
      cairo_line_to(cr, v.px(p), v.py(p));
    }
    first = false;
  }
  cairo_close_path(cr);
}

// Back walls and floor with a light grid: the viewer sits at -x, -y, so walls are at +x and +y.
void draw_box(cairo_t* cr, const View& v, double ax, double ay, double scale) {
  const Vec3 f[4] = {{-ax, -ay, kFloor}, {ax, -ay, kFloor}, {ax, ay, kFloor}, {-ax, ay, kFloor}};
  const Vec3 t2{ax, ay, kHeight}, t1{ax, -ay, kHeight}, t3{-ax, ay, kHeight};
  cairo_save(cr);
  cairo_set_line_width(cr, std::max(0.6, 0.8 * scale));
  for (auto quad :
       {std::array<Vec3, 4>{f[0], f[1], f[2], f[3]}, std::array<Vec3, 4>{f[1], f[2], t2, t1},
        std::array<Vec3, 4>{f[3], f[2], t2, t3}}) {
    path_polygon(cr, v, {quad[0], quad[1], quad[2], quad[3]});
    cairo_set_source_rgb(cr, 0.965, 0.965, 0.975);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.62, 0.63, 0.66);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0.86, 0.87, 0.89);
  for (int k = 1; k < 8; ++k) {
    const double w = -1.0 + 2.0 * k / 8.0;
    const Vec3 segs[4][2] = {{{w * ax, -ay, kFloor}, {w * ax, ay, kFloor}},
                             {{-ax, w * ay, kFloor}, {ax, w * ay, kFloor}},
                             {{w * ax, ay, kFloor}, {w * ax, ay, kHeight}},
                             {{ax, w * ay, kFloor}, {ax, w * ay, kHeight}}};
    for (const auto& sg : segs) {
      cairo_move_to(cr, v.px(sg[0]), v.py(sg[0]));
      cairo_line_to(cr, v.px(sg[1]), v.py(sg[1]));
    }
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

// Contours of the normalised field on the floor: the nodal line bold, a few levels thin.
void draw_floor_contours(cairo_t* cr, const View& v, const LatticeField& f, double ax, double ay,
                         double inv, double scale) {
  const double sx = 2.0 * ax / std::max(1LL, f.nx - 1);
  const double sy = 2.0 * ay / std::max(1LL, f.ny - 1);
  auto stroke_level = [&](double level, Rgb colour, double width) {
    std::vector<double> shifted(f.values.size());
    for (std::size_t k = 0; k < shifted.size(); ++k) shifted[k] = f.values[k] * inv - level;
    cairo_new_path(cr);
    for (const auto& g : detail::zero_contour(shifted, f.nx, f.ny)) {
      const Vec3 p{-ax + g.s0 * sx, -ay + g.t0 * sy, kFloor};
      const Vec3 q{-ax + g.s1 * sx, -ay + g.t1 * sy, kFloor};
      cairo_move_to(cr, v.px(p), v.py(p));
      cairo_line_to(cr, v.px(q), v.py(q));
    }
    detail::set_colour(cr, colour);
    cairo_set_line_width(cr, width);
    cairo_stroke(cr);
  };
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (double level : {-0.75, -0.5, -0.25, 0.25, 0.5, 0.75}) {
    stroke_level(level, viridis((level + 1.0) / 2.0), std::max(0.7, 1.0 * scale));
  }
  stroke_level(0.0, kInk, std::max(1.2, 1.8 * scale));
  cairo_restore(cr);
}

struct Quad {
  Vec3 p[4];
  double depth;
  std::size_t order;  // tie-break keeps the sort, and hence the bytes, deterministic
};

// The surface resampled on at most kMaxQuads x kMaxQuads quads, in world coordinates.
std::vector<Quad> build_quads(const LatticeField& f, double ax, double ay, double inv,
                              const View& v) {
  const int mx = static_cast<int>(std::min<double>(std::max(2LL, f.nx), kMaxQuads + 1));
  const int my = static_cast<int>(std::min<double>(std::max(2LL, f.ny), kMaxQuads + 1));
  auto point = [&](int a, int b) {
    const double s = static_cast<double>(a) / (mx - 1);
    const double t = static_cast<double>(b) / (my - 1);
    double u = detail::sample_bilinear(f, s * (f.nx - 1), t * (f.ny - 1)) * inv;
    if (!std::isfinite(u)) u = 0.0;
    return Vec3{-ax + 2.0 * ax * s, -ay + 2.0 * ay * t, kHeight * u};
  };
  std::vector<Quad> quads;
  quads.reserve(static_cast<std::size_t>(mx - 1) * (my - 1));
  for (int b = 0; b + 1 < my; ++b) {
    for (int a = 0; a + 1 < mx; ++a) {
      Quad q{
          {point(a, b), point(a + 1, b), point(a + 1, b + 1), point(a, b + 1)}, 0.0, quads.size()};
      for (const Vec3& p : q.p) q.depth += v.depth(p) / 4.0;
      quads.push_back(q);
    }
  }
  std::sort(quads.begin(), quads.end(), [](const Quad& l, const Quad& r) {
    return l.depth != r.depth ? l.depth < r.depth : l.order < r.order;
  });
  return quads;
}

// Lambert factor of the quad for a light from the upper left, so the relief reads in 3-D.
double shading(const Quad& q) {
  const Vec3 d1{q.p[2].x - q.p[0].x, q.p[2].y - q.p[0].y, q.p[2].z - q.p[0].z};
  const Vec3 d2{q.p[3].x - q.p[1].x, q.p[3].y - q.p[1].y, q.p[3].z - q.p[1].z};
  Vec3 n{d1.y * d2.z - d1.z * d2.y, d1.z * d2.x - d1.x * d2.z, d1.x * d2.y - d1.y * d2.x};
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (len == 0.0) return 1.0;
  const Vec3 light{-0.45, -0.35, 0.82};
  const double c = std::abs(n.x * light.x + n.y * light.y + n.z * light.z) / len;
  return 0.72 + 0.28 * c;
}

void draw_surface(cairo_t* cr, const View& v, const std::vector<Quad>& quads, double scale,
                  bool mesh) {
  cairo_save(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Quad& q : quads) {
    const double zmean = (q.p[0].z + q.p[1].z + q.p[2].z + q.p[3].z) / 4.0;
    const Rgb base = viridis((zmean / kHeight + 1.0) / 2.0);
    const double k = shading(q);
    path_polygon(cr, v, {q.p[0], q.p[1], q.p[2], q.p[3]});
    cairo_set_source_rgb(cr, base.r * k, base.g * k, base.b * k);
    cairo_fill_preserve(cr);
    // Stroking with the fill colour closes the hairline seams anti-aliasing leaves between quads.
    cairo_set_line_width(cr, 0.6);
    cairo_stroke_preserve(cr);
    if (mesh) {
      cairo_set_source_rgba(cr, 0.05, 0.05, 0.08, 0.22);
      cairo_set_line_width(cr, std::max(0.4, 0.5 * scale));
      cairo_stroke(cr);
    }
    cairo_new_path(cr);
  }
  cairo_restore(cr);
}

}  // namespace

void render_surface(const LatticeField& field, const FigureOptions& options,
                    const std::string& png_path) {
  detail::validate(field);
  Canvas canvas(options.width, options.height);
  cairo_t* cr = canvas.cr();
  const double s = detail::layout_scale(options.width, options.height);
  canvas.clear({1.0, 1.0, 1.0});

  const double m = detail::max_abs(field.values);
  const double inv = m > 0.0 ? 1.0 / m : 0.0;
  const double big = static_cast<double>(std::max(std::max(1LL, field.nx - 1), field.ny - 1));
  const double ax = std::max(1LL, field.nx - 1) / big;
  const double ay = std::max(1LL, field.ny - 1) / big;
  const PlotArea area{static_cast<int>(20 * s), static_cast<int>(60 * s),
                      options.width - static_cast<int>(124 * s),
                      options.height - static_cast<int>(80 * s)};
  View view(-37.5, 30.0);
  fit(view, ax, ay, area);

  draw_box(cr, view, ax, ay, s);
  draw_floor_contours(cr, view, field, ax, ay, inv, s);
  const auto quads = build_quads(field, ax, ay, inv, view);
  const double per_side = std::sqrt(static_cast<double>(quads.size()));
  draw_surface(cr, view, quads, s, per_side <= 0.25 * view.scale);
  for (const auto& [i, j] : field.marked) {
    if (i < 1 || i > field.nx || j < 1 || j > field.ny) continue;
    const double u = field.values[(j - 1) * field.nx + (i - 1)] * inv;
    const Vec3 p{-ax + 2.0 * ax * (i - 1) / std::max(1LL, field.nx - 1),
                 -ay + 2.0 * ay * (j - 1) / std::max(1LL, field.ny - 1),
                 kHeight * (std::isfinite(u) ? u : 0.0)};
    detail::draw_spring_marker(cr, view.px(p), view.py(p), s);
  }

  detail::draw_title(cr, field.title, options.width / 2.0, 28 * s, 17 * s + 3, kInk);
  const double bar_h = std::min(area.height * 0.7, 360 * s);
  detail::ColourBar bar{options.width - 84 * s,
                        area.y + (area.height - bar_h) / 2.0,
                        16 * s,
                        bar_h,
                        &viridis,
                        {{0.0, "-1"}, {0.25, "-0.5"}, {0.5, "0"}, {0.75, "0.5"}, {1.0, "1"}},
                        "u / max|u|",
                        kInk};
  detail::draw_colour_bar(cr, bar, s);
  canvas.write_png(png_path, options.text);
}

}  // namespace chladni::figures
