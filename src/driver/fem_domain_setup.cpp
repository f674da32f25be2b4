// FemDomain: the meshes of a new run, or of a checkpoint, distributed over the ranks (fem_domain.hpp).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "hvi/core/error.hpp"
#include "hvi/driver/fem_domain.hpp"
#include "hvi/fem/element_setup.hpp"
#include "hvi/fem/hex_geometry.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"
#include "hvi/geometry/particles_from_shape.hpp"
#include "hvi/io/h5file.hpp"
#include "hvi/io/checkpoint.hpp"
#include "hvi/material/eos.hpp"
#include "hvi/material/explosive_burn.hpp"
#include "hvi/material/material_point.hpp"
#include "hvi/parallel/element_partition.hpp"
#include "hvi/parallel/item_exchange.hpp"
#include "hvi/parallel/row_exchange.hpp"

namespace hvi::driver {

namespace {

constexpr double kFirstStepFraction = 0.1;

std::vector<deck::FemSettings> settings_per_body(const deck::Model& model) {
  std::vector<deck::FemSettings> settings;
  for (const deck::Body& body : model.bodies) settings.push_back(model.fem_of(body));
  return settings;
}

// The element set stores 8 material points per element when any FE body has B-bar or assumed-strain
// elements (its one-point elements then keep theirs in all 8, element_forces.hpp).
fem::ElementFormulation formulation_of(const deck::Model& model) {
  const bool eight = std::any_of(model.bodies.begin(), model.bodies.end(), [&](const deck::Body& body) {
    return body.method == deck::Method::Fem && model.element_of(body) != deck::ElementKind::OnePoint;
  });
  return eight ? fem::ElementFormulation::EightPoint : fem::ElementFormulation::OnePoint;
}

// The sum of every rank's (id, value) terms, added in id order: the same bits on any partition
// (a reduction would group them by rank). Collective; for setup-time sums (all terms go to rank 0).
struct IdTerm {
  std::uint64_t id;
  double value;
};
double sum_in_id_order(const std::vector<IdTerm>& terms, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<std::vector<IdTerm>> outgoing(size);
  outgoing[0] = terms;
  std::vector<IdTerm> all = parallel::exchange_items(outgoing, comm);
  std::sort(all.begin(), all.end(), [](const IdTerm& a, const IdTerm& b) { return a.id < b.id; });
  double sum = 0.0;
  for (const IdTerm& term : all) sum += term.value;
  MPI_Bcast(&sum, 1, MPI_DOUBLE, 0, comm);
  return sum;
}

// Rows sorted by global id, so that every rank count numbers its rows (and sums its forces) in
// the same order.
void sort_by_id(FieldTable& table, int id_column) {
  const auto id = table.get<std::uint64_t>(id_column);
  std::vector<std::int32_t> order(table.rows());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return id[a] < id[b]; });
  table.permute(order);
}

}  // namespace

