#include "hvi/driver/ties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "hvi/contact/tied_offset.hpp"
#include "hvi/core/cell_grid.hpp"
#include "hvi/parallel/item_exchange.hpp"

namespace hvi::driver {

namespace {

// A face a particle may be tied to, as every rank sees it at t = 0.
struct Candidate {
  std::int64_t id = 0;
  std::int32_t rank = 0;
  std::int32_t pair = 0;
  std::array<double, 12> x{};
};

// A tied particle's load, on its way to the rank of its face's element.
struct TieLoad {
  std::int64_t particle = 0;
  std::int64_t segment = 0;
  double xi = 0.0, eta = 0.0, offset = 0.0;
  double force[3]{};
  double mass = 0.0;
  std::int32_t body = 0;
};

// Where the tied particle is now, on its way back.
struct TieMove {
  std::int64_t particle = 0;
  double x[3]{};
  std::int32_t released = 0;
};

// Every rank's items on every rank, in rank order. Collective.
template <class T>
std::vector<T> gather_everywhere(const std::vector<T>& mine, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const int bytes = static_cast<int>(mine.size() * sizeof(T));
  std::vector<int> counts(size), offsets(size + 1, 0);
  MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<T> all(offsets[size] / sizeof(T));
  MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, comm);
  return all;
}

// The centre of a face and the largest distance from it to a corner.
void face_extent(const std::array<double, 12>& x, double centre[3], double& radius) {
  for (int c = 0; c < 3; ++c) centre[c] = 0.25 * (x[c] + x[3 + c] + x[6 + c] + x[9 + c]);
  radius = 0.0;
  for (int j = 0; j < 4; ++j) {
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c) d2 += (x[3 * j + c] - centre[c]) * (x[3 * j + c] - centre[c]);
    radius = std::max(radius, std::sqrt(d2));
  }
}

}  // namespace

TieCoupling::TieCoupling(const deck::Model& model, MPI_Comm comm)
    : comm_(comm), bodies_(static_cast<int>(model.bodies.size())) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  pair_index_.assign(static_cast<std::size_t>(bodies_) * bodies_, -1);
  for (const deck::ContactPair& pair : model.contacts) {
    if (pair.kind != deck::ContactKind::Tied) continue;
    pair_index_[pair.first * bodies_ + pair.second] = pair_index_[pair.second * bodies_ + pair.first] =
        static_cast<int>(pairs_.size());
    // first: the SPH body (the slaves), second: the FE body (the faces).
    deck::ContactPair tied = pair;
    if (model.bodies[tied.first].method == deck::Method::Fem) std::swap(tied.first, tied.second);
    pairs_.push_back(tied);
  }
  pair_force_.assign(pairs_.size(), {0, 0, 0});
}

void TieCoupling::tied_rows(const sph::ParticleSet& p, std::vector<std::uint8_t>& tied) {
  const auto segment = p.table.get<std::int64_t>(p.col.tie_segment);
  tied.resize(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) tied[i] = segment[i] != 0;
}

