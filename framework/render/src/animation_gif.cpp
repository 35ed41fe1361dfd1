// Animated GIF of a mode: shape·sin(2πk/frames) on a diverging map, written with giflib.
#include <fcntl.h>
#include <fmt/format.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "figure_internal.hpp"

namespace chladni::figures {
namespace {

// Palette layout: a 249-step diverging ramp (odd count so that index 124 is exactly white), then
// the few fixed colours the frame needs.
constexpr int kRamp = 249;
constexpr GifByteType kBackground = 250;
constexpr GifByteType kFrame = 251;
constexpr GifByteType kMarker = 252;

ColorMapObject* make_palette() {
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  if (map == nullptr) throw std::runtime_error("chladni::figures: out of memory for GIF palette");
  auto byte = [](double v) { return static_cast<GifByteType>(std::lround(255.0 * v)); };
  for (int k = 0; k < 256; ++k) map->Colors[k] = {255, 255, 255};
  for (int k = 0; k < kRamp; ++k) {
    const Rgb c = diverging(static_cast<double>(k) / (kRamp - 1));
    map->Colors[k] = {byte(c.r), byte(c.g), byte(c.b)};
  }
  map->Colors[kBackground] = {255, 255, 255};
  map->Colors[kFrame] = {40, 40, 46};
  map->Colors[kMarker] = {20, 20, 20};
  return map;
}

// Index image of the plot at unit amplitude; frames only rescale the value, so the bilinear
// samples are computed once and stored as normalised values.
struct Raster {
  int width, height;
  PlotArea area;
  std::vector<double> unit;  // u/max|u| per pixel of the plot area
};

// `norm` maps to the ends of the colour ramp: max|shape| for a mode, the largest amplitude of a
// complex motion (so that its two parts share one scale).
Raster sample(const LatticeField& f, const AnimationOptions& o, double norm) {
  // Thin margins: a GIF has no title band; centre the lattice with a 6-pixel border.
  const int border = 6;
  const double aspect = static_cast<double>(std::max(1LL, f.nx - 1)) / std::max(1LL, f.ny - 1);
  int w = o.width - 2 * border, h = static_cast<int>(std::lround(w / aspect));
  if (h > o.height - 2 * border) {
    h = o.height - 2 * border;
    w = static_cast<int>(std::lround(h * aspect));
  }
  Raster r{o.width,
           o.height,
           {(o.width - w) / 2, (o.height - h) / 2, std::max(1, w), std::max(1, h)},
           {}};
  const double inv = norm > 0.0 ? 1.0 / norm : 0.0;
  r.unit.resize(static_cast<std::size_t>(r.area.width) * r.area.height);
  for (int y = 0; y < r.area.height; ++y) {
    const double t = (r.area.height - y - 0.5) / r.area.height * static_cast<double>(f.ny - 1);
    for (int x = 0; x < r.area.width; ++x) {
      const double s = (x + 0.5) / r.area.width * static_cast<double>(f.nx - 1);
      const double u = detail::sample_bilinear(f, s, t) * inv;
      r.unit[static_cast<std::size_t>(y) * r.area.width + x] = std::isfinite(u) ? u : 0.0;
    }
  }
  return r;
}

std::vector<GifByteType> frame_pixels(const Raster& r, const LatticeField& f, double amplitude) {
  std::vector<GifByteType> px(static_cast<std::size_t>(r.width) * r.height, kBackground);
  const PlotArea& a = r.area;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const double u = amplitude * r.unit[static_cast<std::size_t>(y) * a.width + x];
      const double t = std::clamp((u + 1.0) / 2.0, 0.0, 1.0);  // fixed limits ±max|shape|
      px[static_cast<std::size_t>(a.y + y) * r.width + a.x + x] =
          static_cast<GifByteType>(std::lround(t * (kRamp - 1)));
    }
  }
  auto put = [&](int x, int y, GifByteType c) {
    if (x >= 0 && y >= 0 && x < r.width && y < r.height) {
      px[static_cast<std::size_t>(y) * r.width + x] = c;
    }
  };
  for (int x = a.x - 1; x <= a.x + a.width; ++x) {
    put(x, a.y - 1, kFrame);
    put(x, a.y + a.height, kFrame);
  }
  for (int y = a.y - 1; y <= a.y + a.height; ++y) {
    put(a.x - 1, y, kFrame);
    put(a.x + a.width, y, kFrame);
  }
  for (const auto& [i, j] : f.marked) {  // springs: small dark squares
    if (i < 1 || i > f.nx || j < 1 || j > f.ny) continue;
    const int cx =
        a.x + static_cast<int>(std::lround((i - 1.0) / std::max(1LL, f.nx - 1) * a.width));
    const int cy = a.y + a.height -
                   static_cast<int>(std::lround((j - 1.0) / std::max(1LL, f.ny - 1) * a.height));
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) put(cx + dx, cy + dy, kMarker);
    }
  }
  return px;
}

// giflib reports errors as codes; this keeps every failure message naming the file.
[[noreturn]] void fail(const std::string& path, int code) {
  throw std::runtime_error(
      fmt::format("chladni::figures: cannot write GIF '{}': {}", path, GifErrorString(code)));
}

