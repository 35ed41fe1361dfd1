// Tests of the figure library: nodal lines are checked from the rendered pixels, the gallery's
// references resolve, the GIF is a looping GIF89a with the right frame count, output is
// deterministic and unwritable paths raise errors naming the path.
#include <cairo.h>
#include <gif_lib.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chladni/figures.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "harness.hpp"

namespace fs = std::filesystem;
namespace fig = chladni::figures;

namespace {

fs::path figure_scratch_dir(const std::string& name) {
  const fs::path dir = chladni::test::test_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Fixed-edge membrane mode (p, q) on the interior nodes of an (nx+1) x (ny+1) grid of cells.
fig::LatticeField figure_membrane(long long nx, long long ny, int p, int q) {
  fig::LatticeField f;
  f.nx = nx;
  f.ny = ny;
  f.values.resize(static_cast<std::size_t>(nx * ny));
  for (long long j = 1; j <= ny; ++j) {
    for (long long i = 1; i <= nx; ++i) {
      f.values[(j - 1) * nx + (i - 1)] =
          std::sin(p * M_PI * i / (nx + 1.0)) * std::sin(q * M_PI * j / (ny + 1.0));
    }
  }
  f.title = "membrane mode";
  return f;
}

// A PNG read back with Cairo, as luminance in [0, 1] and as 0xRRGGBB pixels.
struct Image {
  int width = 0, height = 0;
  std::vector<double> lum;
  std::vector<std::uint32_t> rgb;
  double at(int x, int y) const { return lum[static_cast<std::size_t>(y) * width + x]; }
  std::uint32_t rgb_at(int x, int y) const {
    return rgb[static_cast<std::size_t>(y) * width + x] & 0xffffff;
  }
};

Image load_png(const fs::path& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
  Image img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  img.lum.resize(static_cast<std::size_t>(img.width) * img.height);
  img.rgb.resize(img.lum.size());
  for (int y = 0; y < img.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    for (int x = 0; x < img.width; ++x) {
      const std::uint32_t p = row[x];
      const double r = (p >> 16 & 0xff) / 255.0, g = (p >> 8 & 0xff) / 255.0,
                   b = (p & 0xff) / 255.0;
      img.lum[static_cast<std::size_t>(y) * img.width + x] = 0.2126 * r + 0.7152 * g + 0.0722 * b;
      img.rgb[static_cast<std::size_t>(y) * img.width + x] = p;
    }
  }
  cairo_surface_destroy(s);
  return img;
}

// The plot area shrunk by a few pixels so that the frame and edge anti-aliasing are excluded.
struct Inner {
  int x0, x1, y0, y1;  // half-open pixel ranges
};
Inner inner(const fig::PlotArea& a, int inset = 3) {
  return {a.x + inset, a.x + a.width - inset, a.y + inset, a.y + a.height - inset};
}

double column_mean(const Image& img, const Inner& r, int x) {
  double sum = 0.0;
  for (int y = r.y0; y < r.y1; ++y) sum += img.at(x, y);
  return sum / (r.y1 - r.y0);
}
double row_mean(const Image& img, const Inner& r, int y) {
  double sum = 0.0;
  for (int x = r.x0; x < r.x1; ++x) sum += img.at(x, y);
  return sum / (r.x1 - r.x0);
}

int whitest_column(const Image& img, const Inner& r) {
  int best = r.x0;
  for (int x = r.x0; x < r.x1; ++x) {
    if (column_mean(img, r, x) > column_mean(img, r, best)) best = x;
  }
  return best;
}
int whitest_row(const Image& img, const Inner& r) {
  int best = r.y0;
  for (int y = r.y0; y < r.y1; ++y) {
    if (row_mean(img, r, y) > row_mean(img, r, best)) best = y;
  }
  return best;
}

// Pixel index c covers [c, c+1); its centre is c + 0.5.
double centre_offset(int pixel, double target) { return std::abs(pixel + 0.5 - target); }

// A colour as the 0xRRGGBB pixel the PNG writer stores for it.
std::uint32_t packed(fig::Rgb c) {
  auto byte = [](double v) { return static_cast<std::uint32_t>(std::lround(255.0 * v)); };
  return byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An n-by-n identity MAC matrix: modes matched one to one, nothing in between.
fig::HeatMap identity_map(long long n) {
  fig::HeatMap map{"MAC", "modes at point 2", "modes at point 1", n, n, {}, {}};
  map.values.assign(static_cast<std::size_t>(n * n), 0.0);
  for (long long k = 0; k < n; ++k) map.values[k * n + k] = 1.0;
  return map;
}

// Pixel centre of cell (r, c) as render_heat_map lays it out.
std::pair<int, int> cell_centre(const fig::PlotArea& a, const fig::HeatMap& map, long long r,
                                long long c) {
  return {static_cast<int>(a.x + (c + 0.5) * a.width / map.cols),
          static_cast<int>(a.y + (r + 0.5) * a.height / map.rows)};
}

int count_colour(const Image& img, std::uint32_t colour) {
  return static_cast<int>(std::count_if(img.rgb.begin(), img.rgb.end(),
                                        [&](std::uint32_t p) { return (p & 0xffffff) == colour; }));
}

}  // namespace

TEST_CASE("seed gray: nodal lines of the square (2,2) mode are white at the middle", "[figures]") {
  const auto dir = figure_scratch_dir("gray22");
  const fig::FigureOptions opt{640, 640};
  const auto field = figure_membrane(101, 101, 2, 2);
  fig::render_seed_gray(field, opt, (dir / "gray.png").string());
  const Image img = load_png(dir / "gray.png");
  REQUIRE(img.width == 640);
  REQUIRE(img.height == 640);

  const fig::PlotArea a = fig::field_plot_area(fig::FieldStyle::seed_gray, opt, 101, 101);
  REQUIRE(a.width == a.height);  // square lattice, square plot
  const Inner r = inner(a);
  const double mid_x = a.x + a.width / 2.0, mid_y = a.y + a.height / 2.0;
  CHECK(centre_offset(whitest_column(img, r), mid_x) <= 2.0);
  CHECK(centre_offset(whitest_row(img, r), mid_y) <= 2.0);
  CHECK(column_mean(img, r, static_cast<int>(mid_x)) > 0.95);

  // Antinodes at i = j = 25.5 and 76.5, i.e. 24.5 % and 75.5 % across the plot.
  for (double fx : {0.245, 0.755}) {
    for (double fy : {0.245, 0.755}) {
      const int x = static_cast<int>(a.x + fx * a.width), y = static_cast<int>(a.y + fy * a.height);
      CHECK(img.at(x, y) < 0.1);
    }
  }
}

TEST_CASE("sand: the bright lines of the (2,2) mode lie on the middle lines only", "[figures]") {
  const auto dir = figure_scratch_dir("sand22");
  const fig::FigureOptions opt{640, 640};
  fig::render_sand(figure_membrane(101, 101, 2, 2), opt, (dir / "sand.png").string());
  const Image img = load_png(dir / "sand.png");
  const fig::PlotArea a = fig::field_plot_area(fig::FieldStyle::sand, opt, 101, 101);
  const Inner r = inner(a);
  const double mid_x = a.x + a.width / 2.0, mid_y = a.y + a.height / 2.0;

  std::vector<int> per_column(img.width, 0), per_row(img.height, 0);
  int stray = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      if (img.at(x, y) < 0.5) continue;
      ++per_column[x];
      ++per_row[y];
      if (centre_offset(x, mid_x) > 5.0 && centre_offset(y, mid_y) > 5.0) ++stray;
    }
  }
  const auto best_col = std::max_element(per_column.begin(), per_column.end()) - per_column.begin();
  const auto best_row = std::max_element(per_row.begin(), per_row.end()) - per_row.begin();
  CHECK(centre_offset(static_cast<int>(best_col), mid_x) <= 2.0);
  CHECK(centre_offset(static_cast<int>(best_row), mid_y) <= 2.0);
  CHECK(per_column[best_col] > 0.9 * (r.y1 - r.y0));  // the line runs the full height
  CHECK(stray == 0);
  // The antinodes stay dark.
  CHECK(img.at(static_cast<int>(a.x + 0.245 * a.width), static_cast<int>(a.y + 0.245 * a.height)) <
        0.3);
}

