#pragma once
// The explicit time loop of one run (thesis 3.2.11, central differences; docs/design.md "One coupled
// step"). State at the start of step n: positions x^n, half-step velocities v^{n-1/2}, material
// state of t^{n-1} and the previous step dt^{n-1/2}. Particles and FE nodes are two point sets of one
// integrator (point_integrator.hpp). A step is three phases:
//   compute_forces(): the pass at t^n: neighbour lists / halos, L^{n-1/2}, material update to t^n,
//                     SPH accelerations and element forces; then the coupling phase (walls,
//                     contact); then the one decision of dt^{n+1/2} from all of it (time_step.hpp);
//   kick():           v^{n+1/2} = v^{n-1/2} + (dt^{n-1/2} + dt^{n+1/2})/2 a^n in two half kicks
//                     (v^n in between), constraints, the ledger at t^n (history and field outputs
//                     are taken here);
//   drift():          x^{n+1} = x^n + dt^{n+1/2} v^{n+1/2}, t^{n+1}.
// The loop that schedules outputs and checkpoints around these phases is in run.hpp.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hvi/contact/particle_contact.hpp"
#include "hvi/contact/walls.hpp"
#include "hvi/deck/model.hpp"
#include "hvi/driver/fem_domain.hpp"
#include "hvi/driver/point_integrator.hpp"
#include "hvi/driver/segment_contact.hpp"
#include "hvi/driver/step_sums.hpp"
#include "hvi/driver/ties.hpp"
#include "hvi/driver/time_step.hpp"
#include "hvi/material/material_model.hpp"
#include "hvi/parallel/decomposition.hpp"
#include "hvi/sph/neighbour_list.hpp"
#include "hvi/sph/particle_set.hpp"

namespace hvi::driver {

struct Clock {
  double time = 0.0;
  std::int64_t step = 0;
  double dt_prev = 0.0;  // dt^{n-1/2}: the step that led to t^n (0 before the first step)
  // dt^{n+1/2}: the step from t^n to t^{n+1}, decided by compute_forces(); before the first
  // decision, the estimate of the initial state (the first step's bound).
  double dt = 0.0;
};

// Energy bookkeeping that survives restarts.
struct EnergyLedger {
  double external_work = 0.0;  // work done on the particles and nodes by walls (friction) and constraints
  double hourglass_energy = 0.0;  // work done on the elements' hourglass control so far
  double contact_work = 0.0;   // work done by the penalty contact forces so far (its negative is
                               // the contact energy: stored in the springs plus damped)
  double contact_time_step = 0.0;  // dt_c of the segment contact (segment_contact.hpp)
  double initial_total = 0.0;  // total energy at t = 0
  // Normalises the energy error: the largest of |E_0|, KE, |IE|, |W|, the hourglass energy and the
  // energy the run is about to receive (prescribed velocities) seen so far, and never below an
  // absolute floor (energy_floor), so that a model at rest does not divide round-off by round-off.
  double scale = 0.0;
  std::vector<double> body_hourglass;  // hourglass_energy per body index (its sum is the total)
  double tie_work = 0.0;       // work the tied particles' forces did on the nodes so far (J)
};

struct ErodedElements {
  std::int64_t total = 0;
  std::array<std::int64_t, 4> by_reason{0, 0, 0, 0};
};

// Totals over all ranks at t^n (docs/output.md history.csv).
struct Totals {
  double kinetic = 0.0, internal = 0.0, contact = 0.0, external_work = 0.0, total = 0.0;
  // FE: hourglass energy (ledger), and the mass and frozen internal energy of eroded elements;
  // total = kinetic + internal + contact + hourglass + eroded_energy - external_work.
  double hourglass = 0.0, eroded_mass = 0.0, eroded_energy = 0.0;
  // Eroded elements: how many, and how many with each reason (fem::ErosionBits in bit order:
  // inverted, failed, plastic strain, time step; an element can have more than one).
  ErodedElements eroded_elements;
  std::array<double, 3> momentum{0, 0, 0};
  std::array<double, 3> angular_momentum{0, 0, 0};  // about the origin
  double mass = 0.0;
  double energy_error = 0.0;   // (total - initial_total) / scale
  // Ties: the work their forces have done on the FE nodes up to t^n (the energy carried across),
  // per tied pair (TieCoupling::pairs()) the force on the FE body from the SPH body, and how many
  // tied particles have been released by erosion so far.
  double tie_work = 0.0;
  std::vector<std::array<double, 3>> tie_force;
  std::int64_t ties_released = 0;
  std::vector<double> wall_force;  // per [[wall]], N
  // Per penalty pair (contact_pairs(): segment and particle contact, in deck order): the force on
  // its first body from its second (N), at t^n.
  std::vector<std::array<double, 3>> pair_force;
  // Per body index (LS-DYNA's matsum): kinetic energy, internal energy (of active elements) and
  // hourglass energy; each sums to its total above.
  std::vector<double> body_kinetic, body_internal, body_hourglass;
  std::vector<BodySums> bodies;  // the ledger's per-body sums at t^n
};

// Per body at t^n (history.csv, metrics.csv).
struct BodyTotals {
  // The force the other bodies exert on this one through the particle interactions (thesis 7.2's
  // surface force): the sum of m a over its particles, in which its internal pairs cancel (Newton's
  // third law holds pair by pair in the symmetric forms). Walls are not included (wall_force_i).
  std::array<double, 3> contact_force{0, 0, 0};
  // Mass-averaged velocity v^n of its unfailed particles (all of them when every one failed).
  std::array<double, 3> velocity{0, 0, 0};
};

class Simulation {
 public:
  // A new run (particles of every SPH body and the mesh of every FE body of the deck at t = 0), or,
  // given a checkpoint, the run continued from it on however many ranks `comm` has.
  Simulation(const deck::Model& model, MPI_Comm comm, const std::string* checkpoint = nullptr);

