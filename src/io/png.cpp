// 16-bit greyscale PNG (io/png.hpp). zlib gives the deflate stream and the chunks' CRC-32.
#include "hvi/io/png.hpp"

#include <zlib.h>

#include <fstream>
#include <stdexcept>

namespace hvi::io {

namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

// length, type, data, CRC over type and data.
void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), body.size())));
}

}  // namespace

std::string encode_png16(int width, int height, const std::vector<std::uint16_t>& samples) {
  if (width <= 0 || height <= 0 || samples.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("encode_png16: the samples do not fill a width x height image");
  std::string header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(height));
  header += std::string{16, 0, 0, 0, 0};  // bit depth 16, greyscale, deflate, filter 0, no interlace
  // Each row: filter type 0, then its samples big-endian.
  std::string raw;
  raw.reserve(static_cast<std::size_t>(height) * (1 + 2 * width));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);
    for (int x = 0; x < width; ++x) {
      const std::uint16_t v = samples[static_cast<std::size_t>(y) * width + x];
      raw.push_back(static_cast<char>(v >> 8));
      raw.push_back(static_cast<char>(v & 0xff));
    }
  }
  uLongf size = compressBound(raw.size());
  std::string deflated(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(deflated.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), raw.size(),
                6) != Z_OK)
    throw std::runtime_error("encode_png16: zlib failed");
  deflated.resize(size);
  std::string png("\x89PNG\r\n\x1a\n", 8);
  chunk(png, "IHDR", header);
  chunk(png, "IDAT", deflated);
  chunk(png, "IEND", "");
  return png;
}

std::string write_png16(const std::string& path, int width, int height, const std::vector<std::uint16_t>& samples) {
  const std::string bytes = encode_png16(width, height, samples);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  return out ? "" : "cannot write " + path;
}

}  // namespace hvi::io