class GifWriter {
 public:
  // EGifOpenFileName creates the file 0600; opening it here with 0666 lets the umask decide, as
  // for every other output file, so that a web server can serve the gallery's animations.
  explicit GifWriter(const std::string& path) : path_(path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) fail(path, E_GIF_ERR_OPEN_FAILED);
    int err = 0;
    gif_ = EGifOpenFileHandle(fd, &err);
    if (gif_ == nullptr) {
      ::close(fd);
      fail(path, err);
    }
    EGifSetGifVersion(gif_, true);  // GIF89a: needed for delays and the loop extension
  }
  ~GifWriter() {
    if (gif_ != nullptr) EGifCloseFile(gif_, nullptr);
  }
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void check(int rc) const {
    if (rc == GIF_ERROR) fail(path_, gif_->Error);
  }
  GifFileType* get() const { return gif_; }
  void close() {
    int err = 0;
    const int rc = EGifCloseFile(gif_, &err);
    gif_ = nullptr;  // giflib frees the handle even when closing fails
    if (rc == GIF_ERROR) fail(path_, err);
  }

 private:
  std::string path_;
  GifFileType* gif_ = nullptr;
};

void put_header(GifWriter& w, int width, int height) {
  ColorMapObject* palette = make_palette();
  const int rc = EGifPutScreenDesc(w.get(), width, height, 8, kBackground, palette);
  GifFreeMapObject(palette);  // giflib copied it
  w.check(rc);
  // NETSCAPE2.0 application extension, loop count 0 = forever.
  static const GifByteType app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
  static const GifByteType loop[] = {1, 0, 0};
  w.check(EGifPutExtensionLeader(w.get(), APPLICATION_EXT_FUNC_CODE));
  w.check(EGifPutExtensionBlock(w.get(), sizeof app, app));
  w.check(EGifPutExtensionBlock(w.get(), sizeof loop, loop));
  w.check(EGifPutExtensionTrailer(w.get()));
}

void put_frame(GifWriter& w, const std::vector<GifByteType>& px, int width, int height, int delay) {
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = delay;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  EGifGCBToExtension(&gcb, ext);
  w.check(EGifPutExtension(w.get(), GRAPHICS_EXT_FUNC_CODE, 4, ext));
  w.check(EGifPutImageDesc(w.get(), 0, 0, width, height, false, nullptr));
  std::vector<GifByteType> line(static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    std::copy_n(px.begin() + static_cast<std::ptrdiff_t>(y) * width, width, line.begin());
    w.check(EGifPutLine(w.get(), line.data(), width));
  }
}

void check_options(const AnimationOptions& options, const std::string& gif_path) {
  if (options.frames < 1 || options.frames > 10000 || options.width < 16 || options.height < 16 ||
      options.width > 4096 || options.height > 4096 || options.delay_centiseconds < 0 ||
      options.delay_centiseconds > 65535) {
    throw std::invalid_argument(fmt::format(
        "chladni::figures: bad animation options for '{}' ({} frames, {}x{}, delay {})", gif_path,
        options.frames, options.width, options.height, options.delay_centiseconds));
  }
}

}  // namespace

void write_animation_gif(const LatticeField& shape, const AnimationOptions& options,
                         const std::string& gif_path) {
  detail::validate(shape);
  check_options(options, gif_path);
  const Raster raster = sample(shape, options, detail::max_abs(shape.values));
  GifWriter writer(gif_path);
  put_header(writer, options.width, options.height);
  for (int k = 0; k < options.frames; ++k) {
    const double amplitude = std::sin(2.0 * M_PI * k / options.frames);
    put_frame(writer, frame_pixels(raster, shape, amplitude), options.width, options.height,
              options.delay_centiseconds);
  }
  writer.close();
}

void write_motion_gif(const LatticeField& re, const LatticeField& im,
                      const AnimationOptions& options, const std::string& gif_path) {
  detail::validate(re);
  detail::validate(im);
  if (re.nx != im.nx || re.ny != im.ny)
    throw std::invalid_argument(fmt::format(
        "chladni::figures: the two parts of the motion in '{}' differ in size", gif_path));
  check_options(options, gif_path);
  double norm = 0.0;
  for (std::size_t k = 0; k < re.values.size(); ++k)
    norm = std::max(norm, std::hypot(re.values[k], im.values[k]));
  const Raster a = sample(re, options, norm), b = sample(im, options, norm);
  GifWriter writer(gif_path);
  put_header(writer, options.width, options.height);
  Raster frame = a;
  for (int k = 0; k < options.frames; ++k) {
    const double c = std::cos(2.0 * M_PI * k / options.frames),
                 s = std::sin(2.0 * M_PI * k / options.frames);
    for (std::size_t p = 0; p < frame.unit.size(); ++p)
      frame.unit[p] = c * a.unit[p] - s * b.unit[p];
    put_frame(writer, frame_pixels(frame, re, 1.0), options.width, options.height,
              options.delay_centiseconds);
  }
  writer.close();
}

}  // namespace chladni::figures
