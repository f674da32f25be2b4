#pragma once
// 16-bit greyscale PNG files (the radiographs of hvi radiograph): IHDR, one zlib-compressed IDAT of
// unfiltered rows, IEND (PNG specification, ISO/IEC 15948). Samples are row by row from the top.
#include <cstdint>
#include <string>
#include <vector>

namespace hvi::io {

// The file's bytes for a width x height image of `samples` (row-major, top row first).
std::string encode_png16(int width, int height, const std::vector<std::uint16_t>& samples);

// Writes them to `path`; returns "" or the reason it could not (a message naming the file).
std::string write_png16(const std::string& path, int width, int height, const std::vector<std::uint16_t>& samples);

}  // namespace hvi::io