FemDomain::FemDomain(const deck::Model& model, std::span<const material::MaterialModel> materials, MPI_Comm comm)
    : model_(model), materials_(materials), comm_(comm), cfl_(model.fem_cfl()),
      body_settings_(settings_per_body(model)), elements_(formulation_of(model)) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  // Every rank builds the whole mesh: generation is deterministic, and the partition needs the
  // global element graph anyway (memory O(mesh) per rank at setup, freed afterwards).
  Topology topology;
  std::vector<double> position;
  std::vector<std::int32_t> node_body, element_body;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const deck::Body& body = model.bodies[b];
    if (body.method != deck::Method::Fem) continue;
    const geometry::HexMesh mesh = geometry::generate_hex_mesh(body);
    const std::int64_t first_node = topology.n_nodes;
    for (const geometry::Vec3& x : mesh.node) {
      position.insert(position.end(), x.begin(), x.end());
      node_body.push_back(static_cast<std::int32_t>(b));
    }
    for (const geometry::HexNodes& element : mesh.element) {
      for (const geometry::NodeIndex n : element) topology.connectivity.push_back(first_node + n);
      element_body.push_back(static_cast<std::int32_t>(b));
    }
    topology.n_nodes += static_cast<std::int64_t>(mesh.node.size());
  }
  partition(topology);

  // This rank's elements and nodes, in id order.
  const std::size_t n_elements = element_body.size();
  std::size_t owned_elements = 0, owned_nodes = 0;
  for (std::size_t e = 0; e < n_elements; ++e) owned_elements += topology.element_rank[e] == rank_;
  for (const std::int32_t owner : topology.node_owner) owned_nodes += owner == rank_;
  elements_.table.resize(owned_elements);
  elements_.n_owned = owned_elements;
  {
    auto id = elements_.id();
    auto body = elements_.i32(elements_.col.body), material = elements_.i32(elements_.col.material);
    auto conn = elements_.connectivity();
    std::size_t i = 0;
    for (std::size_t e = 0; e < n_elements; ++e) {
      if (topology.element_rank[e] != rank_) continue;
      id[i] = e;
      body[i] = element_body[e];
      material[i] = model.bodies[element_body[e]].material;
      std::copy_n(&topology.connectivity[8 * e], 8, &conn[8 * i]);
      ++i;
    }
  }
  nodes_.table.resize(owned_nodes);
  nodes_.n_owned = owned_nodes;
  {
    const fem::NodeColumns& col = nodes_.col;
    auto id = nodes_.id();
    auto body = nodes_.i32(col.body), material = nodes_.i32(col.material);
    auto x = nodes_.f64(col.position), x0 = nodes_.f64(col.initial_position), v = nodes_.f64(col.velocity);
    std::size_t i = 0;
    for (std::int64_t n = 0; n < topology.n_nodes; ++n) {
      if (topology.node_owner[n] != rank_) continue;
      const deck::Body& b = model.bodies[node_body[n]];
      id[i] = static_cast<std::uint64_t>(n);
      body[i] = node_body[n];
      material[i] = b.material;
      for (int c = 0; c < 3; ++c) {
        x[3 * i + c] = x0[3 * i + c] = position[3 * n + c];
        v[3 * i + c] = b.velocity[c];
      }
      ++i;
    }
  }
  build_halo(topology);

  const std::size_t inverted = fem::initialize_elements(elements_, nodes_.f64(nodes_.col.position), materials_);
  long long local_inverted = static_cast<long long>(inverted), any_inverted = 0;
  MPI_Allreduce(&local_inverted, &any_inverted, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  if (any_inverted > 0)
    throw InputError("the hexahedral mesh has " + std::to_string(any_inverted) + " elements of non-positive volume");
  // Explosive elements are lit at their centroid (thesis 4.1.3 programmed burn).
  {
    const auto x = nodes_.f64(nodes_.col.position);
    const auto body = elements_.i32(elements_.col.body), material = elements_.i32(elements_.col.material);
    auto lighting = elements_.f64(elements_.col.lighting_time);
    for (std::size_t e = 0; e < elements_.n_owned; ++e) {
      const material::MaterialModel& m = materials_[material[e]];
      if (!m.is_explosive()) continue;
      const fem::HexVectors c = fem::element_corners(elements_, x, e);
      double centroid[3] = {0, 0, 0};
      for (int I = 0; I < 8; ++I) {
        centroid[0] += c.x[I] / 8;
        centroid[1] += c.y[I] / 8;
        centroid[2] += c.z[I] / 8;
      }
      lighting[e] = material::lighting_time(model.detonations, body[e], centroid, m.explosive.detonation_velocity);
    }
  }
  assemble_masses();
  setup_surface(topology);
  apply_initial_conditions(model);
  apply_constraints(model);
  halo_.bcast(nodes_.table, {nodes_.col.velocity, nodes_.col.fix_mask, nodes_.col.fix_velocity});
  estimate_initial_time_step();
  count_globals();
}

