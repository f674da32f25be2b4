// 16-bit greyscale PNG encoding (io/png.hpp): the signature, the IHDR fields, each chunk's CRC and
// the samples back from the inflated IDAT stream.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hvi/io/png.hpp"

namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

TEST(Png16, ChunksAndSamplesRoundTrip) {
  const int w = 3, h = 2;
  const std::vector<std::uint16_t> samples = {0, 1, 65535, 258, 4096, 32768};
  const std::string png = hvi::io::encode_png16(w, h, samples);
  ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::size_t at = 8;
  std::string idat;
  std::vector<std::string> types;
  while (at < png.size()) {
    const std::uint32_t length = be32(png, at);
    const std::string type = png.substr(at + 4, 4), data = png.substr(at + 8, length);
    const std::string body = type + data;
    EXPECT_EQ(be32(png, at + 8 + length), crc32(0L, reinterpret_cast<const Bytef*>(body.data()), body.size())) << type;
    types.push_back(type);
    if (type == "IHDR") {
      EXPECT_EQ(be32(data, 0), 3u);
      EXPECT_EQ(be32(data, 4), 2u);
      EXPECT_EQ(data[8], 16) << "bit depth";
      EXPECT_EQ(data[9], 0) << "greyscale";
    }
    if (type == "IDAT") idat += data;
    at += 12 + length;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  std::string raw(h * (1 + 2 * w), '\0');
  uLongf size = raw.size();
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()),
            Z_OK);
  ASSERT_EQ(size, raw.size());
  for (int y = 0; y < h; ++y) {
    EXPECT_EQ(raw[y * (1 + 2 * w)], 0) << "filter type 0";
    for (int x = 0; x < w; ++x) {
      const std::size_t p = y * (1 + 2 * w) + 1 + 2 * x;
      const int value = (static_cast<unsigned char>(raw[p]) << 8) | static_cast<unsigned char>(raw[p + 1]);
      EXPECT_EQ(value, samples[y * w + x]) << "big-endian sample " << x << "," << y;
    }
  }
  EXPECT_THROW(hvi::io::encode_png16(2, 2, samples), std::invalid_argument);
}

}  // namespace
