#include "test_support.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "hvi/driver/run.hpp"

namespace hvi::test {

int comm_rank(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

int comm_size(MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  return size;
}

std::string scratch_dir(const std::string& name, MPI_Comm comm) {
  const std::string dir = (std::filesystem::current_path() / ("scratch_" + name)).string();
  if (comm_rank(comm) == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  MPI_Barrier(comm);
  return dir;
}

void write_text_file(const std::string& path, const std::string& text, MPI_Comm comm) {
  if (comm_rank(comm) == 0) {
    std::ofstream out(path);
    out << text;
  }
  MPI_Barrier(comm);
}

void run_deck(MPI_Comm comm, const std::string& deck, const std::string& out, int max_steps, const std::string& restart) {
  driver::RunOptions options;
  options.deck = deck;
  options.out_dir = out;
  options.max_steps = max_steps;
  if (!restart.empty()) options.restart = restart;
  driver::run(options, comm);
}

std::string last_output(const std::string& dir) {
  std::string last;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("output_", 0) == 0 && entry.path().extension() == ".h5" && name > last) last = name;
  }
  return dir + "/" + last;
}

std::string checkpoint_at(const std::string& dir, int step) {
  char name[48];
  std::snprintf(name, sizeof name, "checkpoint_%09d.h5", step);
  return dir + "/" + name;
}

}  // namespace hvi::test

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hvi/deck/parser.hpp"
#include "hvi/driver/simulation.hpp"

namespace hvi::test {

deck::Model parse_deck_text(const std::string& dir, const std::string& name, const std::string& text, MPI_Comm comm) {
  const std::string path = dir + "/" + name;
  write_text_file(path, text, comm);
  deck::ParseOptions options;
  options.include_dirs = deck::default_include_dirs();
  options.output_dir = dir + "/out_" + name;
  return deck::parse_deck(path, deck::local_file_reader(), options);
}

GatheredState gather_rows(MPI_Comm comm, std::size_t n_owned, std::span<const std::uint64_t> id,
                          std::span<const double> position, std::span<const double> velocity) {
  const int n = static_cast<int>(n_owned);
  const int size = comm_size(comm);
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<std::uint64_t> ids(total);
  MPI_Gatherv(id.data(), n, MPI_UINT64_T, ids.data(), counts.data(), displs.data(), MPI_UINT64_T, 0, comm);
  auto gather3 = [&](std::span<const double> local) {
    std::vector<int> c3(size), d3(size);
    for (int r = 0; r < size; ++r) {
      c3[r] = 3 * counts[r];
      d3[r] = 3 * displs[r];
    }
    std::vector<double> all(3 * static_cast<std::size_t>(total));
    MPI_Gatherv(local.data(), 3 * n, MPI_DOUBLE, all.data(), c3.data(), d3.data(), MPI_DOUBLE, 0, comm);
    return all;
  };
  const std::vector<double> x = gather3(position);
  const std::vector<double> v = gather3(velocity);
  GatheredState state;
  if (comm_rank(comm) != 0) return state;
  std::vector<int> order(total);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ids[a] < ids[b]; });
  for (const int i : order) {
    state.id.push_back(ids[i]);
    for (int c = 0; c < 3; ++c) {
      state.position.push_back(x[3 * i + c]);
      state.velocity.push_back(v[3 * i + c]);
    }
  }
  return state;
}

GatheredState gather_state(const driver::Simulation& sim) {
  const sph::ParticleSet& p = sim.particles();
  return gather_rows(sim.comm(), p.n_owned, p.id(), p.f64(p.col.position), p.f64(p.col.velocity));
}

GatheredState gather_nodes(const driver::Simulation& sim) {
  const fem::NodeSet& nodes = sim.fem()->nodes();
  return gather_rows(sim.comm(), nodes.n_owned, nodes.id(), nodes.f64(nodes.col.position),
                     nodes.f64(nodes.col.velocity));
}

double relative_l2(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff += (a[i] - b[i]) * (a[i] - b[i]);
    norm += b[i] * b[i];
  }
  return std::sqrt(diff) / std::sqrt(norm);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace hvi::test

#include "hvi/io/h5file.hpp"

