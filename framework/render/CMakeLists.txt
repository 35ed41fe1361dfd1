# Headless figures: Cairo PNGs, giflib GIFs, the static HTML gallery, and the figures of a run.
find_package(GIF REQUIRED)

add_library(chladni_render STATIC
  src/canvas.cpp
  src/png_writer.cpp
  src/colormap.cpp
  src/lattice_field.cpp
  src/field_figures.cpp
  src/surface_figure.cpp
  src/line_figures.cpp
  src/ring_figure.cpp
  src/heat_map.cpp
  src/animation_gif.cpp
  src/gallery_html.cpp
  src/figure_outputs.cpp)
add_library(chladni::render ALIAS chladni_render)
target_include_directories(chladni_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(chladni_render PUBLIC chladni::output
  PRIVATE PkgConfig::CAIRO PkgConfig::PNG GIF::GIF m)