  void compute_forces();
  // final: only the first half kick, to v^n, for the last output; the state is not advanced.
  void kick(bool final);
  void drift();

  const deck::Model& model() const { return model_; }
  const Clock& clock() const { return clock_; }
  const Totals& totals() const { return totals_; }
  const EnergyLedger& ledger() const { return ledger_; }
  sph::ParticleSet& particles() { return particles_; }
  const sph::ParticleSet& particles() const { return particles_; }
  MPI_Comm comm() const { return comm_; }
  std::int64_t global_particle_count() const;
  // The FE bodies' nodes and elements; nullptr when the deck has none.
  const FemDomain* fem() const { return fem_.get(); }
  FemDomain* fem() { return fem_.get(); }
  std::int64_t neighbour_rebuilds() const { return rebuilds_; }
  std::size_t pair_count() const { return list_.pair_count(); }
  // Synchronised velocity v^n of the owned rows, valid after kick() ([3 n_owned]).
  const std::vector<double>& velocity_at_step() const { return velocity_at_step_; }

  // One entry per deck body; valid after kick().
  std::vector<BodyTotals> body_totals() const;

  // The ghosts of the owned rows (owned rows first, then ghosts, as in particles()). Every particle
  // within halo_reach() of an owned one is among them, with its position and failed flag of t^n.
  const parallel::HaloPlan& halo() const { return decomposition_.halo(); }
  double halo_reach() const { return halo_radius_ - skin_; }

  // The penalty pairs, segment and particle contact, in deck order (Totals::pair_force).
  std::vector<deck::ContactPair> contact_pairs() const;
  // The tied pairs (SPH body first) and how many particles each tied at t = 0 (empty after a
  // restart); nullptr without ties.
  const TieCoupling* ties() const { return ties_.get(); }
  const std::vector<std::int64_t>& tied_counts() const { return tied_counts_; }
  // The tied particles released so far, up to the last drift (Totals has them up to the last
  // kick). Collective.
  std::int64_t ties_released() const;