FemDomain::FemDomain(const deck::Model& model, std::span<const material::MaterialModel> materials, MPI_Comm comm,
                     const std::string& checkpoint)
    : model_(model), materials_(materials), comm_(comm), cfl_(model.fem_cfl()),
      body_settings_(settings_per_body(model)), elements_(formulation_of(model)) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  Topology topology;
  {
    // The global topology: every rank reads the whole connectivity (global node ids) and ids.
    const io::H5File file = io::H5File::open_read(checkpoint, comm_);
    const std::int64_t n = file.rows("/mesh_elements/id");
    const std::vector<std::uint64_t> id = file.read_rows<std::uint64_t>("/mesh_elements/id", 0, n);
    const std::vector<std::int64_t> conn = file.read_rows<std::int64_t>("/mesh_elements/connectivity", 0, n);
    topology.connectivity.resize(conn.size());
    for (std::int64_t r = 0; r < n; ++r)
      std::copy_n(&conn[8 * r], 8, &topology.connectivity[8 * id[r]]);
    for (const std::int64_t node : conn) topology.n_nodes = std::max(topology.n_nodes, node + 1);
  }
  partition(topology);

  // A block of rows each, then every row to its owner (elements: METIS, nodes: lowest element rank).
  std::size_t n = 0;
  io::read_checkpoint_rows(checkpoint, comm_, elements_.table, n, "mesh_elements");
  {
    const auto id = elements_.id();
    std::vector<std::int32_t> destination(n);
    for (std::size_t i = 0; i < n; ++i) destination[i] = topology.element_rank[id[i]];
    parallel::migrate_rows(elements_.table, n, destination, comm_);
  }
  sort_by_id(elements_.table, elements_.col.id);
  elements_.n_owned = elements_.table.rows();
  io::read_checkpoint_rows(checkpoint, comm_, nodes_.table, n, "mesh_nodes");
  {
    const auto id = nodes_.id();
    std::vector<std::int32_t> destination(n);
    for (std::size_t i = 0; i < n; ++i) destination[i] = topology.node_owner[id[i]];
    parallel::migrate_rows(nodes_.table, n, destination, comm_);
  }
  sort_by_id(nodes_.table, nodes_.col.id);
  nodes_.n_owned = nodes_.table.rows();
  build_halo(topology);
  setup_surface(topology);
  // The step after the checkpoint is already in its clock; the pass at its time sets the next one.
  element_time_step_ = HUGE_VAL;
  count_globals();
}

void FemDomain::partition(Topology& topology) {
  topology.element_rank = parallel::partition_elements(topology.connectivity, topology.n_nodes, comm_);
  topology.node_owner = parallel::node_owners(topology.connectivity, topology.element_rank, topology.n_nodes);
  element_owner_ = topology.element_rank;  // ties find their segment's rank from it
}

