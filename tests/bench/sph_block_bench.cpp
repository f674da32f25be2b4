// SPH throughput benchmark (issue 2 "Performance"): an elastic steel block of 48^3 = 110 592
// particles with h = 1.2 dx (cubic spline, about 57 neighbours each) hits a rigid wall at 50 m/s.
// After a warm-up the time loop runs a fixed number of steps; the result is particle-steps per
// second per core. Run on 1 and 2 ranks (scripts/bench.sh) to get the parallel efficiency:
//   mpirun -n 1 build/tests/bench/sph_block_bench [steps] [edge] [speed] [energy]
//   mpirun -n 2 build/tests/bench/sph_block_bench [steps] [edge] [speed] [energy]
// (speed in m/s, default 50; at 1000 m/s the neighbour lists are rebuilt every few steps, which
// measures the cost of rebuilds, migration and halo plans too; energy "material" (default) or
// "compatible", the [sph] energy update.)
// Add -log_view for PETSc's per-phase profile.
#include <mpi.h>
#include <petscsys.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "hvi/deck/model.hpp"
#include "hvi/driver/simulation.hpp"

namespace {

hvi::deck::Model block_model(int edge, double speed, bool compatible) {
  hvi::deck::Model model;
  model.run.end_time = 1.0;
  if (compatible) model.sph.energy = hvi::deck::EnergyUpdate::Compatible;
  model.sph.h_factor = 1.2;
  hvi::deck::Material steel;
  steel.name = "steel";
  steel.density = 7850;
  steel.youngs_modulus = 210e9;
  steel.poisson_ratio = 0.3;
  steel.shear_modulus = 210e9 / 2.6;
  steel.eos.kind = hvi::deck::EosKind::Linear;
  steel.eos.bulk_modulus = 210e9 / 1.2;
  steel.strength.kind = hvi::deck::StrengthKind::Elastic;
  model.materials.push_back(steel);
  hvi::deck::Body block;
  block.name = "block";
  block.material = 0;
  block.spacing = 1e-3;
  block.shape.kind = hvi::deck::ShapeKind::Box;
  block.shape.min = {0, 0, 0};
  block.shape.max = {edge * 1e-3, edge * 1e-3, edge * 1e-3};
  block.velocity = {0, 0, -speed};
  model.bodies.push_back(block);
  hvi::deck::Wall wall;
  wall.point = {0, 0, 0};
  wall.normal = {0, 0, 1};
  model.walls.push_back(wall);
  return model;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 60;
  const int edge = argc > 2 ? std::atoi(argv[2]) : 48;
  const double speed = argc > 3 ? std::atof(argv[3]) : 50.0;
  const bool compatible = argc > 4 && std::string(argv[4]) == "compatible";
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  {
    hvi::driver::Simulation sim(block_model(edge, speed, compatible), PETSC_COMM_WORLD);
    const auto step = [&]() {
      sim.compute_forces();
      sim.kick(false);
      sim.drift();
    };
    for (int s = 0; s < 5; ++s) step();  // warm-up: partition, first lists, caches
    MPI_Barrier(PETSC_COMM_WORLD);
    const double start = MPI_Wtime();
    const std::int64_t rebuilds_before = sim.neighbour_rebuilds();
    for (int s = 0; s < steps; ++s) step();
    MPI_Barrier(PETSC_COMM_WORLD);
    const double seconds = MPI_Wtime() - start;
    const double n = static_cast<double>(sim.global_particle_count());
    long long pairs_local = static_cast<long long>(sim.pair_count()), pairs = 0;
    MPI_Reduce(&pairs_local, &pairs, 1, MPI_LONG_LONG, MPI_SUM, 0, PETSC_COMM_WORLD);
    if (rank == 0) {
      const double rate = n * steps / seconds;
      std::printf("sph_block_bench (%s energy): %d ranks, %.0f particles, %.1f listed neighbours per particle, %d steps in %.3f s, "
                  "%lld neighbour-list rebuilds\n",
                  compatible ? "compatible" : "material", size, n, 2.0 * static_cast<double>(pairs) / n, steps, seconds,
                  static_cast<long long>(sim.neighbour_rebuilds() - rebuilds_before));
      std::printf("particle-steps/s: %.4g total, %.4g per core\n", rate, rate / size);
    }
  }
  PetscFinalize();
  return 0;
}