TEST_CASE("rectangular (2,1) mode: one vertical nodal line, none horizontal", "[figures]") {
  const auto dir = figure_scratch_dir("rect21");
  const fig::FigureOptions opt{640, 480};
  const auto field = figure_membrane(60, 30, 2, 1);

  SECTION("seed gray") {
    fig::render_seed_gray(field, opt, (dir / "gray.png").string());
    const Image img = load_png(dir / "gray.png");
    const fig::PlotArea a = fig::field_plot_area(fig::FieldStyle::seed_gray, opt, 60, 30);
    CHECK(std::abs(static_cast<double>(a.width) / a.height - 59.0 / 29.0) < 0.02);
    const Inner r = inner(a);
    CHECK(centre_offset(whitest_column(img, r), a.x + a.width / 2.0) <= 2.0);
    // Every row across the middle is crossed by dark antinode regions: no horizontal line.
    for (int y = a.y + static_cast<int>(0.3 * a.height); y < a.y + 0.7 * a.height; ++y) {
      CHECK(row_mean(img, r, y) < 0.6);
    }
  }
  SECTION("sand") {
    fig::render_sand(field, opt, (dir / "sand.png").string());
    const Image img = load_png(dir / "sand.png");
    const fig::PlotArea a = fig::field_plot_area(fig::FieldStyle::sand, opt, 60, 30);
    const Inner r = inner(a);
    const double mid_x = a.x + a.width / 2.0;
    int on_line = 0, stray = 0;
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        if (img.at(x, y) < 0.5) continue;
        (centre_offset(x, mid_x) <= 5.0 ? on_line : stray)++;
      }
    }
    CHECK(stray == 0);
    CHECK(on_line >= r.y1 - r.y0);
  }
}

