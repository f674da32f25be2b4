#pragma once
// The validated model description a deck turns into (docs/deck.md). Plain structs, SI units, no physics:
// the parser fills and checks them, the solver layers read them. Every entry keeps the location of
// the table it came from so later layers can still point the user at the deck.
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hvi/core/error.hpp"

namespace hvi::deck {

using Vec3 = std::array<double, 3>;

// ---------------------------------------------------------------- run control
struct RunSettings {
  double end_time = 0.0;                 // required
  std::optional<double> cfl;             // default 0.3 (SPH) / 0.67 (FEM), see effective_cfl()
  std::optional<std::int64_t> max_steps; // absolute step number, counted from the original start
  double dt_min = 0.0;                   // 0: no lower bound
  // Blow-up guards (exit 3 with an emergency checkpoint, like LS-DYNA's DTMIN and ENDENG): the time
  // step falls below dt_min_ratio times the first step of the run, or the relative energy error of
  // history.csv passes energy_error_limit. 0 switches a guard off.
  double dt_min_ratio = 1e-3;
  double energy_error_limit = 0.5;
  double rebalance_threshold = 1.25;     // repartition when max/mean owned work exceeds this
  double progress_interval = 2.0;        // wall-clock seconds between progress lines
};

struct OutputSettings {
  std::string dir;                       // resolved: --out, else [output] dir, else out/<deck stem>
  double interval = 0.0;                 // 0: only the first and last field output
  double history_interval = 0.0;         // 0: one history row per step
  std::vector<std::string> fields;       // optional particle/element fields, names as docs/output.md
};

struct CheckpointSettings {
  std::optional<double> interval;        // simulated time between checkpoints; one is always written at the end
  // Wall-clock seconds between checkpoints (0: none), on rank 0's clock: the state an exception on
  // one rank loses (it ends the job with MPI_Abort, docs/reliability.md) is never older than this.
  double wall_interval = 3600.0;
  int keep = 2;                          // newest checkpoints kept on disk
};

// ---------------------------------------------------------------- discretisation settings
enum class KernelKind { CubicSpline, WendlandC2, QuinticSpline };
enum class Formulation { Symmetric, Fluid, TotalLagrangian };
enum class SmoothingUpdate { Divergence, Density, Constant };
// How the particles' internal energy advances (docs/deck.md [sph] energy): by each point's own stress
// power sigma : D / rho in the material update, or by the work of the pair forces at the velocities
// of the kick (sph/pair_work.hpp), which keeps kinetic plus internal energy to round-off.
enum class EnergyUpdate { Material, Compatible };

// Which limiter scales the artificial viscosity down away from compression.
enum class ViscositySwitch { None, Balsara };

struct ArtificialViscosity {
  double alpha = 1.0;
  double beta = 2.0;
  double eps = 0.01;
  ViscositySwitch limiter = ViscositySwitch::Balsara;
};

struct SphSettings {
  KernelKind kernel = KernelKind::CubicSpline;
  Formulation formulation = Formulation::Symmetric;
  double h_factor = 1.3;                 // h = h_factor * particle spacing at the start
  SmoothingUpdate h_update = SmoothingUpdate::Divergence;
  EnergyUpdate energy = EnergyUpdate::Material;
  ArtificialViscosity viscosity;
  // Kernel gradient correction (Randles-Libersky normalisation, thesis 3.3.3 (i)) in the symmetric
  // formulation: linear velocity fields give exact strain rates, also at free surfaces.
  bool gradient_correction = true;
  // Cut the pairs that look past a failed particle (truncated-cone criterion, thesis Fig. 3.9);
  // without it only the pairs of the failed particle itself are removed.
  bool failure_visibility = false;
  // A particle of a material without strength (gas, explosion products) whose density falls below
  // this fraction of its reference density has expanded into vacuum beyond what its few remaining
  // neighbours resolve: it leaves the interactions like a failed particle and flies on ballistically
  // (LS-DYNA deactivates such particles in the same spirit). 0: never.
  double vacuum_density_ratio = 0.0;
  double skin = 0.3;                     // neighbour-list skin as a fraction of the initial h
  double h_min_ratio = 0.2;              // h stays within [h_min_ratio, h_max_ratio] * initial h
  double h_max_ratio = 2.0;
};

enum class HourglassKind { Viscous, Stiffness };
// one_point: uniform-strain hexahedron + hourglass control; bbar: 2x2x2 points, mean dilatation;
// assumed_strain: one-point kinematics, its hourglass part resisted by the material at 2x2x2 points.
enum class ElementKind { OnePoint, BBar, AssumedStrain };
struct FemSettings {
  ElementKind element = ElementKind::OnePoint;
  HourglassKind hourglass = HourglassKind::Viscous;
  double hourglass_coefficient = 0.1;
  double bulk_linear = 0.06;
  double bulk_quadratic = 1.5;
  // Element erosion (thesis 3.2.5; fem/erosion.hpp): when the material has failed, above a mean
  // equivalent plastic strain, below a critical element time step (s, before the CFL factor).
  bool erode_failed = true;
  double erosion_plastic_strain = HUGE_VAL;
  double erosion_time_step = 0.0;
};

// ---------------------------------------------------------------- materials
enum class EosKind { Linear, IdealGas, MieGruneisen, Jwl };
struct EosParams {
  EosKind kind = EosKind::Linear;
  double bulk_modulus = 0.0;             // linear
  double gamma = 1.4;                    // ideal_gas: p = (gamma - 1) rho e
  double c0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, gamma0 = 0.0, a = 0.0;  // mie_gruneisen (2.4.12)
  // jwl (4.1.27): A, B, E0 in Pa, E0 the detonation energy per unit initial volume (also the initial
  // internal energy of the explosive), R1, R2, omega dimensionless.
  double jwl_A = 0.0, jwl_B = 0.0, R1 = 0.0, R2 = 0.0, omega = 0.0, E0 = 0.0;
  SourceLocation where;
};

// Programmed high-explosive burn (thesis 4.1.3, LS-DYNA *MAT_HIGH_EXPLOSIVE_BURN): the pressure is
// F p_EOS with the burn fraction F from the lighting time (programmed), from the volumetric
// compression (beta burn), or the larger of the two.
enum class BurnMode { Both, Programmed, Compression };
struct ExplosiveParams {
  bool present = false;
  double detonation_velocity = 0.0;      // m/s
  double cj_pressure = 0.0;              // Pa
  BurnMode burn = BurnMode::Both;
  SourceLocation where;
};

enum class StrengthKind { None, Elastic, LinearHardening, JohnsonCook, CowperSymonds, RusinekKlepaczko };
struct StrengthParams {
  StrengthKind kind = StrengthKind::None;
  double yield_stress = 0.0;             // linear_hardening
  double tangent_modulus = 0.0;          // linear_hardening: slope of the uniaxial stress-strain curve
  // johnson_cook (4.1.1-4.1.3) and cowper_symonds (4.1.5-4.1.6): q = (A + B eps_p^n) R(rate) (1 - T*^m)
  // with R = 1 + C ln(rate / strain_rate_ref) (JC) or 1 + (rate / C)^(1/p) (CS, C in 1/s).
  double A = 0.0, B = 0.0, n = 1.0, C = 0.0, m = 1.0, p = 1.0;
  double T_melt = 0.0, T_room = 293.0, strain_rate_ref = 1.0;
  // rusinek_klepaczko (4.1.7-4.1.13): internal stress B0 (eps0 + eps_p)^n(rate, T) with modulus
  // B(rate, T), effective stress sigma0_star [...]^m_rk, modulus E(T)/E0 (E0 = youngs_modulus).
  double rk_B0 = 0.0, rk_n0 = 0.0, rk_eps0 = 0.0, rk_D1 = 0.0, rk_nu = 0.0, rk_sigma0_star = 0.0, rk_m = 1.0,
         rk_D2 = 0.0, rk_theta_star = 0.0, rk_rate_max = 1e7, rk_rate_min = 1e-5;
  SourceLocation where;
};

struct ThermalParams {
  double specific_heat = 0.0;            // J/(kg K); 0: temperature stays at room temperature
  double taylor_quinney = 0.9;           // fraction of plastic work turned into heat
  double room_temperature = 293.0;       // K
};

// Damage models (thesis 4.1.2) and the modifications of 6.3.4 (docs/deck.md [damage]).
enum class DamageKind { None, JohnsonCook, Lemaitre, Rittel, CockcroftLatham, HosfordCoulomb };
struct DamageParams {
  DamageKind kind = DamageKind::None;
  double D1 = 0.0, D2 = 0.0, D3 = 0.0, D4 = 0.0, D5 = 0.0;   // johnson_cook (4.1.15)
  // johnson_cook: references of rate* = rate / strain_rate_ref and T* = (T - T_room) / (T_melt - T_room).
  // Unset: the strength law's (rate: johnson_cook; temperatures: johnson_cook, cowper_symonds,
  // rusinek_klepaczko; see damage_johnson_cook.cpp).
  std::optional<double> strain_rate_ref, T_melt, T_room;
  // johnson_cook: eps_f is at least this (LS-DYNA's EFMIN); 0: no bound, an eps_f <= 0 fails at once.
  double minimum_failure_strain = 0.0;
  // johnson_cook, hosford_coulomb: the failure strain regularised by the point's size h (crack band,
  // docs/deck.md [damage]): eps_f(h) = eps_loc + (eps_f - eps_loc) regularisation_length / h where
  // eps_f > eps_loc = localisation_strain. regularisation_length 0: no regularisation.
  double regularisation_length = 0.0;    // h_ref (m), the size the constants hold at
  double localisation_strain = 0.0;      // eps_loc, the strain at which the band forms
  double critical_damage = 1.0;          // D_c: failure at D >= D_c (Lemaitre's D_c; 1 for the others)
  double S = 0.0, t = 1.0;               // lemaitre (4.1.16-17): S in Pa
  double critical_strain = 0.0, fracture_energy = 0.0, b = 1.0;  // rittel (4.1.18-21): alpha, W_frac (J/m^3), b
  double critical_work = 0.0;            // cockcroft_latham (4.1.22): W_c in Pa
  // hosford_coulomb (4.1.23-26, deck keys a, b, c, n): Hosford exponent a, failure strain b in uniaxial
  // tension, friction coefficient c, transformation exponent n.
  double hc_a = 1.0, hc_b = 1.0, hc_c = 0.0, hc_n = 1.0;
  std::optional<double> triaxiality_cutoff;   // no damage below this triaxiality (6.3.4)
  double threshold_strain = 0.0;         // no damage below this plastic strain (6.3.4)
  double coupling = 0.0;                 // c in C_D = 1 - D^(1/c) (2.3.27); 0: uncoupled
  double initial_max = 0.0;              // D0 = initial_max rand^2 (6.3.1)
  double initial_length = 0.0;           // grain size of rand (m); 0: one rand per point, from its id
  std::uint64_t initial_seed = 0;        // which realisation of the random D0
  std::optional<double> spall_pressure;  // fail when p falls below this (negative, tension)
  SourceLocation where;
};

struct Material {
  std::string name;
  double density = 0.0;                  // reference density rho0
  // Elastic constants, resolved by the parser: shear modulus always set when strength != none;
  // youngs_modulus / poisson_ratio set when they were given (or could be derived).
  double shear_modulus = 0.0;
  std::optional<double> youngs_modulus;
  std::optional<double> poisson_ratio;
  EosParams eos;
  StrengthParams strength;
  ThermalParams thermal;
  DamageParams damage;
  ExplosiveParams explosive;
  SourceLocation where;                  // the material table (or the included file)
  std::string file;                      // the file the material's keys came from
};

// ---------------------------------------------------------------- geometry
enum class ShapeKind { Box, Cylinder, Sphere, Revolved, PlateWithHole, PerforatedPlate, MeshFile, ParticleFile };
enum class MeshFormat { Gmsh, LsDyna };  // mesh_file: Gmsh .msh 4.1 ASCII, LS-DYNA keyword
// The bias of an FE body's box mesh (thesis 4.4.2), axis by axis: the element edge is the body's
// spacing at center[c] and grows by about ratio[c] per element towards both ends of the box
// (hex_mesh_generators.hpp); ratio 1 leaves that axis uniform.
inline constexpr double kMaxBoxGradingRatio = 2.0;
struct BoxGrading {
  Vec3 center{0, 0, 0};                  // inside the box (on a face for a symmetric part model)
  Vec3 ratio{1, 1, 1};                   // each in [1, kMaxBoxGradingRatio]
};
struct Shape {
  ShapeKind kind = ShapeKind::Box;
  Vec3 min{0, 0, 0}, max{0, 0, 0};       // box
  std::optional<BoxGrading> grading;     // box of an FE body; none: the uniform mesh
  double radius = 0.0;                   // cylinder, sphere
  double inner_radius = 0.0;             // cylinder: a tube when > 0
  double length = 0.0;                   // cylinder
  Vec3 base{0, 0, 0};                    // cylinder, revolved: centre of the start face / profile origin
  Vec3 axis{0, 0, 1};                    // cylinder, revolved: unit vector (normalised by the parser);
                                         // plate_with_hole: the plate's unit normal
  Vec3 center{0, 0, 0};                  // sphere; plate_with_hole: centre of the plate (mid-thickness)
  std::vector<std::array<double, 2>> profile;  // revolved: (axial position, radius), axial increasing
  // plate_with_hole (thesis 4.4.2): a plate of in-plane size[0] x size[1] (along e1, e2 of the axis
  // frame of the normal, axis_frame.hpp) and `thickness`, with a central hole of `hole_radius`.
  std::array<double, 2> size{0, 0};
  double thickness = 0.0;
  double hole_radius = 0.0;
  double bias = 1.1;                     // ratio of neighbouring element depths along a radial line
  std::optional<int> radial_elements;    // elements along each radial line (instead of bias)
  std::optional<int> layers;             // elements through the thickness (default thickness / spacing)
  // perforated_plate: holes[0] x holes[1] holes of hole_radius on a square pattern of `pitch`; the
  // plate is holes[c] x pitch across (size, set by the parser), centred on `center`, normal `axis`.
  std::array<int, 2> holes{0, 0};
  double pitch = 0.0;
  // mesh_file: a hexahedral mesh made elsewhere (path resolved against the deck's folder).
  std::string mesh_file;
  double mesh_scale = 1.0;               // mesh_file: the file's coordinates times this are metres
  MeshFormat mesh_format = MeshFormat::Gmsh;
  // particle_file: an SPH body's particles from a CSV file "x,y,z,volume" (path resolved against the
  // deck's folder), its lengths times mesh_scale are metres (hvi convert writes them for
  // *ELEMENT_SPH).
  std::string particle_file;
  SourceLocation where;
};

enum class Method { Sph, Fem };
enum class Distribution { Lattice, Cylindrical };

struct Body {
  std::string name;
  int material = -1;                     // index into Model::materials
  Method method = Method::Sph;
  double spacing = 0.0;                  // particle spacing / element edge length
  Shape shape;
  Distribution distribution = Distribution::Lattice;
  Vec3 velocity{0, 0, 0};
  std::optional<ElementKind> element;    // FE bodies: this body's hexahedron; none: [fem] element
  // FE bodies: this body's hourglass control (LS-DYNA's HGID per part); none: [fem] hourglass's.
  std::optional<HourglassKind> hourglass;
  std::optional<double> hourglass_coefficient;
  SourceLocation where;
};

// A hybrid plate (thesis 4.4.2, [[body]] shape kind "hybrid_plate"): one deck entry expanded into an
// SPH core (a cylinder of core_radius through the plate, body "<name>_core") and an FE ring
// around it (the plate_with_hole bias mesh, "<name>_ring"), tied together ([[contact]] kind tied).
// Entries that name the plate apply to both parts (boundaries, initial conditions, contact) or to
// its core (fragments, metrics target).
struct HybridPlate {
  std::string name;
  int core = -1, ring = -1;              // body indices
  SourceLocation where;
};

// ---------------------------------------------------------------- boundary and initial conditions
struct Wall {
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 0, 1};                  // unit, points into the allowed half-space
  double friction = 0.0;                 // Coulomb coefficient
  double penalty = 1.0;                  // penalty stiffness scale (1: wave-speed stiffness of a particle)
  // Items behind the wall at t = 0 are an error (driver/setup_checks.hpp) unless the deck says so.
  bool allow_initial_penetration = false;
  SourceLocation where;
};

