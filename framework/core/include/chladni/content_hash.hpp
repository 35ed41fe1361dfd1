#pragma once
// A short, stable fingerprint of some bytes: what summary.json records of a scenario file and
// what a sweep's resume key is made of.
#include <string>
#include <string_view>

namespace chladni {

/// FNV-1a 64 of the bytes, as 16 hex digits.
std::string fnv1a_hex(std::string_view bytes);

}  // namespace chladni
