#pragma once
// What `hvi convert` gathers from a keyword file before it writes the deck (docs/convert.md):
// the geometry by id, parts and sections, and the keywords of materials, equations of state and
// conditions, read field by field when the deck is written.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hvi/convert/keyword_file.hpp"
#include "keyword_cards.hpp"

namespace hvi::convert {

using Vec3 = std::array<double, 3>;

struct Solid {
  std::int64_t id = 0, part = 0;
  std::array<std::int64_t, 8> nodes{};
};

struct SphParticle {
  std::int64_t node = 0, part = 0;
  double mass = 0.0;  // SI
};

struct Part {
  std::int64_t id = 0, section = 0, material = 0, eos = 0, hourglass = 0;
  std::string title;
  SourceLocation where;
};

struct Section {
  bool sph = false;
  int element_form = 1;        // *SECTION_SOLID ELFORM
  double cslh = 1.2;           // *SECTION_SPH CSLH: h = CSLH x the particle spacing
  double initial_h = 0.0;      // *SECTION_SPH SPHINI (SI; 0: from the particle volumes)
  SourceLocation where;
};

struct KeywordModel {
  Units units;
  std::string title;
  std::map<std::int64_t, Vec3> nodes;  // SI
  std::map<std::int64_t, SourceLocation> node_where;
  std::vector<Solid> solids;
  std::vector<SphParticle> particles;
  std::map<std::int64_t, Part> parts;  // by id: deck order follows the ids
  std::map<std::int64_t, Section> sections;
  // Keywords by their id, read when the deck is written; a *..._TITLE keyword without its title card
  // and "_TITLE" in its name.
  std::map<std::int64_t, Keyword> materials, eos, hourglass;
  std::map<std::int64_t, std::vector<std::int64_t>> node_sets, part_sets;
  std::map<std::int64_t, SourceLocation> set_where;
  // Conditions, in file order.
  std::vector<Keyword> initial_velocities, spcs, walls, contacts, ties, detonations;
  std::optional<double> end_time, cfl, output_interval;
  std::vector<std::string> warnings;  // "file:line: warning: ..." for keywords hvi has no use for
};

// Gathers every keyword of `keywords`. InputError at the card for a
// malformed one; an unknown keyword is a warning.
KeywordModel gather_keywords(const std::vector<Keyword>& keywords, const Units& units);

}  // namespace hvi::convert
