#include "chladni/npy_matrix.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <regex>
#include <stdexcept>

namespace chladni {
namespace {

const char kMagic[] = "\x93NUMPY";

std::runtime_error bad(const std::string& path, const std::string& what) {
  return std::runtime_error(fmt::format("'{}': {}", path, what));
}

}  // namespace

void write_npy(const Eigen::MatrixXd& matrix, const std::string& path) {
  std::string header = fmt::format("{{'descr': '<f8', 'fortran_order': True, 'shape': ({}, {}), }}",
                                   matrix.rows(), matrix.cols());
  // The magic, version, length and header together are a multiple of 64 bytes, ending in '\n'.
  const std::size_t unpadded = 6 + 2 + 2 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::ofstream out(path, std::ios::binary);
  const auto length = static_cast<std::uint16_t>(header.size());
  out.write(kMagic, 6);
  out.put(1), out.put(0);
  out.put(static_cast<char>(length & 0xff)), out.put(static_cast<char>(length >> 8));
  out << header;
  out.write(reinterpret_cast<const char*>(matrix.data()),
            static_cast<std::streamsize>(sizeof(double) * matrix.size()));
  out.close();
  if (!out) throw bad(path, "cannot be written");
}

Eigen::MatrixXd read_npy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad(path, "cannot be read");
  char magic[8] = {};
  in.read(magic, 8);
  if (!in || std::string(magic, 6) != std::string(kMagic, 6) || magic[6] != 1)
    throw bad(path, "not a version-1 .npy file");
  const int lo = in.get(), hi = in.get();
  if (!in) throw bad(path, "is shorter than its header says (an interrupted write?)");
  std::string header(static_cast<std::size_t>(lo | (hi << 8)), '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  std::smatch m;
  static const std::regex shape(R"('shape': \((\d+), (\d+)\))");
  if (!in || header.find("'<f8'") == std::string::npos || !std::regex_search(header, m, shape))
    throw bad(path, "not a 2-D float64 .npy file");
  const bool fortran = header.find("'fortran_order': True") != std::string::npos;
  const long long rows = std::stoll(m[1]), cols = std::stoll(m[2]);
  Eigen::MatrixXd matrix(fortran ? rows : cols, fortran ? cols : rows);
  in.read(reinterpret_cast<char*>(matrix.data()),
          static_cast<std::streamsize>(sizeof(double) * matrix.size()));
  if (!in) throw bad(path, "is shorter than its header says (an interrupted write?)");
  if (!fortran) matrix.transposeInPlace();
  return matrix;
}

}  // namespace chladni
