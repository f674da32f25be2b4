// Keyword file structure (hvi/convert/keyword_file.hpp).
#include "hvi/convert/keyword_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hvi::convert {

namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

std::string trimmed(const std::string& s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::string read_text(const std::string& path, const SourceLocation& from) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(from, "", "cannot read the keyword file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class Reader {
 public:
  void read(const std::string& text, const std::string& file) {
    if (std::find(open_.begin(), open_.end(), file) != open_.end())
      throw InputError(include_at_, "*INCLUDE", "'" + file + "' includes itself (through " + open_.back() + ")");
    open_.push_back(file);
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    bool include_next = false;
    SourceLocation include_where;
    while (std::getline(lines, line)) {
      ++number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const SourceLocation where{file, number, 0};
      if (line.empty() || line[0] == '$') continue;
      if (line[0] == '*') {
        if (include_next) throw InputError(include_where, "*INCLUDE", "names no file");
        const std::string name = keyword_name(line, where);
        if (name == "*END") break;
        if (name == "*INCLUDE") {
          include_next = true;
          include_where = where;
          continue;
        }
        keywords_.push_back({name, where, {}});
        continue;
      }
      if (include_next) {
        include_next = false;
        include(trimmed(line), file, where);
        continue;
      }
      if (keywords_.empty() || keywords_.back().where.file != file || keyword_closed_)
        throw InputError(where, "", "a data card before the first keyword");
      keywords_.back().cards.push_back({line, where});
    }
    if (include_next) throw InputError(include_where, "*INCLUDE", "names no file");
    open_.pop_back();
    // Cards after an included file belong to no keyword until the next keyword line.
    keyword_closed_ = !open_.empty();
  }

  std::vector<Keyword> keywords() && { return std::move(keywords_); }

 private:
  std::string keyword_name(const std::string& line, const SourceLocation& where) {
    keyword_closed_ = false;
    std::istringstream words(upper(line));
    std::string name, next;
    words >> name >> next;
    if (name.back() == '+' || name.back() == '%' || next == "+" || next == "%")
      throw InputError(where, name, "the long (20-column) format is not supported: write the file in the standard format");
    if (name == "*KEYWORD") {
      const std::string all = upper(line);
      if (all.find("LONG=Y") != std::string::npos || all.find("LONG=S") != std::string::npos)
        throw InputError(where, name, "the long (20-column) format is not supported: write the file in the standard format");
      if (all.find("I10=Y") != std::string::npos)
        throw InputError(where, name, "the I10 format is not supported: write the file in the standard format");
    }
    if (name.rfind("*INCLUDE", 0) == 0 && name != "*INCLUDE")
      throw InputError(where, name, "is not supported: only *INCLUDE with a file name");
    return name;
  }

  void include(const std::string& name, const std::string& from_file, const SourceLocation& where) {
    if (name.empty()) throw InputError(where, "*INCLUDE", "names no file");
    std::filesystem::path path(name);
    if (path.is_relative()) path = std::filesystem::path(from_file).parent_path() / path;
    include_at_ = where;
    read(read_text(path.string(), where), path.string());
  }

  std::vector<Keyword> keywords_;
  std::vector<std::string> open_;  // the include chain, outermost first
  SourceLocation include_at_;
  bool keyword_closed_ = false;
};

}  // namespace

std::vector<Keyword> parse_keyword_text(const std::string& text, const std::string& file) {
  Reader reader;
  reader.read(text, file);
  return std::move(reader).keywords();
}

std::vector<Keyword> read_keyword_file(const std::string& path) {
  return parse_keyword_text(read_text(path, {"command line", 0, 0}), path);
}

}  // namespace hvi::convert
