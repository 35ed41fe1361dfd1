// Validation, bilinear sampling and the marching-squares zero contour of lattice fields.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "figure_internal.hpp"

namespace chladni::figures::detail {

void validate(const LatticeField& field) {
  if (field.nx < 1 || field.ny < 1 ||
      static_cast<unsigned long long>(field.nx) * static_cast<unsigned long long>(field.ny) !=
          field.values.size()) {
    throw std::invalid_argument(
        fmt::format("chladni::figures: lattice field '{}' is {}x{} but has {} values", field.title,
                    field.nx, field.ny, field.values.size()));
  }
}

double max_abs(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) m = std::max(m, std::abs(v));
  }
  return m;
}

double sample_bilinear(const LatticeField& field, double s, double t) {
  // A 1-wide lattice has no interpolation direction; clamp keeps the index valid.
  const double smax = static_cast<double>(field.nx - 1);
  const double tmax = static_cast<double>(field.ny - 1);
  s = std::clamp(s, 0.0, smax);
  t = std::clamp(t, 0.0, tmax);
  const long long i0 = std::min(static_cast<long long>(s), std::max(0LL, field.nx - 2));
  const long long j0 = std::min(static_cast<long long>(t), std::max(0LL, field.ny - 2));
  const long long i1 = std::min(i0 + 1, field.nx - 1);
  const long long j1 = std::min(j0 + 1, field.ny - 1);
  const double fs = s - static_cast<double>(i0);
  const double ft = t - static_cast<double>(j0);
  auto at = [&](long long i, long long j) { return field.values[j * field.nx + i]; };
  const double bottom = (1.0 - fs) * at(i0, j0) + fs * at(i1, j0);
  const double top = (1.0 - fs) * at(i0, j1) + fs * at(i1, j1);
  return (1.0 - ft) * bottom + ft * top;
}

namespace {

struct Point {
  double s, t;
};

// Position of the zero crossing on the edge from corner a (value va) to corner b (value vb).
Point crossing(Point a, double va, Point b, double vb) {
  const double w = va / (va - vb);
  return {a.s + w * (b.s - a.s), a.t + w * (b.t - a.t)};
}

void add(std::vector<Segment>& out, Point p, Point q) { out.push_back({p.s, p.t, q.s, q.t}); }

void contour_cell(const std::vector<double>& v, long long nx, long long i, long long j,
                  std::vector<Segment>& out) {
  // Corners counter-clockwise from bottom-left; edge k joins corner k and corner k+1.
  const Point c[4] = {{double(i), double(j)},
                      {double(i + 1), double(j)},
                      {double(i + 1), double(j + 1)},
                      {double(i), double(j + 1)}};
  const double val[4] = {v[j * nx + i], v[j * nx + i + 1], v[(j + 1) * nx + i + 1],
                         v[(j + 1) * nx + i]};
  for (double x : val) {
    if (!std::isfinite(x)) return;  // no meaningful contour through NaN/inf
  }
  bool pos[4];
  for (int k = 0; k < 4; ++k) pos[k] = val[k] >= 0.0;
  Point p[4];
  bool cut[4];
  int ncut = 0;
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    cut[k] = pos[k] != pos[n];
    if (cut[k]) {
      p[k] = crossing(c[k], val[k], c[n], val[n]);
      ++ncut;
    }
  }
  if (ncut == 2) {
    int e[2], m = 0;
    for (int k = 0; k < 4; ++k) {
      if (cut[k]) e[m++] = k;
    }
    add(out, p[e[0]], p[e[1]]);
  } else if (ncut == 4) {
    // Saddle: the centre value decides whether corner 0's sign region passes through the middle.
    const double centre = 0.25 * (val[0] + val[1] + val[2] + val[3]);
    if ((centre >= 0.0) == pos[0]) {
      add(out, p[0], p[1]);  // cut off corner 1
      add(out, p[2], p[3]);  // cut off corner 3
    } else {
      add(out, p[3], p[0]);  // cut off corner 0
      add(out, p[1], p[2]);  // cut off corner 2
    }
  }
}

}  // namespace

std::vector<Segment> zero_contour(const std::vector<double>& values, long long nx, long long ny) {
  std::vector<Segment> out;
  for (long long j = 0; j + 1 < ny; ++j) {
    for (long long i = 0; i + 1 < nx; ++i) contour_cell(values, nx, i, j, out);
  }
  return out;
}

}  // namespace chladni::figures::detail
