#pragma once
// The error of a plugin that cannot be loaded.
#include <stdexcept>
#include <string>

namespace chladni {

/// Thrown when a plugin file cannot be loaded or registered; the message names the file
/// ("plugin 'build/libx.so' has no entry point ...").
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace chladni
