#include "toml_unicode.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace hvi::deck::detail {

namespace {

bool is_continuation(unsigned char byte) { return (byte & 0xC0) == 0x80; }

// The length of the well-formed UTF-8 sequence at text[i] (RFC 3629 table 3-7: the second byte's
// range excludes overlong forms, surrogates and code points past U+10FFFF), or 0.
std::size_t sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u; };
  const unsigned lead = byte(0);
  if (lead < 0x80) return 1;
  unsigned lo = 0x80, hi = 0xBF;
  std::size_t length = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) lo = 0xA0;
    if (lead == 0xED) hi = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) lo = 0x90;
    if (lead == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (byte(1) < lo || byte(1) > hi) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (!is_continuation(static_cast<unsigned char>(byte(k)))) return 0;
  return length;
}

char32_t decode(const char* bytes, std::size_t length) {
  const auto b = [&](std::size_t k) { return static_cast<char32_t>(static_cast<unsigned char>(bytes[k])); };
  switch (length) {
    case 1:
      return b(0);
    case 2:
      return (b(0) & 0x1F) << 6 | (b(1) & 0x3F);
    case 3:
      return (b(0) & 0x0F) << 12 | (b(1) & 0x3F) << 6 | (b(2) & 0x3F);
    default:
      return (b(0) & 0x07) << 18 | (b(1) & 0x3F) << 12 | (b(2) & 0x3F) << 6 | (b(3) & 0x3F);
  }
}

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

constexpr char32_t plane16 = 0x100000;

// Calls visit(i, length) for each code point (a byte that starts no valid sequence counts as one)
// until it returns true, and returns where that was, or line 0.
template <typename Visit>
TextPosition find_code_point(const std::string& text, Visit visit) {
  int line = 1, column = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = std::max<std::size_t>(sequence_length(text, i), 1);
    ++column;
    if (visit(i, length)) return {line, column, text.substr(i, length)};
    if (text[i] == '\n') {
      ++line;
      column = 0;
    }
    i += length;
  }
  return {};
}

}  // namespace

TextPosition first_invalid_utf8(const std::string& text) {
  return find_code_point(text, [&](std::size_t i, std::size_t) { return sequence_length(text, i) == 0; });
}

TextPosition first_plane16(const std::string& text) {
  return find_code_point(text, [&](std::size_t i, std::size_t length) {
    return length == 4 && decode(&text[i], length) >= plane16;
  });
}

TextPosition first_bare_non_ascii(const std::string& text) {
  enum class State { Bare, Comment, Basic, Literal, MultiBasic, MultiLiteral } state = State::Bare;
  int line = 1, column = 0;
  const auto at = [&](std::size_t i, const char* token) { return text.compare(i, std::strlen(token), token) == 0; };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (!is_continuation(byte)) ++column;  // a code point starts here
    if (byte == '\n') {
      ++line;
      column = 0;
      if (state == State::Comment || state == State::Basic || state == State::Literal) state = State::Bare;
      continue;
    }
    // Opening and closing triple quotes move three bytes on.
    const auto skip_triple = [&](State next) {
      state = next;
      i += 2;
      column += 2;
    };
    switch (state) {
      case State::Bare:
        if (byte >= 0x80) {
          std::size_t end = i + 1;
          while (end < text.size() && is_continuation(static_cast<unsigned char>(text[end]))) ++end;
          return {line, column, text.substr(i, end - i)};
        }
        if (byte == '#') {
          state = State::Comment;
        } else if (at(i, "\"\"\"")) {
          skip_triple(State::MultiBasic);
        } else if (at(i, "'''")) {
          skip_triple(State::MultiLiteral);
        } else if (byte == '"') {
          state = State::Basic;
        } else if (byte == '\'') {
          state = State::Literal;
        }
        break;
      case State::Comment:
        break;
      case State::Basic:
      case State::MultiBasic:
        if (byte == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
          ++i;  // the escaped character cannot end the string
          if (!is_continuation(static_cast<unsigned char>(text[i]))) ++column;
        } else if (state == State::Basic && byte == '"') {
          state = State::Bare;
        } else if (state == State::MultiBasic && at(i, "\"\"\"")) {
          skip_triple(State::Bare);
        }
        break;
      case State::Literal:
        if (byte == '\'') state = State::Bare;
        break;
      case State::MultiLiteral:
        if (at(i, "'''")) skip_triple(State::Bare);
        break;
    }
  }
  return {};
}

std::string shift_to_plane16(const std::string& text) {
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = sequence_length(text, i);
    const char32_t c = decode(&text[i], length);
    if (c >= 0x80 && c < 0x10000)
      append_utf8(out, plane16 + c);
    else
      out.append(text, i, length);
    i += length;
  }
  return out;
}

std::string shift_from_plane16(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = std::max<std::size_t>(sequence_length(text, i), 1);
    const char32_t c = length == 4 ? decode(&text[i], length) : 0;
    if (c >= plane16)
      append_utf8(out, c - plane16);
    else
      out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

namespace {

bool has_plane16(std::string_view text) {
  // Plane 16 in UTF-8 is F4 80-8F ...; a string without the byte F4 has none.
  return text.find('\xF4') != std::string_view::npos;
}

void shift_node_from_plane16(toml::node& node) {
  if (auto* table = node.as_table()) {
    shift_from_plane16(*table);
  } else if (auto* array = node.as_array()) {
    for (toml::node& element : *array) shift_node_from_plane16(element);
  } else if (auto* string = node.as_string()) {
    if (has_plane16(string->get())) string->get() = shift_from_plane16(string->get());
  }
}

}  // namespace

void shift_from_plane16(toml::table& table) {
  std::vector<std::string> shifted_keys;
  for (auto&& [key, value] : table) {
    shift_node_from_plane16(value);
    if (has_plane16(key.str())) shifted_keys.emplace_back(key.str());
  }
  // A key cannot be renamed in place: the value moves to the restored key (the shift is one to one,
  // so that key is free), keeping its source position, and the old entry goes.
  for (const std::string& old_key : shifted_keys) {
    const auto entry = table.find(old_key);
    toml::key restored(shift_from_plane16(old_key), toml::source_region(entry->first.source()));
    entry->second.visit([&](auto& value) { table.insert(std::move(restored), std::move(value)); });
    table.erase(old_key);
  }
}

}  // namespace hvi::deck::detail
