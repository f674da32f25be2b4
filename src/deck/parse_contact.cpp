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
                                        const std::vector<Material>& materials, const SphSettings& sph,
                                        const std::vector<HybridPlate>& hybrids) {
  std::vector<ContactPair> pairs;
  const auto is_hybrid_pair = [&](std::size_t a, std::size_t b) {
    return std::any_of(hybrids.begin(), hybrids.end(), [&](const HybridPlate& h) {
      return static_cast<std::size_t>(h.core) == a && static_cast<std::size_t>(h.ring) == b;
    });
  };
  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (std::size_t b = a + 1; b < bodies.size(); ++b) {
      ContactPair pair;
      pair.first = static_cast<int>(a);
      pair.second = static_cast<int>(b);
      pair.particles_only = bodies[a].method == Method::Sph && bodies[b].method == Method::Sph;
      if (pair.particles_only && !(solid(materials[bodies[a].material]) && solid(materials[bodies[b].material])))
        pair.kind = ContactKind::Kernel;
      if (is_hybrid_pair(a, b)) pair.kind = ContactKind::Tied;  // the core is tied to its ring
      pairs.push_back(pair);
    }

  const BodyNames names(bodies, hybrids);
  std::vector<std::pair<int, int>> set_by_entry;
  for (const TableReader& entry : deck.array_of_tables("contact")) {
    entry.reject_unknown_keys({"bodies", "kind", "penalty_scale", "damping", "friction", "contact_distance",
                               "distance_basis", "tolerance", "allow_initial_penetration"});
    const std::vector<std::string> two = entry.name_list("bodies", names.allowed());
    if (two.size() > 2)
      entry.fail("bodies", "must name two different [[body]] entries (a pair) or one FE body (its self-contact)");
    // The pairs the entry sets: a hybrid plate stands for both its parts; named alone, for the tie
    // between them.
    const std::vector<int>& a_parts = names.of_name(two[0]);
    const std::vector<int>& b_parts = names.of_name(two.back());
    std::vector<std::pair<int, int>> targets;
    if (two.size() == 1 && a_parts.size() == 2) {
      targets.emplace_back(a_parts[0], a_parts[1]);
    } else {
      for (const int a : a_parts)
        for (const int b : b_parts)
          if (a != b || two.size() == 1) targets.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::vector<ContactPair*> set;
    for (const std::pair<int, int>& target : targets) {
      const int first = target.first, second = target.second;  // named for the lambdas below
      if (first == second) {
        // Self-contact (off unless asked for, as LS-DYNA's single-surface contact): the body's
        // surface nodes against its own faces.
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
      if (std::find(set_by_entry.begin(), set_by_entry.end(), std::make_pair(first, second)) != set_by_entry.end())
        entry.fail("bodies", "an earlier [[contact]] entry already sets this pair");
      set_by_entry.emplace_back(first, second);
      set.push_back(&*std::find_if(pairs.begin(), pairs.end(),
                                   [&](const ContactPair& p) { return p.first == first && p.second == second; }));
    }

    const std::optional<ContactKind> kind = entry.optional_choice<ContactKind>(
        "kind", {{"penalty", ContactKind::Penalty},
                 {"none", ContactKind::None},
                 {"kernel", ContactKind::Kernel},
                 {"tied", ContactKind::Tied}});
    for (ContactPair* pair : set) {
      const std::string names_of_pair = "'" + bodies[pair->first].name + "' and '" + bodies[pair->second].name + "'";
      const bool one_of_each = (bodies[pair->first].method == Method::Fem) != (bodies[pair->second].method == Method::Fem);
      if (kind == ContactKind::Kernel && !pair->particles_only)
        entry.fail("kind", "\"kernel\" joins two SPH bodies through the SPH sums; " + names_of_pair +
                               " are not both SPH bodies");
      if (kind == ContactKind::Tied && !one_of_each)
        entry.fail("kind", "\"tied\" ties the particles of an SPH body to the surface of an FE body; " +
                               names_of_pair + " are not one of each (thesis 4.3)");
      if (kind) pair->kind = *kind;
    }

    // A key must apply to at least one of the pairs the entry sets, and goes to those it applies to.
    const auto particle_pair = [](const ContactPair* p) { return p->particles_only && p->kind == ContactKind::Penalty; };
    const auto penalty_pair = [](const ContactPair* p) { return p->kind == ContactKind::Penalty; };
    const auto tied_pair = [](const ContactPair* p) { return p->kind == ContactKind::Tied; };
    const auto applies = [&](std::string_view key, auto accepts, const std::string& which) {
      if (!entry.has(key)) return false;
      if (std::none_of(set.begin(), set.end(), accepts)) entry.fail(key, "applies to " + which + " only");
      return true;
    };
    const bool any_particle_pair = std::any_of(set.begin(), set.end(), particle_pair);
    const bool any_penalty_pair = std::any_of(set.begin(), set.end(), penalty_pair);
    applies("contact_distance", particle_pair, "the penalty contact of two SPH bodies");
    applies("distance_basis", particle_pair, "the penalty contact of two SPH bodies");
    applies("tolerance", tied_pair, "a tied pair (kind = \"tied\")");
    applies("penalty_scale", penalty_pair, "a penalty pair");
    applies("damping", penalty_pair, "a penalty pair");
    applies("friction", penalty_pair, "a penalty pair");
    applies("allow_initial_penetration", penalty_pair, "a penalty pair");

    const double max_scale = any_particle_pair && !std::any_of(set.begin(), set.end(), [&](const ContactPair* p) {
      return penalty_pair(p) && !particle_pair(p);
    }) ? kMaxParticlePenaltyScale : kMaxPenaltyScale;
    const std::optional<double> scale =
        any_penalty_pair ? entry.optional_number("penalty_scale", Range::left_open(0, max_scale)) : std::nullopt;
    const std::optional<double> damping =
        any_penalty_pair ? entry.optional_number("damping", Range::closed(0, 1)) : std::nullopt;
    const std::optional<double> friction =
        any_penalty_pair ? entry.optional_number("friction", Range::at_least(0)) : std::nullopt;
    const std::optional<DistanceBasis> basis =
        any_particle_pair ? entry.optional_choice<DistanceBasis>(
                                "distance_basis", {{"spacing", DistanceBasis::Spacing},
                                                   {"smoothing_length", DistanceBasis::SmoothingLength}})
                          : std::nullopt;
    // The pairs in contact come from the SPH neighbour lists: the contact distance must lie inside
    // the kernel's reach (support x h, h = h_factor x spacing at the start).
    const double reach = kernel_support(sph.kernel) *
                         (basis.value_or(DistanceBasis::Spacing) == DistanceBasis::Spacing ? sph.h_factor : 1.0);
    const std::optional<double> distance =
        any_particle_pair ? entry.optional_number("contact_distance", Range::left_open(0, reach)) : std::nullopt;
    const std::optional<bool> allow_penetration =
        any_penalty_pair ? entry.optional_bool("allow_initial_penetration") : std::nullopt;
    const std::optional<double> tolerance =
        entry.has("tolerance") ? entry.optional_number("tolerance", Range::above(0)) : std::nullopt;
    for (ContactPair* pair : set) {
      if (penalty_pair(pair)) {
        pair->penalty_scale = scale.value_or(pair->penalty_scale);
        pair->damping = damping.value_or(pair->damping);
        pair->friction = friction.value_or(pair->friction);
        pair->allow_initial_penetration = allow_penetration.value_or(pair->allow_initial_penetration);
      }
      if (particle_pair(pair)) {
        pair->distance_basis = basis.value_or(pair->distance_basis);
        pair->contact_distance = distance.value_or(pair->contact_distance);
      }
      if (tied_pair(pair) && tolerance) pair->tie_tolerance = tolerance;
      pair->where = entry.location();
    }
  }
  // In (first, second) order, a body's self-contact before its pairs with later bodies.
  std::sort(pairs.begin(), pairs.end(), [](const ContactPair& a, const ContactPair& b) {
    return a.first != b.first ? a.first < b.first : a.second < b.second;
  });
  return pairs;
}

}  // namespace hvi::deck::detail