void FemDomain::build_halo(const Topology& topology) {
  // Global id -> owned row, then the ranks that need each owned node as a ghost: the ranks of the
  // other elements that hold it.
  std::vector<std::int64_t> row_of(static_cast<std::size_t>(topology.n_nodes), -1);
  const auto id = nodes_.id();
  for (std::size_t i = 0; i < nodes_.n_owned; ++i) row_of[id[i]] = static_cast<std::int64_t>(i);
  std::vector<parallel::SendEntry> entries;
  const std::size_t n_elements = topology.element_rank.size();
  for (std::size_t e = 0; e < n_elements; ++e) {
    const std::int32_t r = topology.element_rank[e];
    if (r == rank_) continue;
    for (int I = 0; I < 8; ++I) {
      const std::int64_t node = topology.connectivity[8 * e + I];
      if (topology.node_owner[node] == rank_)
        entries.push_back({static_cast<std::int32_t>(row_of[node]), r});
    }
  }
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.rank != b.rank ? a.rank < b.rank : a.row < b.row; });
  entries.erase(std::unique(entries.begin(), entries.end(),
                            [](const auto& a, const auto& b) { return a.rank == b.rank && a.row == b.row; }),
                entries.end());
  halo_.build(nodes_.table, nodes_.n_owned, entries, comm_);
  corner_sum_.build(topology.connectivity, topology.element_rank, topology.node_owner, comm_);

  const auto all_id = nodes_.id();
  for (std::size_t i = nodes_.n_owned; i < nodes_.n_total(); ++i) row_of[all_id[i]] = static_cast<std::int64_t>(i);
  auto conn = elements_.connectivity();
  for (std::int64_t& node : conn) {
    if (row_of[node] < 0) throw std::logic_error("FemDomain: an element node is neither owned nor a ghost");
    node = row_of[node];
  }

  // Field outputs hold the owned nodes of every rank in rank order; ghosts learn their row from
  // their owner (the distribution never changes during a run).
  auto rows = nodes_.table.get<std::int64_t>(nodes_.col.file_row);
  const std::int64_t first = io::exclusive_row_offset(static_cast<std::int64_t>(nodes_.n_owned), comm_);
  for (std::size_t i = 0; i < nodes_.n_owned; ++i) rows[i] = first + static_cast<std::int64_t>(i);
  halo_.bcast(nodes_.table, {nodes_.col.file_row});
  node_file_row_.assign(rows.begin(), rows.end());
}

void FemDomain::assemble_masses() {
  // Summed in element id order: the same bits on any partition.
  std::vector<double> interface_mass(corner_sum_.interface_corners());
  auto mass = nodes_.f64(nodes_.col.mass);
  std::fill(mass.begin(), mass.end(), 0.0);
  fem::calc_lumped_mass_for_nodes(elements_, mass, corner_sum_.corner_slots(), interface_mass);
  corner_sum_.finish(interface_mass, 1, mass.first(nodes_.n_owned));
  halo_.bcast(nodes_.table, {nodes_.col.mass});
}

void FemDomain::apply_initial_conditions(const deck::Model& model) {
  // Energy goes to the elements whose centroid is inside the region, shared by mass; a velocity to
  // the nodes inside it (docs/deck.md [[initial]]).
  const auto x0 = nodes_.f64(nodes_.col.initial_position);
  const auto node_body = nodes_.i32(nodes_.col.body);
  const auto element_body = elements_.i32(elements_.col.body);
  const auto mass = elements_.f64(elements_.col.mass);
  auto v = nodes_.f64(nodes_.col.velocity);
  auto e = elements_.f64(elements_.col.internal_energy);
  const int P = elements_.points();
  std::vector<double> centroid(3 * elements_.n_owned, 0.0);
  for (std::size_t i = 0; i < elements_.n_owned; ++i) {
    const fem::HexVectors c = fem::element_corners(elements_, x0, i);
    for (int I = 0; I < 8; ++I) {
      centroid[3 * i] += c.x[I] / 8;
      centroid[3 * i + 1] += c.y[I] / 8;
      centroid[3 * i + 2] += c.z[I] / 8;
    }
  }
  std::vector<std::uint8_t> heated(elements_.n_owned, 0);
  for (const deck::Initial& init : model.initials) {
    if (init.velocity || init.angular_velocity)
      for (std::size_t n = 0; n < nodes_.n_owned; ++n)
        if (node_body[n] == init.body && geometry::in_region(init.region, &x0[3 * n])) {
          const deck::Vec3 now = init.velocity_at(&x0[3 * n], {v[3 * n], v[3 * n + 1], v[3 * n + 2]});
          for (int c = 0; c < 3; ++c) v[3 * n + c] = now[c];
        }
    if (!init.internal_energy) continue;
    std::vector<IdTerm> inside;  // (element id, mass)
    const auto id = elements_.id();
    for (std::size_t i = 0; i < elements_.n_owned; ++i)
      if (element_body[i] == init.body && geometry::in_region(init.region, &centroid[3 * i])) inside.push_back({id[i], mass[i]});
    const double region_mass = sum_in_id_order(inside, comm_);
    if (!(region_mass > 0.0)) continue;
    for (std::size_t i = 0; i < elements_.n_owned; ++i) {
      if (element_body[i] != init.body || !geometry::in_region(init.region, &centroid[3 * i])) continue;
      for (int g = 0; g < P; ++g) e[P * i + g] += *init.internal_energy / region_mass;
      heated[i] = 1;
    }
  }
  // The pressure and sound speed of the heated state.
  const auto material = elements_.i32(elements_.col.material);
  const auto rho = elements_.f64(elements_.col.density);
  auto p = elements_.f64(elements_.col.pressure), c = elements_.f64(elements_.col.sound_speed);
  for (std::size_t i = 0; i < elements_.n_owned; ++i) {
    if (!heated[i]) continue;
    const material::MaterialModel& m = materials_[material[i]];
    for (int g = 0; g < P; ++g)
      p[P * i + g] = m.is_explosive() ? 0.0 : material::eos_pressure(m.eos, rho[P * i + g], e[P * i + g]);
    c[i] = material::longitudinal_sound_speed(m, rho[P * i], e[P * i]);
  }
}