TEST_CASE("gallery: every src and href resolves relative to the HTML file", "[figures]") {
  const auto dir = figure_scratch_dir("gallery");
  fs::create_directories(dir / "img");
  const fig::FigureOptions small{64, 64};
  const auto field = figure_membrane(20, 20, 1, 2);
  fig::render_seed_gray(field, small, (dir / "img" / "mode1_gray.png").string());
  fig::render_sand(field, small, (dir / "img" / "mode1 sand&co.png").string());
  fig::render_surface(field, small, (dir / "mode2_surface.png").string());
  { std::ofstream(dir / "modes.csv") << "mode,lambda\n"; }

  fig::GalleryPage page;
  page.title = "<Membrane> & co";
  page.subtitle = "2 modes";
  page.links = {{"mode table (CSV)", "modes.csv"}};
  page.modes = {
      {1, 0.5, 0.1125, 1, 1, {{"gray", "img/mode1_gray.png"}, {"sand", "img/mode1 sand&co.png"}}},
      {2, 1.25, 0.178, 2, 2, {{"surface", "mode2_surface.png"}}}};
  const fs::path html = dir / "index.html";
  fig::write_gallery_html(page, html.string());

  const std::string text = slurp(html);
  CHECK(text.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(text.find("&lt;Membrane&gt; &amp; co") != std::string::npos);
  CHECK(text.find("<script") == std::string::npos);
  const std::regex ref(R"re((src|href)="([^"]*)")re");
  int count = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ref); it != std::sregex_iterator();
       ++it) {
    std::string target = (*it)[2].str();
    for (std::size_t p; (p = target.find("&amp;")) != std::string::npos;)
      target.replace(p, 5, 1, '&');
    INFO("reference: " << target);
    CHECK(fs::exists(dir / target));
    ++count;
  }
  CHECK(count == 7);  // 1 link + 3 images x (href + src)
}

TEST_CASE("animation: looping GIF89a with the requested frames", "[figures]") {
  const auto dir = figure_scratch_dir("gif");
  const fs::path path = dir / "mode.gif";
  fig::LatticeField field = figure_membrane(30, 20, 2, 1);
  field.marked = {{8, 10}};
  const fig::AnimationOptions opt{10, 7, 96, 64};
  fig::write_animation_gif(field, opt, path.string());

  const std::string bytes = slurp(path);
  REQUIRE(bytes.size() > 6);
  CHECK(bytes.substr(0, 6) == "GIF89a");
  const std::string loop = std::string("NETSCAPE2.0") + '\x03' + '\x01' + '\0' + '\0';
  CHECK(bytes.find(loop) != std::string::npos);  // loop count 0 = forever

  int err = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &err);
  REQUIRE(gif != nullptr);
  REQUIRE(DGifSlurp(gif) == GIF_OK);
  CHECK(gif->ImageCount == 10);
  CHECK(gif->SWidth == 96);
  CHECK(gif->SHeight == 64);
  REQUIRE(gif->SColorMap != nullptr);
  CHECK(gif->SColorMap->ColorCount == 256);
  GraphicsControlBlock gcb;
  REQUIRE(DGifSavedExtensionToGCB(gif, 3, &gcb) == GIF_OK);
  CHECK(gcb.DelayTime == 7);

  // Frame 0 is sin(0) = 0: the plate is white; a quarter period later it is coloured.
  auto colour_at = [&](int frame, int x, int y) {
    const SavedImage& im = gif->SavedImages[frame];
    return gif->SColorMap->Colors[im.RasterBits[y * im.ImageDesc.Width + x]];
  };
  const GifColorType still = colour_at(0, 30, 32), moving = colour_at(3, 30, 32);
  CHECK((still.Red == 255 && still.Green == 255 && still.Blue == 255));
  CHECK(!(moving.Red == 255 && moving.Green == 255 && moving.Blue == 255));
  DGifCloseFile(gif, &err);
}