namespace hvi::test {

GatheredState read_output(const std::string& path) { return read_output_rows(path, "particles", ""); }

GatheredState read_mesh_output(const std::string& path) { return read_output_rows(path, "mesh", "node_"); }

GatheredState read_output_rows(const std::string& path, const std::string& group, const std::string& prefix) {
  const io::H5File file = io::H5File::open_read(path, MPI_COMM_SELF);
  const std::string base = "/" + group + "/" + prefix;
  const std::int64_t n = file.rows(base + "id");
  const auto ids = file.read_rows<std::uint64_t>(base + "id", 0, n);
  const auto x = file.read_rows<double>(base + "position", 0, n);
  const auto v = file.read_rows<double>(base + "velocity", 0, n);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ids[a] < ids[b]; });
  GatheredState state;
  for (const int i : order) {
    state.id.push_back(ids[i]);
    for (int c = 0; c < 3; ++c) {
      state.position.push_back(x[3 * i + c]);
      state.velocity.push_back(v[3 * i + c]);
    }
  }
  return state;
}

}  // namespace hvi::test

#include <map>

#include "hvi/contact/tied_offset.hpp"
#include "hvi/geometry/hex_mesh.hpp"
#include "hvi/parallel/item_exchange.hpp"

namespace hvi::test {

double largest_tie_separation(const driver::Simulation& sim, std::int64_t* tied) {
  // Every element's corner node ids and every node's position on rank 0, then each tied particle
  // against phi of its face's corners there.
  struct ElementNodes {
    std::uint64_t id;
    std::uint64_t node[8];
  };
  struct NodePosition {
    std::uint64_t id;
    double x[3];
  };
  struct TiedParticle {
    std::int64_t segment;
    double xi, eta, offset, x[3];
  };
  const MPI_Comm comm = sim.comm();
  const int size = comm_size(comm);
  std::vector<std::vector<ElementNodes>> elements(size);
  std::vector<std::vector<NodePosition>> nodes(size);
  std::vector<std::vector<TiedParticle>> particles(size);
  const fem::NodeSet& n = sim.fem()->nodes();
  const fem::ElementSet& e = sim.fem()->elements();
  const auto node_id = n.id();
  const auto conn = e.connectivity();
  const auto element_id = e.id();
  for (std::size_t k = 0; k < e.n_owned; ++k) {
    ElementNodes item{element_id[k], {}};
    for (int I = 0; I < 8; ++I) item.node[I] = node_id[conn[8 * k + I]];
    elements[0].push_back(item);
  }
  const auto x = n.f64(n.col.position);
  for (std::size_t k = 0; k < n.n_owned; ++k) nodes[0].push_back({node_id[k], {x[3 * k], x[3 * k + 1], x[3 * k + 2]}});
  const sph::ParticleSet& p = sim.particles();
  const auto segment = p.table.get<std::int64_t>(p.col.tie_segment);
  const auto px = p.f64(p.col.position);
  for (std::size_t k = 0; k < p.n_owned; ++k)
    if (segment[k] != 0)
      particles[0].push_back({segment[k] - 1, p.f64(p.col.tie_xi)[k], p.f64(p.col.tie_eta)[k],
                              p.f64(p.col.tie_offset)[k], {px[3 * k], px[3 * k + 1], px[3 * k + 2]}});
  const std::vector<ElementNodes> all_elements = parallel::exchange_items(elements, comm);
  const std::vector<NodePosition> all_nodes = parallel::exchange_items(nodes, comm);
  const std::vector<TiedParticle> all_particles = parallel::exchange_items(particles, comm);
  double worst = 0.0;
  if (comm_rank(comm) == 0) {
    std::map<std::uint64_t, const ElementNodes*> by_element;
    for (const ElementNodes& item : all_elements) by_element[item.id] = &item;
    std::map<std::uint64_t, const NodePosition*> by_node;
    for (const NodePosition& item : all_nodes) by_node[item.id] = &item;
    for (const TiedParticle& t : all_particles) {
      const ElementNodes& element = *by_element.at(static_cast<std::uint64_t>(t.segment / 6));
      std::array<double, 12> corners;
      for (int j = 0; j < 4; ++j) {
        const NodePosition& node = *by_node.at(element.node[geometry::kHexFaceCorners[t.segment % 6][j]]);
        for (int c = 0; c < 3; ++c) corners[3 * j + c] = node.x[c];
      }
      const std::array<double, 3> at = contact::tied_position(corners, {t.xi, t.eta, t.offset, true});
      worst = std::max(worst, std::hypot(at[0] - t.x[0], at[1] - t.x[1], at[2] - t.x[2]));
    }
  }
  if (tied) {
    long long count = static_cast<long long>(all_particles.size());
    MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, comm);
    *tied = count;
  }
  MPI_Bcast(&worst, 1, MPI_DOUBLE, 0, comm);
  return worst;
}

}  // namespace hvi::test