void FemDomain::apply_constraints(const deck::Model& model) {
  const fem::NodeColumns& col = nodes_.col;
  const auto x0 = nodes_.f64(col.initial_position);
  const auto body = nodes_.i32(col.body);
  auto mask = nodes_.u8(col.fix_mask);
  auto fixed_v = nodes_.f64(col.fix_velocity);
  auto v = nodes_.f64(col.velocity);
  for (const deck::Boundary& bc : model.boundaries)
    for (std::size_t n = 0; n < nodes_.n_owned; ++n) {
      if (body[n] != bc.body || !geometry::in_region(bc.region, &x0[3 * n])) continue;
      for (int c = 0; c < 3; ++c) {
        if (!bc.fix[c]) continue;
        mask[n] |= static_cast<std::uint8_t>(1u << c);
        fixed_v[3 * n + c] = v[3 * n + c] = bc.velocity[c];
      }
    }
}

void FemDomain::estimate_initial_time_step() {
  // The element step (3.2.16) at rest, L_e / c, times kFirstStepFraction: at rest it misses the
  // bulk viscosity (3.2.17) of the elements that the first steps will compress, and a first step at
  // the full limit loses percents of the energy when a blast or an impact starts from rest (Sedov:
  // 6 % at cfl 0.67, 1 % with this fraction). The step then grows by at most 20 % a step.
  const auto x = nodes_.f64(nodes_.col.position);
  const auto volume = elements_.f64(elements_.col.volume), c = elements_.f64(elements_.col.sound_speed);
  element_time_step_ = HUGE_VAL;
  for (std::size_t e = 0; e < elements_.n_owned; ++e) {
    const double length = fem::characteristic_length(fem::element_corners(elements_, x, e), volume[e]);
    if (c[e] > 0.0) rest_time_step_ = std::min(rest_time_step_, length / c[e]);
  }
  element_time_step_ = kFirstStepFraction * rest_time_step_;
}

void FemDomain::count_globals() {
  long long local[2] = {static_cast<long long>(nodes_.n_owned), static_cast<long long>(elements_.n_owned)};
  long long global[2] = {0, 0};
  MPI_Allreduce(local, global, 2, MPI_LONG_LONG, MPI_SUM, comm_);
  global_nodes_ = global[0];
  global_elements_ = global[1];
  velocity_at_step_.assign(3 * nodes_.n_owned, 0.0);
}

FieldTable FemDomain::elements_for_checkpoint() const {
  FieldTable table = elements_.table;
  const auto id = nodes_.id();
  for (std::int64_t& node : table.get<std::int64_t>(elements_.col.connectivity))
    node = static_cast<std::int64_t>(id[node]);
  return table;
}

}  // namespace hvi::driver
