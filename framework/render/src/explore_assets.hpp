#pragma once
// The page templates under framework/render/assets, embedded at build time (explore_assets.cpp.in).
#include <string>

namespace chladni::explore_assets {

const std::string& explore_html();
const std::string& explore_js();
const std::string& sweep_slider_js();

}  // namespace chladni::explore_assets