// How two bodies meet (docs/deck.md [[contact]], thesis 4.2-4.3). Every pair of different bodies has
// an entry; the parser resolves the defaults:
//   penalty: with an FE body, node-to-segment contact (symmetric; particle-to-segment for an SPH
//            body; thesis 4.2.2, LS-DYNA SOFT=2); between two SPH bodies, particle pairs within the
//            contact distance pushed apart by a spring-dashpot (thesis 4.2.9-4.2.10). The default
//            for any pair with an FE body, and for two SPH bodies of solids (materials with
//            strength, not explosives).
//   kernel:  two SPH bodies interact through the SPH sums, as one body would (no release, thesis
//            4.2.2): the default when one of them is a fluid or an explosive, so detonation
//            products still push what they touch.
//   tied:    an SPH body's particles near an FE body's surface are tied to its segments with their
//            offset (thesis 4.3; driver/ties.hpp).
//   none:    the two bodies do not interact.
// An entry naming one FE body alone is its self-contact (penalty, off unless asked for).
enum class ContactKind { Penalty, Kernel, Tied, None };
// What an SPH pair's contact distance is measured in: the particles' mean spacing (the particle
// size, LS-DYNA's SRAD < 0) or their mean smoothing length (SRAD > 0).
enum class DistanceBasis { Spacing, SmoothingLength };
struct ContactPair {
  int first = -1, second = -1;           // body indices, first <= second
  ContactKind kind = ContactKind::Penalty;
  bool particles_only = false;           // both bodies are SPH bodies (resolved by the parser)
  double penalty_scale = 1.0;            // f_sf of 4.2.8 (segments); PFACT of 4.2.9 (particle pairs)
  double damping = 0.0;                  // viscous damping, fraction of critical (4.2.12)
  double friction = 0.0;                 // Coulomb coefficient (static = dynamic)
  // Particle pairs: in contact when closer than contact_distance x (s_a + s_b)/2 (or x (h_a + h_b)/2),
  // or than they were at t = 0 (contact/particle_contact.hpp).
  double contact_distance = 1.5;
  DistanceBasis distance_basis = DistanceBasis::Spacing;
  // Tied: a particle within this distance of the FE surface is tied (none: its own spacing).
  std::optional<double> tie_tolerance;
  // Penalty pairs: the bodies overlapping at t = 0 is an error (driver/setup_checks.hpp) unless
  // the deck says it is intended.
  bool allow_initial_penetration = false;
  SourceLocation where;                  // of the [[contact]] entry; empty for a default pair

