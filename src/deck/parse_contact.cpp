// [[contact]]: how bodies meet (docs/deck.md, thesis 4.2-4.3). Every pair of different bodies has an
// entry with its default (model.hpp ContactKind): penalty for a pair with an FE body (as LS-DYNA's
// automatic surface-to-surface contact would be set up for an impact) and for two SPH bodies of
// solids (users expect an impactor not to glue to its target: the thesis found the kernel
// interaction gives no release), kernel for two SPH bodies when one is a fluid or an explosive (its
// products must still push). A [[contact]] entry changes one pair's settings or kind. An entry
// naming one FE body switches on its self-contact; an SPH body with itself is always SPH.
#include <algorithm>

#include "sections.hpp"

namespace hvi::deck::detail {

namespace {

// f_sf above this makes the penalty spring of a slave on a segment of equal mass oscillate faster
// than the central difference can follow: omega dt = sqrt(f_sf / 2) x dt / dt_c, and dt_c may lag
// a growing step by 5 % (4.2.8), so f_sf = 4 gives omega dt = 1.48 < 2.
constexpr double kMaxPenaltyScale = 4.0;
// A particle pair's spring enters the time step (time_step.hpp), so any factor is stable; beyond
// this it only shortens the step (the thesis tried up to 10).
constexpr double kMaxParticlePenaltyScale = 100.0;

// A solid: a material with strength that is not an explosive.
bool solid(const Material& m) { return m.strength.kind != StrengthKind::None && !m.explosive.present; }

double kernel_support(KernelKind kernel) { return kernel == KernelKind::QuinticSpline ? 3.0 : 2.0; }

}  // namespace

std::vector<ContactPair> parse_contacts(const TableReader& deck, const std::vector<Body>& bodies,
                                        const std::vector<Material>& materials, const SphSettings& sph) {
  std::vector<ContactPair> pairs;
  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (std::size_t b = a + 1; b < bodies.size(); ++b) {
      ContactPair pair;
      pair.first = static_cast<int>(a);
      pair.second = static_cast<int>(b);
      pair.particles_only = bodies[a].method == Method::Sph && bodies[b].method == Method::Sph;
      if (pair.particles_only && !(solid(materials[bodies[a].material]) && solid(materials[bodies[b].material])))
        pair.kind = ContactKind::Kernel;
      pairs.push_back(pair);
    }

  std::vector<std::string> names;
  for (const Body& body : bodies) names.push_back(body.name);
  const std::vector<std::string_view> allowed(names.begin(), names.end());
  std::vector<std::pair<int, int>> set_by_entry;
  for (const TableReader& entry : deck.array_of_tables("contact")) {
    entry.reject_unknown_keys({"bodies", "kind", "penalty_scale", "damping", "friction", "contact_distance",
                               "distance_basis", "tolerance"});
    const std::vector<std::string> two = entry.name_list("bodies", allowed);
    if (two.size() > 2)
      entry.fail("bodies", "must name two different [[body]] entries (a pair) or one FE body (its self-contact)");
    int first = static_cast<int>(std::find(names.begin(), names.end(), two[0]) - names.begin());
    int second = static_cast<int>(std::find(names.begin(), names.end(), two.back()) - names.begin());
    if (first > second) std::swap(first, second);
    if (first == second) {
      // Self-contact (off unless asked for, as LS-DYNA's single-surface contact): the body's surface
      // nodes against its own faces.
      if (bodies[first].method != Method::Fem)
        entry.fail("bodies", "'" + two[0] + "' is an SPH body: its particles interact through the SPH sums; "
                                            "self-contact needs the segments of an FE body");
      const auto is_self = [&](const ContactPair& p) { return p.first == first && p.second == first; };
      if (std::none_of(pairs.begin(), pairs.end(), is_self)) {
        ContactPair self;
        self.first = self.second = first;
        pairs.push_back(self);
      }
    }
    const auto pair = std::find_if(pairs.begin(), pairs.end(),
                                   [&](const ContactPair& p) { return p.first == first && p.second == second; });
    if (std::find(set_by_entry.begin(), set_by_entry.end(), std::make_pair(first, second)) != set_by_entry.end())
      entry.fail("bodies", "an earlier [[contact]] entry already sets this pair");
    set_by_entry.emplace_back(first, second);

    const bool fem_first = bodies[first].method == Method::Fem, fem_second = bodies[second].method == Method::Fem;
    const bool one_of_each = fem_first != fem_second;
    const std::optional<ContactKind> kind = entry.optional_choice<ContactKind>(
        "kind", {{"penalty", ContactKind::Penalty},
                 {"none", ContactKind::None},
                 {"kernel", ContactKind::Kernel},
                 {"tied", ContactKind::Tied}});
    if (kind == ContactKind::Kernel && !pair->particles_only)
      entry.fail("kind", "\"kernel\" joins two SPH bodies through the SPH sums; '" + names[first] + "' and '" +
                             names[second] + "' are not both SPH bodies");
    if (kind == ContactKind::Tied && !one_of_each)
      entry.fail("kind", "\"tied\" ties the particles of an SPH body to the surface of an FE body; name one of "
                         "each (thesis 4.3)");
    if (kind == ContactKind::Tied && first == second)
      entry.fail("kind", "a body cannot be tied to itself");
    if (kind) pair->kind = *kind;

    const bool particle_pair = pair->particles_only && pair->kind == ContactKind::Penalty;
    const auto only_for = [&](std::string_view key, bool allowed_here, const std::string& which) {
      if (allowed_here || !entry.has(key)) return;
      entry.fail(key, "applies to " + which + " only");
    };
    only_for("contact_distance", particle_pair, "the penalty contact of two SPH bodies");
    only_for("distance_basis", particle_pair, "the penalty contact of two SPH bodies");
    only_for("tolerance", pair->kind == ContactKind::Tied, "a tied pair (kind = \"tied\")");
    only_for("penalty_scale", pair->kind == ContactKind::Penalty, "a penalty pair");
    only_for("damping", pair->kind == ContactKind::Penalty, "a penalty pair");
    only_for("friction", pair->kind == ContactKind::Penalty, "a penalty pair");

    const double max_scale = particle_pair ? kMaxParticlePenaltyScale : kMaxPenaltyScale;
    pair->penalty_scale =
        entry.optional_number("penalty_scale", Range::left_open(0, max_scale)).value_or(pair->penalty_scale);
    pair->damping = entry.optional_number("damping", Range::closed(0, 1)).value_or(pair->damping);
    pair->friction = entry.optional_number("friction", Range::at_least(0)).value_or(pair->friction);
    pair->distance_basis = entry.optional_choice<DistanceBasis>(
                                    "distance_basis", {{"spacing", DistanceBasis::Spacing},
                                                       {"smoothing_length", DistanceBasis::SmoothingLength}})
                               .value_or(pair->distance_basis);
    // The pairs in contact come from the SPH neighbour lists: the contact distance must lie inside
    // the kernel's reach (support x h, h = h_factor x spacing at the start).
    const double reach = kernel_support(sph.kernel) *
                         (pair->distance_basis == DistanceBasis::Spacing ? sph.h_factor : 1.0);
    pair->contact_distance =
        entry.optional_number("contact_distance", Range::left_open(0, reach)).value_or(pair->contact_distance);
    if (entry.has("tolerance")) pair->tie_tolerance = entry.optional_number("tolerance", Range::above(0));
    pair->where = entry.location();
  }
  // In (first, second) order, a body's self-contact before its pairs with later bodies.
  std::sort(pairs.begin(), pairs.end(), [](const ContactPair& a, const ContactPair& b) {
    return a.first != b.first ? a.first < b.first : a.second < b.second;
  });
  return pairs;
}

}  // namespace hvi::deck::detail
