#pragma once
// Tied contact with offset between the particles of an SPH body and the surface of an FE body
// (thesis 4.3, hybrid SPH/FE targets; docs/design.md "Tied contact"; [[contact]] kind = "tied").
//
// At t = 0 every particle of the SPH body within the tolerance of the FE body's exposed faces is
// tied to its nearest face, keeping its local coordinates and its offset along the normal
// (contact/tied_offset.hpp): it is never projected. From then on it is constrained, not
// penalised: it is no longer integrated on its own, but stays in the SPH sums.
//   coupling phase: the tied particle's force (its SPH acceleration times its mass, walls and
//       contact) and its mass go, with its tie, to the rank owning the face's element, which turns
//       them into terms on the face's four nodes (the Jacobian transpose of the constraint and the
//       clamped shape functions), summed on each node's owner in key order: the same bits on any
//       partition, as OpenRadioss's TYPE2 interface with parith/on;
//   kick: the nodes carry the tied mass and force;
//   after the drift: the element's rank sends x_p^{n+1} = phi(corners at x^{n+1}) back, and the
//       particle takes it, with v^{n+1/2} = (x_p^{n+1} - x_p^n) / dt.
// A tie lives in the particle's columns (tie_segment, tie_xi, tie_eta, tie_offset, tie_rank), so it
// migrates with the particle and is checkpointed. When the element erodes, the particle is released
// (it drifts freely from that step on) and the count is reported.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hvi/deck/model.hpp"
#include "hvi/driver/fem_domain.hpp"
#include "hvi/sph/particle_set.hpp"

namespace hvi::driver {

class TieCoupling {
 public:
  TieCoupling(const deck::Model& model, MPI_Comm comm);

  // The deck's tied pairs, in deck order.
  const std::vector<deck::ContactPair>& pairs() const { return pairs_; }

  // t = 0: ties the particles within tolerance of their pair's FE surface; returns, per tied pair,
  // how many particles it tied (over all ranks). Collective.
  std::vector<std::int64_t> tie_particles(sph::ParticleSet& particles, const FemDomain& fem);
  // After a restart on any rank count: the rank of each tied particle's element. Collective.
  void locate_segments(sph::ParticleSet& particles, const FemDomain& fem);

  // The coupling phase: force [3 n_owned] is every owned particle's force at t^n. The tied
  // particles' forces and masses become the nodes' tie terms (FemDomain::set_tie_terms). Collective.
  void transfer(const sph::ParticleSet& particles, std::span<const double> force, FemDomain& fem);
  // After the drift (the nodes' ghost positions refreshed): the tied particles follow their faces;
  // those whose element has eroded are released and drift over dt. Collective.
  void follow(sph::ParticleSet& particles, const FemDomain& fem, double dt);

  // Per tied pair: the force on the FE body from the SPH body through the ties found by this
  // rank's last transfer() (sum over ranks for the total).
  const std::vector<std::array<double, 3>>& pair_force() const { return pair_force_; }
  // Particles this rank has released so far (a restart puts the run's count on rank 0).
  std::int64_t released() const { return released_; }
  void set_released(std::int64_t count) { released_ = count; }

  // 1 for the owned rows that are tied (what the integrator must not move), from the columns.
  static void tied_rows(const sph::ParticleSet& particles, std::vector<std::uint8_t>& tied);

 private:
  struct Held {  // a tie whose load this rank received, for follow()
    int source = 0;
    std::int64_t particle = 0;
    std::int64_t element_row = 0;
    int face = 0;
    double xi = 0.0, eta = 0.0, offset = 0.0;
    bool released = false;
  };
  int pair_of(int a, int b) const { return pair_index_[a * bodies_ + b]; }

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1, bodies_ = 0;
  std::vector<deck::ContactPair> pairs_;
  std::vector<int> pair_index_;  // [bodies x bodies] -> pairs_, -1: not tied
  std::vector<Held> held_;
  std::vector<std::pair<std::int64_t, std::int64_t>> row_of_particle_;  // (id, row) of the tied rows, sorted
  std::vector<std::array<double, 3>> pair_force_;
  std::int64_t released_ = 0;
};

}  // namespace hvi::driver
