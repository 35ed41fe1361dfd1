// PNG encoding with libpng. Cairo's own writer always uses zlib's default (slow) compression and
// keeps the alpha channel; figures are opaque, so RGB at a fast level is 4-5x quicker and the
// files stay of similar size.
#include <fmt/format.h>
#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "figure_internal.hpp"

namespace chladni::figures::detail {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

[[noreturn]] void png_fail(const std::string& path, const std::string& why) {
  throw std::runtime_error(fmt::format("chladni::figures: cannot write PNG '{}': {}", path, why));
}

// Cairo's ARGB32 is premultiplied, native-endian 32-bit; the figures are opaque, so the colour
// channels can be taken as they are.
std::vector<png_byte> rgb_row(const unsigned char* row, int width) {
  std::vector<png_byte> out(static_cast<std::size_t>(width) * 3);
  const auto* px = reinterpret_cast<const std::uint32_t*>(row);
  for (int x = 0; x < width; ++x) {
    out[3 * x + 0] = static_cast<png_byte>((px[x] >> 16) & 0xff);
    out[3 * x + 1] = static_cast<png_byte>((px[x] >> 8) & 0xff);
    out[3 * x + 2] = static_cast<png_byte>(px[x] & 0xff);
  }
  return out;
}

}  // namespace

void write_surface_png(cairo_surface_t* surface, const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& text) {
  cairo_surface_flush(surface);
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) png_fail(path, "cannot open the file");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    png_fail(path, "out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    png_fail(path, "libpng error");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // Provenance as uncompressed tEXt chunks (`identify -verbose`, PIL's Image.text read them).
  std::vector<png_text> chunks(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    chunks[k].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[k].key = const_cast<char*>(text[k].first.c_str());
    chunks[k].text = const_cast<char*>(text[k].second.c_str());
    chunks[k].text_length = text[k].second.size();
  }
  if (!chunks.empty()) png_set_text(png, info, chunks.data(), static_cast<int>(chunks.size()));
  png_set_compression_level(png, 3);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    std::vector<png_byte> row = rgb_row(data + static_cast<std::ptrdiff_t>(y) * stride, width);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) png_fail(path, "write error");
}

}  // namespace chladni::figures::detail
