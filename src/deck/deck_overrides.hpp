#pragma once
// `--set PATH=VALUE` (hvi run, hvi check; docs/deck.md "Changing a deck from the command line"):
// a key of the deck replaced or added before the deck is validated, as if the deck file had it.
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace hvi::deck::detail {

// The "file" a malformed override is reported at: "--set PATH".
std::string override_source(const std::string& path);

// Applies each "PATH=VALUE" in order. PATH is the dotted key (run.end_time, sph.kernel); an entry of
// an array of tables ([[body]], [[material]], ...) is picked by its name or its 0-based index
// (body.projectile.velocity, contact.0.kind). VALUE is a TOML value (a number, "a string", an
// array, an inline table). A missing table on the way is created; the validation that follows
// judges the keys. toml++ keeps no source position in the nodes inserted here, and location_in()
// reports a node without one at "--set" (a node parsed from a file always has its line).
// Throws InputError naming --set and the path for a malformed override.
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides);

}  // namespace hvi::deck::detail