TEST_CASE("rendering is deterministic", "[figures]") {
  const auto dir = figure_scratch_dir("determinism");
  fig::LatticeField field = figure_membrane(41, 31, 3, 2);
  field.title = "mode 3 · f = 0.0213 Hz · cluster 2 (×2)";
  field.marked = {{5, 5}, {20, 16}};
  fig::LineFigure line{"beam", "x", "w", {{"mode 1", {0, 1, 2, 3}, {0, 1, 0.5, 0}}}, {1.5}};
  fig::RingField ring{{1, 0, -1, 0, 1, 0.5, -0.5, 0}, {1, 5}, "ring"};
  fig::GalleryPage page{"t", "s", {{1, 2.0, 3.0, 1, 1, {{"a", "a.png"}}}}, {}};
  const fig::FigureOptions opt{320, 280};
  for (int k = 0; k < 2; ++k) {
    const std::string n = std::to_string(k);
    fig::render_seed_gray(field, opt, (dir / ("gray" + n + ".png")).string());
    fig::render_sand(field, opt, (dir / ("sand" + n + ".png")).string());
    fig::render_surface(field, opt, (dir / ("surface" + n + ".png")).string());
    fig::render_line_plot(line, opt, (dir / ("line" + n + ".png")).string());
    fig::render_ring(ring, opt, (dir / ("ring" + n + ".png")).string());
    fig::write_animation_gif(field, {6, 5, 80, 60}, (dir / ("anim" + n + ".gif")).string());
    fig::write_gallery_html(page, (dir / ("index" + n + ".html")).string());
  }
  for (const char* name : {"gray", "sand", "surface", "line", "ring"}) {
    INFO(name);
    const std::string a = slurp(dir / (std::string(name) + "0.png"));
    CHECK(!a.empty());
    CHECK(a == slurp(dir / (std::string(name) + "1.png")));
  }
  CHECK(slurp(dir / "anim0.gif") == slurp(dir / "anim1.gif"));
  CHECK(slurp(dir / "index0.html") == slurp(dir / "index1.html"));
}

TEST_CASE("unwritable paths throw with the path in the message", "[figures]") {
  const std::string base = "/nonexistent_chladni_dir/sub/";
  const auto field = figure_membrane(10, 10, 1, 1);
  const fig::FigureOptions opt{64, 64};
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(fig::render_seed_gray(field, opt, base + "g.png"), Contains(base + "g.png"));
  CHECK_THROWS_WITH(fig::render_sand(field, opt, base + "s.png"), Contains(base + "s.png"));
  CHECK_THROWS_WITH(fig::render_surface(field, opt, base + "u.png"), Contains(base + "u.png"));
  CHECK_THROWS_WITH(fig::render_line_plot({}, opt, base + "l.png"), Contains(base + "l.png"));
  CHECK_THROWS_WITH(fig::render_ring({{1, -1}, {}, ""}, opt, base + "r.png"),
                    Contains(base + "r.png"));
  CHECK_THROWS_WITH(fig::write_animation_gif(field, {}, base + "a.gif"), Contains(base + "a.gif"));
  CHECK_THROWS_WITH(fig::write_gallery_html({}, base + "i.html"), Contains(base + "i.html"));
  CHECK_THROWS_AS(fig::render_seed_gray(field, opt, base + "g.png"), std::runtime_error);
}