  // The penalty pairs' overlap at t = 0 (contact_pairs() order), as the first compute_forces() of a
  // new run found it: per pair, the slaves behind the other body's faces or the particles within
  // half a spacing of the other body's, and the deepest (setup_checks.hpp). Empty before that pass
  // and after a restart. Collective.
  std::vector<PairPenetration> initial_penetrations() const;

  // What limited the last decided step, each the smallest over all ranks (time_step.hpp).
  const StepLimits& step_limits() const { return step_limits_; }

  // Estimated stable time step of the current state (no relative motion), over all ranks: the
  // bound on the first step of a run (FE: a tenth of the rest-state limit), or with at_rest the step
  // the elements' limit allows at rest (hvi check). Not the decision (time_step.hpp).
  double estimate_time_step(bool at_rest = false) const;

 private:
  void restore(const std::string& checkpoint);
  void compute_forces_for_particles();
  void rebuild();
  bool total_lagrangian() const { return model_.sph.formulation == deck::Formulation::TotalLagrangian; }
  // Total-Lagrangian SPH (total_lagrangian.cpp, thesis 3.3.26-30).
  void rebuild_reference_list();
  double longest_bond() const;
  void compute_forces_total_lagrangian();
  void update_materials_total_lagrangian();
  void update_materials_for_particles();
  // The material update of owned row i over the last step with velocity gradient L and new
  // density; false when the result is not physical (rho <= 0, NaN).
  bool update_material_of_particle(std::size_t i, const double* L, double rho_new);
  // Throws NumericalError on every rank when any rank's update was not sound.
  void check_material_state(bool sound) const;
  void update_pair_activity();
  // KinematicsInput::solid: 1 per owned and ghost particle whose material has strength; empty when
  // this rank's particles are all of one kind.
  std::span<const std::uint8_t> solid_particles();
  // [sph] viscosity switch = "balsara": the factor of every owned particle from its L (particle_rates.hpp).
  bool viscosity_switched() const;
  void update_viscosity_switch();
  // The ghosts' copy of what the material update wrote and the force loop reads (both SPH forms).
  void bcast_material_state();
  // The coupling phase (coupling.cpp): walls, then penalty contact of FE surface nodes and SPH
  // particles with FE segments (segment_contact.hpp). Fills the coupling forces and the
  // coupling's stiffest frequency.
  void couple();
  void calc_wall_forces();
  void calc_segment_contact_forces();
  void calc_particle_contact_forces();
  // The tied particles' forces and masses onto their faces' nodes (ties.hpp).
  void transfer_tie_loads();
  // How the SPH lists treat each pair of bodies (route_pairs), and the particle penalty pairs.
  void setup_particle_pairs();
  bool routes_pairs() const { return !particle_pairs_.empty() || drops_pairs_; }
  // The limits this rank's pass at t^n puts on dt^{n+1/2}, then the decision (time_step.hpp).
  void decide_time_step();
  double calc_time_step_for_particles() const;
  // The longest kick the coming step can have: its forces' caps (friction) must hold over it.
  double longest_kick() const { return 0.5 * (clock_.dt_prev + step_bound(clock_.dt_prev, clock_.dt)); }
  // The point sets of the integrator (point_integrator.hpp).
  PointSet particle_points();
  // The particles' kick; with [sph] energy = "compatible" their internal energy then takes the work
  // of the pair forces at the kick's velocities (compatible_energy.cpp, sph/pair_work.hpp).
  void kick_particles(double first, double second, bool final, StepSums& sums);
  bool compatible_energy() const { return model_.sph.energy == deck::EnergyUpdate::Compatible; }
  // The energy floor of the error's scale (EnergyLedger::scale) and the energy prescribed
  // velocities will give (both from the initial model).
  void find_energy_scales();