  bool segment_penalty() const { return kind == ContactKind::Penalty && !particles_only; }
  bool particle_penalty() const { return kind == ContactKind::Penalty && particles_only; }
};

struct Boundary {
  int body = -1;
  std::optional<Shape> region;           // items whose initial position is inside; none: every item
  std::array<bool, 3> fix{false, false, false};
  Vec3 velocity{0, 0, 0};                // value of the fixed components
  SourceLocation where;
};

// Lighting of an explosive body (docs/deck.md [[detonation]]): the burn front leaves `point` at `time` and
// runs at the explosive's detonation velocity.
struct Detonation {
  int body = -1;
  Vec3 point{0, 0, 0};
  double time = 0.0;
  SourceLocation where;
};

struct Initial {
  int body = -1;
  std::optional<Shape> region;
  std::optional<double> internal_energy; // J in total, shared by mass among the items inside
  std::optional<Vec3> velocity;          // overrides the body's velocity inside the region
  // A spin: omega x (x - center) is added to the velocity of the items inside (rad/s, m).
  std::optional<Vec3> angular_velocity;
  Vec3 center{0, 0, 0};
  SourceLocation where;

  // The velocity this entry gives an item at x whose velocity is v (when it is inside the region).
  Vec3 velocity_at(const double* x, const Vec3& v) const {
    Vec3 out = velocity.value_or(v);
    if (angular_velocity) {
      const Vec3& w = *angular_velocity;
      const double r[3] = {x[0] - center[0], x[1] - center[1], x[2] - center[2]};
      out[0] += w[1] * r[2] - w[2] * r[1];
      out[1] += w[2] * r[0] - w[0] * r[2];
      out[2] += w[0] * r[1] - w[1] * r[0];
    }
    return out;
  }
};

