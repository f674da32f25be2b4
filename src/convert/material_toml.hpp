#pragma once
// An LS-DYNA material (and the equation of state its part names) as an hvi [[material]] entry
// (docs/convert.md has the table of fields).
#include <string>

#include "keyword_cards.hpp"

namespace hvi::convert {

struct MaterialEntry {
  std::string toml;       // "[[material]]\nname = ...\n..." with inline tables
  double density = 0.0;   // SI: the SPH particles' volumes are their masses over it
  bool explosive = false;
};

// `eos` may be null (the part gives none). InputError at the field hvi cannot take.
MaterialEntry material_entry(const std::string& name, const Keyword& material, const Keyword* eos, const Units& units);

// The shortest text that reads back as the same double.
std::string toml_number(double value);

// A TOML basic string: quoted, with quotes and backslashes escaped and control characters dropped.
std::string toml_string(const std::string& text);

}  // namespace hvi::convert
