# Headless figure rendering (Cairo PNGs, giflib GIFs, static HTML gallery).
find_package(GIF REQUIRED)

add_library(chladni_figures STATIC
  canvas.cpp
  png_writer.cpp
  colormap.cpp
  lattice_field.cpp
  field_figures.cpp
  surface_figure.cpp
  line_figures.cpp
  ring_figure.cpp
  heat_map.cpp
  animation_gif.cpp
  gallery_html.cpp)
add_library(chladni::figures ALIAS chladni_figures)
target_include_directories(chladni_figures PUBLIC ${CMAKE_SOURCE_DIR}/framework/include)
target_compile_features(chladni_figures PUBLIC cxx_std_20)
# Public because callers and tests read the PNG/GIF output back with the same libraries.
target_link_libraries(chladni_figures PUBLIC PkgConfig::CAIRO PkgConfig::PNG GIF::GIF fmt::fmt m)