// ---------------------------------------------------------------- analysis
// Fragment detection at every field output (docs/deck.md [fragments], thesis 4.5).
enum class FragmentMethod { Connectivity, Dbscan };
struct FragmentSettings {
  FragmentMethod method = FragmentMethod::Connectivity;
  std::optional<double> eps;             // link distance; none: 1.2 x the median smoothing length
  int min_points = 4;                    // dbscan
  int dust = 2;                          // clusters of fewer particles are dust (fragment 0)
  bool skip_failed = true;               // failed particles take part in no link
  std::vector<int> bodies;               // the bodies clustered; resolved: never empty
  SourceLocation where;
};

// Impact metrics at the end of a run (docs/deck.md [metrics], thesis 7.2 and 8.1.5).
struct MetricsSettings {
  int impactor = -1;                     // body index, -1: none
  int target = -1;                       // body index, -1: none
  // Unit impact direction: given, or resolved from the impactor's initial velocity; set whenever
  // an impactor or a target is.
  std::optional<Vec3> direction;
  SourceLocation where;
};

// ---------------------------------------------------------------- the whole deck
struct Model {
  std::string title;
  RunSettings run;
  OutputSettings output;
  CheckpointSettings checkpoint;
  SphSettings sph;
  FemSettings fem;
  std::vector<Material> materials;
  std::vector<Body> bodies;
  std::vector<HybridPlate> hybrids;      // the hybrid plates the bodies came from
  std::vector<Wall> walls;
  std::vector<ContactPair> contacts;     // resolved: every pair of bodies (and self-contacts), in
                                         // (first, second) order
  std::vector<Boundary> boundaries;
  std::vector<Initial> initials;
  std::vector<Detonation> detonations;
  std::optional<FragmentSettings> fragments;
  MetricsSettings metrics;

  std::string deck_path;                 // as given on the command line
  // Every file the deck read (the deck itself first, then includes), path -> text. Checkpoints
  // store it, so a restart rebuilds the exact same model.
  std::vector<std::pair<std::string, std::string>> sources;

  // The CFL factors of particles and of elements: [run] cfl for both when given, else docs/deck.md's
  // defaults (0.3 SPH, 0.67 FEM: the element step 3.2.17 is already the exact stability limit of
  // an element, the particle estimate is not).
  double effective_cfl() const { return run.cfl.value_or(0.3); }
  double fem_cfl() const { return run.cfl.value_or(0.67); }
  // The hexahedron of an FE body: its own `element`, else [fem] element.
  ElementKind element_of(const Body& body) const { return body.element.value_or(fem.element); }
  // The [fem] settings with an FE body's own hourglass control, where it gives one.
  FemSettings fem_of(const Body& body) const {
    FemSettings settings = fem;
    settings.element = element_of(body);
    settings.hourglass = body.hourglass.value_or(fem.hourglass);
    settings.hourglass_coefficient = body.hourglass_coefficient.value_or(fem.hourglass_coefficient);
    return settings;
  }
};

}  // namespace hvi::deck