TEST_CASE("malformed input is rejected", "[figures]") {
  fig::LatticeField bad;
  bad.nx = 3;
  bad.ny = 3;
  bad.values = {1, 2, 3};
  CHECK_THROWS_AS(fig::render_seed_gray(bad, {}, "/tmp/never.png"), std::invalid_argument);
  CHECK_THROWS_AS(fig::render_seed_gray(figure_membrane(4, 4, 1, 1), {0, 10}, "/tmp/never.png"),
                  std::invalid_argument);
  CHECK_THROWS_AS(fig::render_ring({}, {}, "/tmp/never.png"), std::invalid_argument);
}

TEST_CASE("colour maps hit their anchors", "[figures]") {
  const fig::Rgb white = fig::diverging(0.5);
  CHECK(white.r == Approx(1.0));
  CHECK(white.g == Approx(1.0));
  CHECK(white.b == Approx(1.0));
  CHECK(fig::diverging(0.0).b > fig::diverging(0.0).r);  // negative is blue
  CHECK(fig::diverging(1.0).r > fig::diverging(1.0).b);  // positive is red
  CHECK(fig::viridis(0.0).r == Approx(68 / 255.0));
  CHECK(fig::viridis(1.0).g == Approx(231 / 255.0));
  CHECK(fig::gray_reversed(0.0).r == Approx(1.0));
  CHECK(fig::gray_reversed(1.0).r == Approx(0.0));
  CHECK(fig::viridis(std::nan("")).r == Approx(68 / 255.0));
}

TEST_CASE("degenerate fields still render", "[figures]") {
  const auto dir = figure_scratch_dir("degenerate");
  const fig::FigureOptions opt{200, 160};
  fig::LatticeField one{1, 1, {0.0}, {{1, 1}}, "single node"};
  fig::LatticeField strip{5, 1, {1, -1, 1, -1, 1}, {{9, 9}}, "strip"};  // marker out of range
  fig::LatticeField nan_field = figure_membrane(8, 8, 1, 1);
  nan_field.values[10] = std::nan("");
  for (const auto* f : {&one, &strip, &nan_field}) {
    INFO(f->title);
    CHECK_NOTHROW(fig::render_seed_gray(*f, opt, (dir / "g.png").string()));
    CHECK_NOTHROW(fig::render_sand(*f, opt, (dir / "s.png").string()));
    CHECK_NOTHROW(fig::render_surface(*f, opt, (dir / "u.png").string()));
    CHECK_NOTHROW(fig::write_animation_gif(*f, {4, 5, 40, 40}, (dir / "a.gif").string()));
  }
  CHECK_NOTHROW(fig::render_line_plot({}, opt, (dir / "l.png").string()));
  CHECK_NOTHROW(fig::render_ring({{0.0}, {1}, "one"}, opt, (dir / "r.png").string()));
}

TEST_CASE("line plot: log x axis leaves out x <= 0 and markers show single points", "[figures]") {
  const auto dir = figure_scratch_dir("logx");
  const fig::FigureOptions opt{320, 280};
  fig::LineFigure with_gaps{"sweep", "h", "f", {{"mode 1", {-1, 0, 0.1, 1, 10}, {5, 6, 1, 2, 3}}}};
  with_gaps.log_x = true;
  fig::LineFigure positive = with_gaps;
  positive.series[0] = {"mode 1", {0.1, 1, 10}, {1, 2, 3}};
  fig::render_line_plot(with_gaps, opt, (dir / "gaps.png").string());
  fig::render_line_plot(positive, opt, (dir / "positive.png").string());
  // Left out means not drawn and not counted in the axis ranges: the same image.
  CHECK(slurp(dir / "gaps.png") == slurp(dir / "positive.png"));

  fig::LineFigure all_gaps = with_gaps;
  all_gaps.series[0].x = {0, -2};
  all_gaps.labels = {{0, 1, "at zero"}};
  all_gaps.marked_x = {0};
  CHECK_NOTHROW(fig::render_line_plot(all_gaps, opt, (dir / "empty.png").string()));

  // A one-point series has no line; only its marker shows the series colour (tableau blue).
  fig::LineFigure single{"one point", "h", "f", {{"", {2}, {40}}}};
  single.log_x = true;
  fig::render_line_plot(single, opt, (dir / "bare.png").string());
  single.markers = true;
  fig::render_line_plot(single, opt, (dir / "dot.png").string());
  fig::render_line_plot(single, opt, (dir / "dot_again.png").string());
  const std::uint32_t blue = packed({0.122, 0.467, 0.706});
  CHECK(count_colour(load_png(dir / "bare.png"), blue) == 0);
  CHECK(count_colour(load_png(dir / "dot.png"), blue) > 10);
  CHECK(slurp(dir / "dot.png") == slurp(dir / "dot_again.png"));
}

