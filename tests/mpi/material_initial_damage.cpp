// The random initial damage D0 = D0max rand(id)^2 (thesis 6.3.1) depends on the particle's global id
// only: a plate with [damage] initial_max = 0.1 built on all ranks of the test and, independently, on
// rank 0 alone has the same damage column, particle by particle, bit for bit; also after a few steps
// that repartition and migrate the particles. A second body without damage starts at D = 0.
// ranks: 2
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "hvi/driver/simulation.hpp"
#include "hvi/material/damage.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 1.0
rebalance_threshold = 1.02
[[material]]
name = "steel"
density = 7800
elastic = { shear_modulus = 80e9 }
eos = { kind = "linear", bulk_modulus = 160e9 }
strength = { kind = "linear_hardening", yield_stress = 1e9 }
damage = { kind = "cockcroft_latham", critical_work = 1e9, initial_max = 0.1GRAIN }
[[material]]
name = "plain"
density = 7800
elastic = { shear_modulus = 80e9 }
eos = { kind = "linear", bulk_modulus = 160e9 }
strength = { kind = "linear_hardening", yield_stress = 1e9 }
[[body]]
name = "block"
material = "plain"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, -0.004], max = [0.01, 0.01, 0] }
[[body]]
name = "plate"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [0.02, 0.02, 0.004] }
velocity = [0, 0, 10]
)";

struct DamageById {
  std::vector<std::uint64_t> id;
  std::vector<double> damage;
  std::vector<double> x0;  // initial position, 3 per particle
  std::vector<int> material;
};

// The damage and material columns of every owned particle, gathered on rank 0, sorted by id.
DamageById gather_damage(const hvi::driver::Simulation& sim) {
  const MPI_Comm comm = sim.comm();
  const hvi::sph::ParticleSet& p = sim.particles();
  const int n = static_cast<int>(p.n_owned);
  const int size = hvi::test::comm_size(comm);
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
  const int total = displs.back() + counts.back();
  std::vector<std::uint64_t> ids(total);
  std::vector<double> damage(total);
  std::vector<int> material(total);
  std::vector<double> x0(3 * static_cast<std::size_t>(total));
  std::vector<int> counts3(size), displs3(size);
  for (int r = 0; r < size; ++r) counts3[r] = 3 * counts[r], displs3[r] = 3 * displs[r];
  MPI_Gatherv(p.id().data(), n, MPI_UINT64_T, ids.data(), counts.data(), displs.data(), MPI_UINT64_T, 0, comm);
  MPI_Gatherv(p.f64(p.col.damage).data(), n, MPI_DOUBLE, damage.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, comm);
  MPI_Gatherv(p.f64(p.col.initial_position).data(), 3 * n, MPI_DOUBLE, x0.data(), counts3.data(), displs3.data(),
              MPI_DOUBLE, 0, comm);
  MPI_Gatherv(p.i32(p.col.material).data(), n, MPI_INT, material.data(), counts.data(), displs.data(), MPI_INT, 0,
              comm);
  DamageById out;
  if (hvi::test::comm_rank(comm) != 0) return out;
  std::vector<int> order(total);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ids[a] < ids[b]; });
  for (const int i : order) {
    out.id.push_back(ids[i]);
    out.damage.push_back(damage[i]);
    out.material.push_back(material[i]);
    out.x0.insert(out.x0.end(), x0.begin() + 3 * i, x0.begin() + 3 * i + 3);
  }
  return out;
}

DamageById damage_of(const hvi::deck::Model& model, MPI_Comm comm, int steps) {
  hvi::driver::Simulation sim(model, comm);
  for (int s = 0; s < steps; ++s) {
    sim.compute_forces();
    sim.kick(false);
    sim.drift();
  }
  return gather_damage(sim);
}

// "" : one rand per particle (the thesis); ", initial_length = 3e-3": grains of 3 mm.
class MaterialInitialDamage : public ::testing::TestWithParam<std::string> {};

TEST_P(MaterialInitialDamage, SameOnOneAndTwoRanks) {
  const std::string dir = hvi::test::scratch_dir("initial_damage");
  std::string text = kDeck;
  text.replace(text.find("GRAIN"), 5, GetParam());
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "plate.toml", text);
  const hvi::deck::DamageParams& params = model.materials.at(0).damage;
  ASSERT_EQ(params.initial_max, 0.1);
  for (const int steps : {0, 5}) {
    SCOPED_TRACE(std::to_string(steps) + " steps");
    const DamageById parallel = damage_of(model, MPI_COMM_WORLD, steps);
    if (hvi::test::comm_rank() == 0) {
      const DamageById serial = damage_of(model, MPI_COMM_SELF, steps);
      ASSERT_EQ(parallel.id, serial.id);
      EXPECT_EQ(parallel.damage, serial.damage);
      // Each particle's D0 is that of its global id (and initial position); the undamaged material
      // has none.
      double sum = 0.0;
      std::size_t damaged = 0;
      for (std::size_t i = 0; i < parallel.id.size(); ++i) {
        if (parallel.material[i] == 0) {
          EXPECT_EQ(parallel.damage[i], hvi::material::initial_damage(params, parallel.id[i], &parallel.x0[3 * i]));
          EXPECT_LT(parallel.damage[i], 0.1);
          sum += parallel.damage[i];
          ++damaged;
        } else {
          EXPECT_EQ(parallel.damage[i], 0.0);
        }
      }
      // 1600 plate particles: mean 0.1/3 with a standard error of 0.1 sqrt(4/45) / 40 = 7.5e-4. The
      // 3 mm grains are too few in this 20 x 20 x 4 mm plate for a mean worth testing (the unit
      // tests sample them).
      ASSERT_EQ(damaged, 1600u);
      if (GetParam().empty()) {
        EXPECT_NEAR(sum / damaged, 0.1 / 3.0, 5.0 * 7.5e-4);
      }
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
}

INSTANTIATE_TEST_SUITE_P(PerParticleAndGrains, MaterialInitialDamage,
                         ::testing::Values(std::string(), std::string(", initial_length = 3e-3")),
                         [](const auto& info) { return info.param.empty() ? "PerParticle" : "Grains"; });

}  // namespace
