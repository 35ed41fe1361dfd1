// Colour maps as piecewise-linear interpolation between published anchor colours.
#include <algorithm>
#include <array>
#include <cmath>

#include "chladni/figures.hpp"

namespace chladni::figures {
namespace {

struct Anchor {
  double t;
  unsigned char r, g, b;
};

template <std::size_t N>
Rgb interpolate(const std::array<Anchor, N>& anchors, double t) {
  if (!(t > 0.0)) t = 0.0;  // also maps NaN to the low end instead of propagating it
  t = std::min(t, 1.0);
  std::size_t k = 1;
  while (k + 1 < N && anchors[k].t < t) ++k;
  const Anchor& lo = anchors[k - 1];
  const Anchor& hi = anchors[k];
  const double w = (t - lo.t) / (hi.t - lo.t);
  auto mix = [w](unsigned char a, unsigned char b) { return ((1.0 - w) * a + w * b) / 255.0; };
  return {mix(lo.r, hi.r), mix(lo.g, hi.g), mix(lo.b, hi.b)};
}

// matplotlib's viridis sampled every 1/16 (enough that linear interpolation is within 1/255).
constexpr std::array<Anchor, 17> kViridis{{{0.0000, 68, 1, 84},
                                           {0.0625, 72, 26, 108},
                                           {0.1250, 71, 47, 125},
                                           {0.1875, 65, 68, 135},
                                           {0.2500, 59, 82, 139},
                                           {0.3125, 52, 96, 141},
                                           {0.3750, 44, 114, 142},
                                           {0.4375, 39, 127, 142},
                                           {0.5000, 33, 145, 140},
                                           {0.5625, 31, 158, 137},
                                           {0.6250, 40, 174, 128},
                                           {0.6875, 62, 188, 116},
                                           {0.7500, 94, 201, 98},
                                           {0.8125, 127, 211, 78},
                                           {0.8750, 170, 220, 50},
                                           {0.9375, 208, 225, 28},
                                           {1.0000, 253, 231, 37}}};

// ColorBrewer RdBu (reversed so that negative is blue) with a pure white centre: "still" = white.
constexpr std::array<Anchor, 9> kDiverging{{{0.000, 33, 102, 172},
                                            {0.125, 67, 147, 195},
                                            {0.250, 146, 197, 222},
                                            {0.375, 209, 229, 240},
                                            {0.500, 255, 255, 255},
                                            {0.625, 253, 219, 199},
                                            {0.750, 244, 165, 130},
                                            {0.875, 214, 96, 77},
                                            {1.000, 178, 24, 43}}};

}  // namespace

Rgb viridis(double t) { return interpolate(kViridis, t); }

Rgb diverging(double t) { return interpolate(kDiverging, t); }

Rgb gray_reversed(double t) {
  if (!(t > 0.0)) t = 0.0;
  const double v = 1.0 - std::min(t, 1.0);
  return {v, v, v};
}

}  // namespace chladni::figures
