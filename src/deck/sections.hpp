#pragma once
// One parser per deck section (docs/deck.md). Each takes the section's TableReader, checks its keys and
// returns the filled model struct; parse_deck (parser.cpp) calls them in dependency order.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "deck_files.hpp"
#include "hvi/deck/model.hpp"
#include "table_reader.hpp"

namespace hvi::deck::detail {

// ---------------------------------------------------------------- parse_settings.cpp
RunSettings parse_run(const TableReader& run);
OutputSettings parse_output(const TableReader& output);  // dir as written; parse_deck resolves it
CheckpointSettings parse_checkpoint(const TableReader& checkpoint);
SphSettings parse_sph(const TableReader& sph);
FemSettings parse_fem(const TableReader& fem);
extern const std::vector<Option<ElementKind>> kElementKinds;  // [fem] element and [[body]] element
extern const std::vector<Option<HourglassKind>> kHourglassKinds;  // [fem] and [[body]] hourglass

// ---------------------------------------------------------------- parse_materials.cpp, material_keys.cpp
// The [[material]] entries, reading include files through `files`.
std::vector<Material> parse_materials(const TableReader& deck, DeckFiles& files);
// The keys of a material file (or of an inline [[material]]), without name, where and file.
extern const std::vector<std::string_view> kMaterialKeys;
Material parse_material_keys(const TableReader& material);

// [elastic], resolved: either shear_modulus, or youngs_modulus with poisson_ratio.
struct ElasticConstants {
  double shear_modulus = 0.0;
  std::optional<double> youngs_modulus;
  std::optional<double> poisson_ratio;
};
// One parser per material table; `elastic` is null when the material has no [elastic] table.
EosParams parse_eos(const TableReader& eos, const ElasticConstants* elastic);            // parse_eos.cpp
StrengthParams parse_strength(const TableReader& strength, const ElasticConstants* elastic);  // parse_strength.cpp
// `strength` (parsed first) gives Johnson-Cook damage the references its [damage] table leaves out.
DamageParams parse_damage(const TableReader& damage, const ElasticConstants* elastic,
                          const StrengthParams& strength);                                // parse_damage.cpp
ExplosiveParams parse_explosive(const TableReader& explosive);                           // parse_explosive.cpp
// Checks that the tables fit together (a JWL EOS needs [explosive] and strength none, ...).
void validate_material_combination(const TableReader& material, const Material& parsed);  // material_keys.cpp

// ---------------------------------------------------------------- parse_shape.cpp
enum class ShapeUse { Body, Region };  // a region ([[boundary]], [[initial]]) is a box, cylinder or sphere
Shape parse_shape(const TableReader& shape, ShapeUse use);
// The FE ring of a hybrid_plate table (a plate_with_hole whose hole is the SPH core: core_radius).
Shape parse_hybrid_plate(const TableReader& shape);
// The shape's thinnest extent and what it is ("the box's shortest edge"), for the spacing check.
std::pair<double, std::string> smallest_dimension(const Shape& shape);

// ---------------------------------------------------------------- parse_bodies.cpp
// Every [[body]], a hybrid_plate expanded into its core and ring (listed in `hybrids`).
std::vector<Body> parse_bodies(const TableReader& deck, const std::vector<Material>& materials,
                               std::vector<HybridPlate>& hybrids);
// The bodies a name stands for: a body, or a hybrid plate's core and ring. Names and lookups for
// the entries that refer to bodies.
struct BodyNames {
  std::vector<std::string> names;        // bodies, then hybrid plates
  std::vector<std::vector<int>> parts;   // per name, its body indices
  BodyNames(const std::vector<Body>& bodies, const std::vector<HybridPlate>& hybrids);
  // The body indices named by the value of `key`, an error with a hint when none is.
  const std::vector<int>& of(const TableReader& entry, std::string_view key) const;
  std::vector<std::string_view> allowed() const { return {names.begin(), names.end()}; }
  const std::vector<int>& of_name(const std::string& name) const;
};

// ---------------------------------------------------------------- parse_conditions.cpp
std::vector<Wall> parse_walls(const TableReader& deck);
// The contact pairs: every pair of bodies of which one is FE, with [[contact]] entries applied.
std::vector<ContactPair> parse_contacts(const TableReader& deck, const std::vector<Body>& bodies,
                                        const std::vector<Material>& materials, const SphSettings& sph,
                                        const std::vector<HybridPlate>& hybrids);
// A [[boundary]] or [[initial]] naming a hybrid plate applies to both its parts (one entry each).
std::vector<Boundary> parse_boundaries(const TableReader& deck, const BodyNames& names);
std::vector<Initial> parse_initials(const TableReader& deck, const BodyNames& names);
// [[detonation]] entries: the body must be made of an explosive (a material with [explosive]).
std::vector<Detonation> parse_detonations(const TableReader& deck, const std::vector<Body>& bodies,
                                          const std::vector<Material>& materials);

// ---------------------------------------------------------------- parse_analysis.cpp
// [fragments]: without `bodies`, every body whose material is not an explosive.
// A hybrid plate stands for its SPH core in both (the fragments are particles; the crater and the
// bulge are the core's).
FragmentSettings parse_fragments(const TableReader& fragments, const std::vector<Body>& bodies,
                                 const std::vector<Material>& materials, const std::vector<HybridPlate>& hybrids);
MetricsSettings parse_metrics(const TableReader& metrics, const std::vector<Body>& bodies,
                              const std::vector<HybridPlate>& hybrids);

// ---------------------------------------------------------------- entry_names.cpp
// The value of `key` (a string, not empty), which must not name an earlier entry of `taken`.
std::string unique_name(const TableReader& entry, std::string_view key,
                        const std::vector<std::string>& taken);
// The index in `names` of the entry named by the value of `key`; an error with a did-you-mean hint
// when there is none. `kind` says what is named ("[[material]]").
int index_of_name(const TableReader& entry, std::string_view key, const std::vector<std::string>& names,
                  const std::string& kind);

}  // namespace hvi::deck::detail