std::vector<std::int64_t> TieCoupling::tie_particles(sph::ParticleSet& p, const FemDomain& fem) {
  const auto x = p.f64(p.col.position), spacing = p.f64(p.col.spacing);
  const auto body = p.i32(p.col.body);
  // Per pair: the box around its SPH body's particles, grown by the largest tolerance, so that only
  // faces that can catch a particle travel.
  constexpr double kHuge = std::numeric_limits<double>::max();
  const std::size_t n_pairs = pairs_.size();
  std::vector<double> box(7 * n_pairs);
  for (std::size_t k = 0; k < n_pairs; ++k) {
    double* b = &box[7 * k];
    for (int c = 0; c < 3; ++c) b[c] = kHuge, b[3 + c] = kHuge;  // -hi kept as a min
    b[6] = pairs_[k].tie_tolerance.value_or(0.0);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (body[i] != pairs_[k].first) continue;
      for (int c = 0; c < 3; ++c) {
        b[c] = std::min(b[c], x[3 * i + c]);
        b[3 + c] = std::min(b[3 + c], -x[3 * i + c]);
      }
      if (!pairs_[k].tie_tolerance) b[6] = std::max(b[6], spacing[i]);
    }
    b[6] = -b[6];
  }
  MPI_Allreduce(MPI_IN_PLACE, box.data(), static_cast<int>(box.size()), MPI_DOUBLE, MPI_MIN, comm_);

  std::vector<Candidate> mine;
  double reach = 0.0;  // largest face radius + tolerance: a catching face's centre is this close
  for (std::size_t k = 0; k < n_pairs; ++k) {
    const double* b = &box[7 * k];
    const double tolerance = -b[6];
    for (const ExposedFace& face : fem.exposed_faces(pairs_[k].second)) {
      double centre[3], radius;
      face_extent(face.x, centre, radius);
      bool near = true;
      for (int c = 0; c < 3; ++c)
        near &= centre[c] + radius + tolerance >= b[c] && centre[c] - radius - tolerance <= -b[3 + c];
      if (!near) continue;
      mine.push_back({face.id, rank_, static_cast<std::int32_t>(k), face.x});
      reach = std::max(reach, radius + tolerance);
    }
  }
  const std::vector<Candidate> faces = gather_everywhere(mine, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &reach, 1, MPI_DOUBLE, MPI_MAX, comm_);

  // The faces by the cell of their centre; a face within tolerance of a particle has its centre in
  // one of the 27 cells around the particle's.
  std::vector<std::int64_t> counts(n_pairs, 0);
  if (!faces.empty()) {
    const double inv_cell = 1.0 / reach;
    std::unordered_map<std::uint64_t, std::vector<std::int32_t>> cells;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      double centre[3], radius;
      face_extent(faces[f].x, centre, radius);
      cells[morton_key(cell_of(centre, inv_cell))].push_back(static_cast<std::int32_t>(f));
    }
    auto segment = p.table.get<std::int64_t>(p.col.tie_segment);
    auto xi = p.f64(p.col.tie_xi), eta = p.f64(p.col.tie_eta), offset = p.f64(p.col.tie_offset);
    auto rank = p.i32(p.col.tie_rank);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const double* xi_p = &x[3 * i];
      const CellCoord home = cell_of(xi_p, inv_cell);
      double best = HUGE_VAL;
      std::int32_t chosen = -1;
      contact::TiedPoint chosen_point;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = cells.find(morton_key({home[0] + dx, home[1] + dy, home[2] + dz}));
            if (it == cells.end()) continue;
            for (const std::int32_t f : it->second) {
              const deck::ContactPair& pair = pairs_[faces[f].pair];
              if (pair.first != body[i]) continue;
              const contact::TiedPoint point = contact::project_onto_segment(faces[f].x, xi_p);
              if (!point.converged) continue;
              const double distance = contact::distance_to_segment(faces[f].x, point, xi_p);
              if (distance > pair.tie_tolerance.value_or(spacing[i])) continue;
              // The nearest face; of equally near ones the smallest id, on any partition.
              if (distance < best || (distance == best && faces[f].id < faces[chosen].id)) {
                best = distance;
                chosen = f;
                chosen_point = point;
              }
            }
          }
      if (chosen < 0) continue;
      segment[i] = faces[chosen].id + 1;
      xi[i] = chosen_point.xi;
      eta[i] = chosen_point.eta;
      offset[i] = chosen_point.offset;
      rank[i] = faces[chosen].rank;
      ++counts[faces[chosen].pair];
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, counts.data(), static_cast<int>(n_pairs), MPI_INT64_T, MPI_SUM, comm_);
  return counts;
}

void TieCoupling::locate_segments(sph::ParticleSet& p, const FemDomain& fem) {
  const auto segment = p.table.get<std::int64_t>(p.col.tie_segment);
  auto rank = p.i32(p.col.tie_rank);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    if (segment[i] != 0) rank[i] = fem.element_owner(static_cast<std::uint64_t>((segment[i] - 1) / 6));
}