TEST_CASE("heat map: identity MAC matrix is yellow on the diagonal, purple off it", "[figures]") {
  const auto dir = figure_scratch_dir("heat_identity");
  const fig::FigureOptions opt{400, 360};
  fig::HeatMap map = identity_map(4);
  map.marked = {{1, 1}, {9, 9}};  // the second is out of range and skipped
  fig::render_heat_map(map, opt, (dir / "mac.png").string());
  const Image img = load_png(dir / "mac.png");
  REQUIRE(img.width == 400);
  REQUIRE(img.height == 360);

  const fig::PlotArea a = fig::heat_map_plot_area(opt, 4, 4);
  REQUIRE(a.width > 0);
  // A square matrix in a nearly square space gets nearly square cells.
  CHECK(std::abs(static_cast<double>(a.width) / a.height - 1.0) < 0.05);
  const auto [x00, y00] = cell_centre(a, map, 0, 0);
  const auto [x01, y01] = cell_centre(a, map, 0, 1);
  CHECK(img.rgb_at(x00, y00) == packed(fig::viridis(1.0)));
  CHECK(img.rgb_at(x01, y01) == packed(fig::viridis(0.0)));
  // Row 0 is at the top: the bottom-left cell (3, 0) is off the diagonal.
  const auto [x30, y30] = cell_centre(a, map, 3, 0);
  CHECK(img.rgb_at(x30, y30) == packed(fig::viridis(0.0)));

  // The marked cell keeps its colour in the middle and has a red outline inside its edges.
  const auto [x11, y11] = cell_centre(a, map, 1, 1);
  CHECK(img.rgb_at(x11, y11) == packed(fig::viridis(1.0)));
  const int left_edge = a.x + a.width / 4;
  int red = 0;
  for (int x = left_edge; x < x11; ++x) {
    const std::uint32_t p = img.rgb_at(x, y11);
    if ((p >> 16 & 0xff) > 180 && (p >> 8 & 0xff) < 120 && (p & 0xff) < 120) ++red;
  }
  CHECK(red >= 1);
}

TEST_CASE("heat map: deterministic, rejects malformed input, names unwritable paths", "[figures]") {
  const auto dir = figure_scratch_dir("heat_misc");
  fig::HeatMap map = identity_map(30);  // more than 25 modes: thinned tick labels
  map.values[31] = 0.5;
  map.values[2] = std::nan("");
  map.marked = {{0, 0}, {1, 1}};
  const fig::FigureOptions opt{320, 280};
  fig::render_heat_map(map, opt, (dir / "a.png").string());
  fig::render_heat_map(map, opt, (dir / "b.png").string());
  CHECK(!slurp(dir / "a.png").empty());
  CHECK(slurp(dir / "a.png") == slurp(dir / "b.png"));
  CHECK_NOTHROW(fig::render_heat_map(identity_map(1), {64, 64}, (dir / "one.png").string()));
  fig::HeatMap strip{"strip", "", "", 2, 40, std::vector<double>(80, 0.3), {}};
  CHECK_NOTHROW(fig::render_heat_map(strip, {200, 160}, (dir / "strip.png").string()));

  fig::HeatMap short_values = identity_map(3);
  short_values.values.pop_back();
  fig::HeatMap no_rows{"", "", "", 0, 3, {}, {}};
  fig::HeatMap negative{"", "", "", -1, -1, {1.0}, {}};
  CHECK_THROWS_AS(fig::render_heat_map(short_values, opt, "/tmp/never.png"), std::invalid_argument);
  CHECK_THROWS_AS(fig::render_heat_map(no_rows, opt, "/tmp/never.png"), std::invalid_argument);
  CHECK_THROWS_AS(fig::render_heat_map(negative, opt, "/tmp/never.png"), std::invalid_argument);

  const std::string path = "/nonexistent_chladni_dir/sub/h.png";
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(fig::render_heat_map(map, opt, path), Contains(path));
  CHECK_THROWS_AS(fig::render_heat_map(map, opt, path), std::runtime_error);
}
