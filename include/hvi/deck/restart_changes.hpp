#pragma once
// A restart continues the model its checkpoint holds; the deck given with --restart may change only
// how the run is controlled and what it writes (docs/deck.md "Command line": [run], [output],
// [checkpoint], [fragments], [metrics] and the title). Anything else would be silently ignored, so
// it is refused.
#include <string>

#include "hvi/deck/model.hpp"

namespace hvi::deck {

// Throws InputError at the first key, in the deck given now (or in one of its include files), whose
// value differs from the deck stored in `checkpoint` (`stored`, parsed from the checkpoint's copy).
// Values compare as TOML values: layout, comments and 1 against 1.0 do not count. Include files
// compare in the order they were read, whatever their paths, so a deck moved to another folder
// restarts.
void refuse_physics_changes(const Model& stored, const Model& now, const std::string& checkpoint);

}  // namespace hvi::deck
