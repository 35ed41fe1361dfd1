#include "chladni/scenario_name.hpp"

#include <fmt/format.h>

#include <string_view>

namespace chladni {
namespace {

constexpr std::size_t kMaxFolderBytes = 200;

bool control(unsigned char c) { return c < 0x20 || c == 0x7f; }

// Letters, digits and a few punctuation marks that need no quoting in a shell; bytes of UTF-8
// sequences (a name in any script) are kept.
bool kept(unsigned char c) {
  if (c >= 0x80) return true;
  if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) return true;
  return std::string_view("-_.+=,@").find(static_cast<char>(c)) != std::string_view::npos;
}

std::size_t characters(std::string_view s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;  // count lead bytes, not continuations
  return n;
}

// Cuts at most `limit` bytes without splitting a UTF-8 sequence.
std::string cut(std::string s, std::size_t limit) {
  if (s.size() <= limit) return s;
  std::size_t end = limit;
  while (end > 0 && (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80) --end;
  s.resize(end);
  return s;
}

// Removes what would make the component special: `..` anywhere (one '_' instead), runs of '_',
// and dots or underscores at either end (a hidden folder, or `.` itself). Built anew rather than
// edited in place, which GCC 12's -Wrestrict misreads.
std::string trim_special(const std::string& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    char c = s[k];
    if (c == '.' && k + 1 < s.size() && s[k + 1] == '.') c = '_', ++k;
    if (c == '_' && !out.empty() && out.back() == '_') continue;
    out.push_back(c);
  }
  const auto special = [](char c) { return c == '.' || c == '_'; };
  std::size_t begin = 0, end = out.size();
  while (begin < end && special(out[begin])) ++begin;
  while (end > begin && special(out[end - 1])) --end;
  return out.substr(begin, end - begin);
}

}  // namespace

std::optional<std::string> name_problem(std::string_view name) {
  if (name.find_first_not_of(" \t") == std::string_view::npos)
    return std::string(
        "is empty; a name labels the results and names their folder (out/NAME): leave the key "
        "out to use the file's name");
  for (unsigned char c : name)
    if (control(c))
      return fmt::format("holds a control character (byte 0x{:02x}); a name is a printable label",
                         c);
  if (characters(name) > kMaxNameLength)
    return fmt::format(
        "is {} characters long; a name is a label of at most {} (--out chooses "
        "the folder)",
        characters(name), kMaxNameLength);
  if (folder_for_name(name).empty())
    return fmt::format("'{}' has no letter or digit to name a folder", name);
  return std::nullopt;
}

std::string folder_for_name(std::string_view name) {
  std::string out;
  for (unsigned char c : name) out += kept(c) ? static_cast<char>(c) : '_';
  return cut(trim_special(out), kMaxFolderBytes);
}

}  // namespace chladni
