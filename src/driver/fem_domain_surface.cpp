// FemDomain: the contact surfaces of the FE bodies (fem_domain.hpp, thesis 4.2.2). A face is a
// contact segment while its element is active and no active element lies across it, so the faces
// an eroded element exposes join the surface in the step it erodes. Every rank knows the element
// across each face of its own elements (fixed: the mesh never changes its connectivity) and hears of
// every erosion (a short allgather of the newly eroded ids, which are few per step).
#include <algorithm>
#include <cmath>

#include "hvi/driver/fem_domain.hpp"
#include "hvi/fem/face_neighbours.hpp"
#include "hvi/fem/element_setup.hpp"
#include "hvi/geometry/hex_mesh.hpp"
#include "hvi/parallel/item_exchange.hpp"

namespace hvi::driver {

void FemDomain::setup_surface(const Topology& topology) {
  contact_body_.assign(model_.bodies.size(), 0);
  for (const deck::ContactPair& pair : model_.contacts)
    if (pair.segment_penalty()) {
      if (model_.bodies[pair.first].method == deck::Method::Fem) contact_body_[pair.first] = 1;
      if (model_.bodies[pair.second].method == deck::Method::Fem) contact_body_[pair.second] = 1;
    }
  int local = std::any_of(contact_body_.begin(), contact_body_.end(), [](std::uint8_t b) { return b != 0; });
  has_contact_ = local != 0;  // the model is the same on every rank
  const bool ties = std::any_of(model_.contacts.begin(), model_.contacts.end(),
                                [](const deck::ContactPair& p) { return p.kind == deck::ContactKind::Tied; });
  has_faces_ = has_contact_ || ties;
  has_ties_ = ties;
  if (!has_faces_) return;
  const auto id = elements_.id();
  face_across_ = fem::face_neighbours(topology.connectivity, std::span<const std::uint64_t>(id.data(), elements_.n_owned));
  across_eroded_.assign(face_across_.size(), 0);
  watched_.clear();
  for (std::size_t k = 0; k < face_across_.size(); ++k)
    if (face_across_[k] >= 0) watched_.push_back({face_across_[k], static_cast<std::int64_t>(k)});
  std::sort(watched_.begin(), watched_.end());
  if (!has_contact_) return;
  // After a restart some elements are eroded already: they count as news once.
  std::vector<std::int64_t> eroded_ids;
  const auto eroded = elements_.u8(elements_.col.eroded);
  for (std::size_t e = 0; e < elements_.n_owned; ++e)
    if (eroded[e]) eroded_ids.push_back(static_cast<std::int64_t>(id[e]));
  hear_of_erosion(eroded_ids);
}

void FemDomain::hear_of_erosion(const std::vector<std::int64_t>& local_ids) {
  // Collective: every rank's newly eroded element ids to every rank.
  const int count = static_cast<int>(local_ids.size());
  std::vector<int> counts(size_), offsets(size_ + 1, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  for (int r = 0; r < size_; ++r) offsets[r + 1] = offsets[r] + counts[r];
  if (offsets[size_] == 0 && surface_built_) return;  // nothing changed
  std::vector<std::int64_t> all(offsets[size_]);
  MPI_Allgatherv(local_ids.data(), count, MPI_INT64_T, all.data(), counts.data(), offsets.data(), MPI_INT64_T,
                 comm_);
  for (const std::int64_t e : all) {
    auto it = std::lower_bound(watched_.begin(), watched_.end(), std::make_pair(e, std::int64_t{-1}));
    for (; it != watched_.end() && it->first == e; ++it) across_eroded_[it->second] = 1;
  }
  rebuild_surface();
}

void FemDomain::rebuild_surface() {
  // Collective (the face counts of the ghost nodes go to their owners).
  const auto eroded = elements_.u8(elements_.col.eroded);
  const auto body = elements_.i32(elements_.col.body);
  const auto conn = elements_.connectivity();
  surface_faces_.clear();
  auto count = nodes_.f64(nodes_.col.surface_faces);
  std::fill(count.begin(), count.end(), 0.0);
  for (std::size_t e = 0; e < elements_.n_owned; ++e) {
    if (eroded[e] || !contact_body_[body[e]]) continue;
    for (int f = 0; f < 6; ++f) {
      const std::size_t k = 6 * e + f;
      if (face_across_[k] >= 0 && !across_eroded_[k]) continue;
      surface_faces_.push_back(static_cast<std::int64_t>(k));
      for (int j = 0; j < 4; ++j) count[conn[8 * e + geometry::kHexFaceCorners[f][j]]] += 1.0;
    }
  }
  halo_.reduce_sum(nodes_.table, {nodes_.col.surface_faces});
  surface_nodes_.clear();
  for (std::size_t i = 0; i < nodes_.n_owned; ++i)
    if (count[i] > 0.0) surface_nodes_.push_back(static_cast<std::int32_t>(i));
  surface_built_ = true;
}

std::vector<std::uint8_t> FemDomain::intact_nodes() {
  // The exposed-face counts are scratch between steps: reused here for the active element counts.
  const auto eroded = elements_.u8(elements_.col.eroded);
  const auto conn = elements_.connectivity();
  auto count = nodes_.f64(nodes_.col.surface_faces);
  std::fill(count.begin(), count.end(), 0.0);
  for (std::size_t e = 0; e < elements_.n_owned; ++e)
    if (!eroded[e])
      for (int I = 0; I < 8; ++I) count[conn[8 * e + I]] += 1.0;
  halo_.reduce_sum(nodes_.table, {nodes_.col.surface_faces});
  std::vector<std::uint8_t> intact(nodes_.n_owned);
  for (std::size_t i = 0; i < nodes_.n_owned; ++i) intact[i] = count[i] > 0.0;
  return intact;
}

void FemDomain::contact_segments(std::vector<contact::Segment>& segments, std::vector<std::int32_t>& corner_rows) const {
  segments.clear();
  corner_rows.clear();
  if (!has_contact_) return;
  const auto x = nodes_.f64(nodes_.col.position), v = nodes_.f64(nodes_.col.velocity);
  const auto node_id = nodes_.id();
  const auto id = elements_.id();
  const auto body = elements_.i32(elements_.col.body);
  const auto mass = elements_.f64(elements_.col.mass), volume = elements_.f64(elements_.col.volume);
  const auto conn = elements_.connectivity();
  for (const std::int64_t k : surface_faces_) {
    const std::size_t e = static_cast<std::size_t>(k / 6);
    const int f = static_cast<int>(k % 6);
    contact::Segment s;
    s.id = static_cast<std::int64_t>(6 * id[e]) + f;
    s.body = body[e];
    for (int j = 0; j < 4; ++j) {
      const std::int32_t row = static_cast<std::int32_t>(conn[8 * e + geometry::kHexFaceCorners[f][j]]);
      corner_rows.push_back(row);
      s.node_id[j] = static_cast<std::int64_t>(node_id[row]);
      for (int c = 0; c < 3; ++c) {
        s.x[3 * j + c] = x[3 * row + c];
        s.v[3 * j + c] = v[3 * row + c];
      }
    }
    int back = 0;
    for (int I = 0; I < 8; ++I) {
      const auto* corners = geometry::kHexFaceCorners[f];
      if (std::find(corners, corners + 4, I) == corners + 4)
        s.back_node_id[back++] = static_cast<std::int64_t>(node_id[conn[8 * e + I]]);
    }
    // The depth bounds how far behind the face a slave may be and still be in contact with it: the
    // element's thinnest dimension, V / (largest face area) (its L_e of 3.2.16). V / (this face's
    // area) would be the element's extent behind this face, which for a small face of a crushed
    // element reaches across the impactor: 13-20 mm in a 10 mm sphere flattened on a plate, where
    // plate nodes 2 mm behind such a face were thrown out with 1e6 N and the contact did 5e8 J of
    // work (decks/sphere_plate_fem.toml with B-bar elements).
    s.mass = 0.5 * mass[e];  // segment mass (4.2.8)
    s.depth = fem::characteristic_length(fem::element_corners(elements_, x, e), volume[e]);
    segments.push_back(s);
  }
}

void FemDomain::contact_slaves(std::vector<contact::Slave>& slaves, std::vector<std::int32_t>& rows) const {
  slaves.clear();
  rows.clear();
  if (!has_contact_) return;
  const auto x = nodes_.f64(nodes_.col.position), v = nodes_.f64(nodes_.col.velocity);
  const auto mass = nodes_.f64(nodes_.col.mass), depth = nodes_.f64(nodes_.col.contact_depth);
  const auto stick = nodes_.f64(nodes_.col.contact_stick);
  const auto id = nodes_.id();
  const auto body = nodes_.i32(nodes_.col.body);
  for (const std::int32_t i : surface_nodes_) {
    contact::Slave s;
    s.id = static_cast<std::int64_t>(id[i]);
    s.node_id = s.id;
    s.body = body[i];
    for (int c = 0; c < 3; ++c) {
      s.x[c] = x[3 * i + c];
      s.v[c] = v[3 * i + c];
    }
    s.mass = mass[i];
    s.radius = 0.0;
    s.engaged_depth = depth[i];
    for (int c = 0; c < 3; ++c) s.stick[c] = stick[3 * i + c];
    slaves.push_back(s);
    rows.push_back(i);
  }
}

std::vector<NodeContactTerm> FemDomain::terms_on_owners(std::span<const NodeContactTerm> terms) const {
  // Terms for a ghost row go to the node's owner, by global id (owned rows are sorted by id).
  struct Remote {
    std::uint64_t node;
    std::int64_t key;
    double force[3];
    double mass;
    std::int32_t body;
  };
  const auto id = nodes_.id();
  const std::vector<std::int32_t>& owner = halo_.ghost_owner();
  const auto n_owned = static_cast<std::int64_t>(nodes_.n_owned);
  std::vector<NodeContactTerm> mine;
  std::vector<std::vector<Remote>> outgoing(size_);
  for (const NodeContactTerm& t : terms) {
    if (t.row < n_owned)
      mine.push_back(t);
    else
      outgoing[owner[t.row - n_owned]].push_back(
          {id[t.row], t.key, {t.force[0], t.force[1], t.force[2]}, t.mass, t.body});
  }
  const auto owned_ids = id.first(nodes_.n_owned);
  for (const Remote& r : parallel::exchange_items(outgoing, comm_)) {
    const auto at = std::lower_bound(owned_ids.begin(), owned_ids.end(), r.node);
    mine.push_back({at - owned_ids.begin(), r.key, {r.force[0], r.force[1], r.force[2]}, r.mass, r.body});
  }
  std::sort(mine.begin(), mine.end(), [](const NodeContactTerm& a, const NodeContactTerm& b) {
    return a.row != b.row ? a.row < b.row : a.key < b.key;
  });
  return mine;
}

void FemDomain::set_contact_forces(std::span<const NodeContactTerm> terms) {
  auto force = nodes_.f64(nodes_.col.coupling_force);
  std::fill(force.begin(), force.end(), 0.0);
  for (const NodeContactTerm& t : terms_on_owners(terms))
    for (int c = 0; c < 3; ++c) force[3 * t.row + c] += t.force[c];
}

void FemDomain::set_tie_terms(std::span<const NodeContactTerm> terms) {
  auto force = nodes_.f64(nodes_.col.tie_force), mass = nodes_.f64(nodes_.col.tied_mass);
  auto body = nodes_.i32(nodes_.col.tied_body);
  std::fill(force.begin(), force.end(), 0.0);
  std::fill(mass.begin(), mass.end(), 0.0);
  std::fill(body.begin(), body.end(), -1);
  for (const NodeContactTerm& t : terms_on_owners(terms)) {
    for (int c = 0; c < 3; ++c) force[3 * t.row + c] += t.force[c];
    mass[t.row] += t.mass;
    // A node shared by ties of several SPH bodies counts their mass with the lowest one.
    body[t.row] = body[t.row] < 0 ? t.body : std::min(body[t.row], t.body);
  }
}

}  // namespace hvi::driver
