#pragma once
// Mistakes in a model that its syntax cannot show, caught before they cost a run (docs/deck.md
// "Set-up checks"): bodies that overlap at t = 0, items behind a [[wall]], [[boundary]] and
// [[initial]] regions that hold nothing. `hvi check` and `hvi run` inspect the model after the
// first force pass of a new run (so that the penetrations are those the contact itself finds),
// print what they found and stop with exit 2 on an error, naming the entry, the bodies and the depth.
// A deck says that an overlap is intended with allow_initial_penetration = true on the [[contact]]
// pair or the [[wall]].
#include <cstdint>
#include <string>
#include <vector>

#include "hvi/deck/model.hpp"
#include "hvi/driver/simulation.hpp"

namespace hvi::driver {

// The items a [[boundary]] or [[initial]] entry reaches (initial positions inside its region).
struct RegionCount {
  std::int64_t particles = 0, nodes = 0, elements = 0;  // elements: by centroid ([[initial]] energy)
  std::int64_t items() const { return particles + nodes; }
};

// The particles and nodes of one body behind one wall at t = 0 (the side its normal points away from).
struct WallPenetration {
  int wall = -1, body = -1;
  std::int64_t particles = 0, nodes = 0;
  double depth = 0.0;  // the deepest, m
};

struct SetupReport {
  std::vector<RegionCount> boundaries, initials;  // deck order
  std::vector<WallPenetration> behind_walls;     // only (wall, body) with something behind
  std::vector<deck::ContactPair> pairs;          // the penalty pairs (Simulation::contact_pairs())
  std::vector<PairPenetration> overlaps;         // per pair; empty after a restart
  // Per body index: the box of its items' initial positions (for the messages).
  std::vector<std::array<double, 6>> extent;
  double step_limit = 0.0;  // the controlling time-step limit of the first pass (s)
};

// Collective; after the first compute_forces() of a new run (the overlaps come from it).
SetupReport inspect_setup(const Simulation& sim);

// Lines for hvi check and run.log: every region's counts and every overlap found.
std::vector<std::string> describe_setup(const deck::Model& model, const SetupReport& report);

// Warnings for values that look like another unit system (the deck is SI): a solid's density, shear
// modulus or yield stress far outside what solids have, a body larger than 10 m, a mesh file that
// spans more than a metre (millimetres read as metres: `scale = 1e-3`), an end time of more than
// 1e9 steps (ms or us typed as s). A run can be right with them, so they do not stop it.
std::vector<std::string> unit_warnings(const deck::Model& model, const SetupReport& report);

// Throws InputError (exit 2) naming every error found: an empty region, items behind a wall, or an
// overlap the deck does not allow. The same decision on every rank (the report is global).
void enforce_setup(const deck::Model& model, const SetupReport& report);

}  // namespace hvi::driver
