#pragma once
// printf-style formatting into a std::string, for the lines hvi prints (summaries, checks,
// reports). Lines longer than 1 KiB are cut.
#include <cstdio>
#include <string>

namespace hvi {

template <class... Values>
std::string format(const char* pattern, Values... values) {
  char line[1024];
  std::snprintf(line, sizeof line, pattern, values...);
  return line;
}

}  // namespace hvi