void TieCoupling::transfer(const sph::ParticleSet& p, std::span<const double> force, FemDomain& fem) {
  const auto segment = p.table.get<std::int64_t>(p.col.tie_segment);
  const auto xi = p.f64(p.col.tie_xi), eta = p.f64(p.col.tie_eta), offset = p.f64(p.col.tie_offset);
  const auto rank = p.i32(p.col.tie_rank);
  const auto mass = p.f64(p.col.mass);
  const auto body = p.i32(p.col.body);
  const auto id = p.id();
  std::vector<std::vector<TieLoad>> outgoing(size_);
  row_of_particle_.clear();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (segment[i] == 0) continue;
    TieLoad load;
    load.particle = static_cast<std::int64_t>(id[i]);
    load.segment = segment[i] - 1;
    load.xi = xi[i];
    load.eta = eta[i];
    load.offset = offset[i];
    for (int c = 0; c < 3; ++c) load.force[c] = force[3 * i + c];
    load.mass = mass[i];
    load.body = body[i];
    outgoing[rank[i]].push_back(load);
    row_of_particle_.emplace_back(load.particle, static_cast<std::int64_t>(i));
  }
  std::sort(row_of_particle_.begin(), row_of_particle_.end());
  std::vector<int> source;
  const std::vector<TieLoad> loads = parallel::exchange_items(outgoing, comm_, &source);

  held_.clear();
  for (auto& f : pair_force_) f = {0, 0, 0};
  std::vector<NodeContactTerm> terms;
  const auto element_body = fem.elements().i32(fem.elements().col.body);
  for (std::size_t k = 0; k < loads.size(); ++k) {
    const TieLoad& load = loads[k];
    const std::int64_t row = fem.element_row(static_cast<std::uint64_t>(load.segment / 6));
    if (row < 0) throw std::logic_error("TieCoupling: a tie's element is not on the rank its tie names");
    Held held{source[k], load.particle, row, static_cast<int>(load.segment % 6), load.xi, load.eta, load.offset,
              fem.eroded(static_cast<std::size_t>(row))};
    held_.push_back(held);
    if (held.released) continue;
    const contact::TiedPoint point{load.xi, load.eta, load.offset, true};
    const std::array<double, 12> corner_force =
        contact::tied_corner_forces(fem.face_corners(row, held.face), point, load.force);
    const std::array<double, 4> weight = contact::tied_mass_weights(point);
    const std::array<std::int32_t, 4> rows = fem.face_rows(row, held.face);
    // A tie's terms sort before every contact key (slave_key >= 0) and apart from each other.
    const std::int64_t key = -1 - load.particle;
    for (int j = 0; j < 4; ++j)
      terms.push_back({rows[j], key, {corner_force[3 * j], corner_force[3 * j + 1], corner_force[3 * j + 2]},
                       weight[j] * load.mass, load.body});
    std::array<double, 3>& f = pair_force_[pair_of(load.body, element_body[row])];
    for (int c = 0; c < 3; ++c) f[c] += load.force[c];
  }
  fem.set_tie_terms(terms);
}

void TieCoupling::follow(sph::ParticleSet& p, const FemDomain& fem, double dt) {
  std::vector<std::vector<TieMove>> outgoing(size_);
  for (const Held& held : held_) {
    TieMove move;
    move.particle = held.particle;
    move.released = held.released ? 1 : 0;
    if (!held.released) {
      const std::array<double, 3> x = contact::tied_position(fem.face_corners(held.element_row, held.face),
                                                             {held.xi, held.eta, held.offset, true});
      for (int c = 0; c < 3; ++c) move.x[c] = x[c];
    }
    outgoing[held.source].push_back(move);
  }
  auto x = p.f64(p.col.position), v = p.f64(p.col.velocity);
  auto segment = p.table.get<std::int64_t>(p.col.tie_segment);
  for (const TieMove& move : parallel::exchange_items(outgoing, comm_)) {
    const auto at = std::lower_bound(row_of_particle_.begin(), row_of_particle_.end(),
                                     std::make_pair(move.particle, std::int64_t{-1}));
    if (at == row_of_particle_.end() || at->first != move.particle)
      throw std::logic_error("TieCoupling: a tied particle moved away during the step");
    const std::size_t i = static_cast<std::size_t>(at->second);
    if (move.released) {
      // Its element eroded: from now on it moves on its own, starting with this step's drift.
      segment[i] = 0;
      for (int c = 0; c < 3; ++c) x[3 * i + c] += dt * v[3 * i + c];
      ++released_;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      v[3 * i + c] = (move.x[c] - x[3 * i + c]) / dt;
      x[3 * i + c] = move.x[c];
    }
  }
}

}  // namespace hvi::driver