  deck::Model model_;
  MPI_Comm comm_;
  int rank_ = 0;
  std::vector<material::MaterialModel> materials_;
  std::vector<double> wave_modulus_;  // per material, rho0 c_L^2
  sph::ParticleSet particles_;
  bool particles_present_ = false;  // any rank has particles: the SPH phases run
  std::unique_ptr<FemDomain> fem_;
  parallel::Decomposition decomposition_;
  sph::NeighbourList list_;
  double support_ = 2.0;
  double skin_ = 0.0;
  double halo_radius_ = 0.0;  // of the last rebuild
  bool rebuild_needed_ = true;
  bool repartition_needed_ = true;
  std::int64_t rebuilds_ = 0;

  Clock clock_;
  StepLimits step_limits_;
  EnergyLedger ledger_;
  Totals totals_;
  double energy_floor_ = 0.0;     // kEnergyFloorFraction x sum m c0^2 over the model
  double prescribed_energy_ = 0.0;  // sum 1/2 m v_set^2 over the prescribed velocity components
  contact::WallResult wall_;
  std::vector<double> wall_force_;      // [3 n_owned]
  std::unique_ptr<SegmentContact> contact_;  // null without a segment penalty pair
  // Particle penalty contact (contact/particle_contact.hpp): the candidate pairs, taken out of the
  // SPH lists at each rebuild; per body pair its route and its index in particle_pairs_.
  sph::NeighbourList contact_list_;
  std::vector<sph::PairRoute> pair_route_;
  std::vector<int> particle_pair_of_;
  std::vector<deck::ContactPair> particle_pairs_;
  bool drops_pairs_ = false;  // some pair of SPH bodies is "none"
  bool contact_caps_known_ = false;  // pair_contact_cap has been set (t = 0, or a checkpoint)
  // What the first coupling phase of a new run found (initial_penetrations()), on this rank.
  bool initial_contacts_recorded_ = false;
  bool restored_ = false;  // continued from a checkpoint
  std::vector<contact::ParticleOverlap> initial_particle_overlap_;  // particle_pairs_ order
  std::vector<PairPenetration> initial_segment_penetration_;        // contact_->pairs() order
  contact::ParticleContactResult particle_contact_;
  std::unique_ptr<TieCoupling> ties_;  // null without a tied pair
  std::vector<std::int64_t> tied_counts_;
  std::int64_t restored_ties_released_ = 0;  // from the checkpoint
  std::vector<std::uint8_t> tied_rows_;  // [n_owned] 1: tied (the integrator leaves it to its face)
  std::vector<double> particle_force_;   // [3 n_owned] scratch: the tied particles' forces
  std::vector<double> particle_contact_force_;  // [3 n_total] scratch
  std::vector<double> coupling_force_;  // [3 n_owned] on the particles: contact, from the coupling phase
  // Scratch of calc_segment_contact_forces.
  std::vector<contact::Slave> slaves_;
  std::vector<double> slave_depth_, slave_stick_;
  std::vector<contact::Segment> segments_;
  std::vector<std::int32_t> slave_rows_, corner_rows_;
  std::vector<double> slave_force_;
  std::vector<SegmentReaction> reactions_;
  std::vector<NodeContactTerm> contact_terms_;
  std::vector<double> velocity_at_step_;
  std::vector<double> gradient_scratch_;
  std::vector<std::uint8_t> pair_active_;  // empty while no particle nearby has failed
  std::vector<std::uint8_t> solid_;        // solid_particles()
  // Compatible energy: per listed pair at t^n, Pi_ab and the factor f of grad_a W_ab (particle_rates.hpp).
  std::vector<double> pair_viscosity_, pair_gradient_;
  std::vector<double> pair_work_;           // compatible energy: [2 n_total] J/kg of the two half kicks
  std::vector<double> zero_stress_;         // total-Lagrangian viscosity pass: no stress
};

}  // namespace hvi::driver
