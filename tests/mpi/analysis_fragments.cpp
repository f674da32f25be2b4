// Distributed fragment detection (thesis 4.5; fragments.hpp) on synthetic clouds with known
// answers: separated lattice blobs of different sizes and particle masses (with equal-mass ties),
// blobs that touch (one pair closer than eps) and blobs just too far apart, single particles
// (dust), long serpentine chains that cross every rank boundary many times, a chain cut by one
// failed particle, isolated noise points. Rows start on random ranks in random order with shuffled
// ids, and are distributed both ways hvi does it: slabs (hvi fragments) and METIS work cells
// (parallel::Decomposition, the simulation's). Both methods must give exactly the known fragments,
// particle counts and masses on 1, 2 and 3 ranks, and random clouds must give the same fragment
// of every particle and the same table, bit for bit, as one process holding everything (which the
// unit tests check against brute force). hvi fragments itself runs on CSV and .h5 inputs, and a
// bad CSV line is reported with its line number by every rank.
// ranks: 1 2 3
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hvi/analysis/fragment_files.hpp"
#include "hvi/analysis/fragments.hpp"
#include "hvi/analysis/fragments_command.hpp"
#include "hvi/analysis/slab_decomposition.hpp"
#include "hvi/core/error.hpp"
#include "hvi/core/field_table.hpp"
#include "hvi/io/h5file.hpp"
#include "hvi/parallel/decomposition.hpp"
#include "test_support.hpp"

namespace {

using hvi::analysis::ClusterOptions;
using hvi::analysis::FragmentResult;

constexpr double kEps = 1.5;  // lattice spacing 1: face and edge neighbours linked, corners not

// A cloud known to every rank; ids are a shuffled permutation of sparse values.
struct Cloud {
  std::vector<double> x, mass, v;
  std::vector<std::uint8_t> failed;
  std::vector<std::uint64_t> id;
  std::size_t size() const { return mass.size(); }
  void add(double px, double py, double pz, double m) {
    x.insert(x.end(), {px, py, pz});
    mass.push_back(m);
    v.insert(v.end(), {px * 0.5, -pz, 3.0});
    failed.push_back(0);
  }
  void shuffle_ids(unsigned seed) {
    id.resize(size());
    std::iota(id.begin(), id.end(), std::uint64_t{0});
    for (auto& i : id) i = 7 * i + 100;
    std::mt19937 rng(seed);
    std::shuffle(id.begin(), id.end(), rng);
  }
};

// A known fragment: the cloud indices of its particles (each cloud index i has id cloud.id[i]).
struct Expected {
  std::vector<std::size_t> members;
  double mass = 0.0;
};

struct Scenario {
  Cloud cloud;
  std::vector<Expected> fragments;  // any order
  std::int64_t dust = 0;            // particles in no fragment
};

void add_block(Scenario& s, Expected& e, int nx, int ny, int nz, double ox, double oy, double oz, double m) {
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        e.members.push_back(s.cloud.size());
        e.mass += m;
        s.cloud.add(ox + i, oy + j, oz + k, m);
      }
}

// A chain through the box [0, length] x [0, 2 rows) along x, back and forth: rows 2 apart (not
// linked), joined by one point at alternate ends. Crosses any cut across x `rows` times.
void add_serpentine(Scenario& s, Expected& e, int length, int rows, double oz, double m) {
  for (int r = 0; r < rows; ++r) {
    for (int i = 0; i <= length; ++i) {
      const double x = r % 2 == 0 ? i : length - i;
      e.members.push_back(s.cloud.size());
      e.mass += m;
      s.cloud.add(x, 2.0 * r, oz, m);
    }
    if (r + 1 < rows) {
      e.members.push_back(s.cloud.size());
      e.mass += m;
      s.cloud.add(r % 2 == 0 ? length : 0, 2.0 * r + 1.0, oz, m);
    }
  }
}

// Blobs (with a tie in mass), serpentines, single particles: the answers do not
// depend on the method (every lattice point has at least 4 points within eps, every chain point
// 3; chain ends and the single particles are border or noise points for DBSCAN with min_points 3).
Scenario known_clouds() {
  Scenario s;
  auto fragment = [&]() -> Expected& { return s.fragments.emplace_back(); };
  add_block(s, fragment(), 6, 5, 4, 0, 40, 0, 0.25);     // 120 x 0.25 = 30
  add_block(s, fragment(), 3, 3, 3, 20, 40, 0, 1.0);     // 27
  add_block(s, fragment(), 3, 3, 3, 40, 40, 0, 1.0);     // 27: tie with the previous one
  add_block(s, fragment(), 10, 2, 2, 60, 40, 0, 0.125);  // 40 x 0.125 = 5
  for (int r = 0; r < 3; ++r) add_serpentine(s, fragment(), 80, 6, 20.0 + 5.0 * r, 0.5 + 0.25 * r);
  // Single particles far from everything: dust for connectivity (dust = 2), noise for DBSCAN.
  for (int i = 0; i < 5; ++i) {
    s.cloud.add(10.0 * i, -30.0, -30.0, 2.0);
    ++s.dust;
  }
  s.cloud.shuffle_ids(12345);
  return s;
}

// Two blocks whose nearest points are 1.4 apart (one fragment), two that are 1.6 apart (two).
Scenario touching_and_apart() {
  Scenario s;
  Expected& one = s.fragments.emplace_back();
  add_block(s, one, 4, 4, 4, 0, 0, 0, 0.5);
  add_block(s, one, 4, 4, 4, 3.0 + 1.4, 0, 0, 0.5);  // nearest pairs 1.4 apart: linked
  Expected& a = s.fragments.emplace_back();
  add_block(s, a, 4, 4, 4, 30, 0, 0, 0.5);
  Expected& b = s.fragments.emplace_back();
  add_block(s, b, 4, 4, 4, 33.0 + 1.6, 0, 0, 0.75);  // nearest pairs 1.6 apart: separate
  s.cloud.shuffle_ids(99);
  return s;
}

// Rows of the cloud that this rank starts with: a random share (seeded), in random order.
std::vector<std::size_t> initial_share(std::size_t n, MPI_Comm comm, unsigned seed) {
  const int rank = hvi::test::comm_rank(comm), size = hvi::test::comm_size(comm);
  std::mt19937 rng(seed);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < n; ++k)
    if (static_cast<int>(rng() % size) == rank) mine.push_back(order[k]);
  return mine;
}

enum class Layout { Slabs, WorkCells };

struct Distributed {
  hvi::FieldTable table;
  int id, position, mass, velocity, failed;
  std::size_t n_owned = 0;
  hvi::parallel::HaloPlan slab_halo;
  std::unique_ptr<hvi::parallel::Decomposition> cells;
  const hvi::parallel::HaloPlan& halo() const { return cells ? cells->halo() : slab_halo; }
};

void distribute(const Cloud& c, Layout layout, MPI_Comm comm, unsigned seed, Distributed& d) {
  d.id = d.table.add_column("id", hvi::FieldType::U64, 1, hvi::kPersistent);
  d.position = d.table.add_column("position", hvi::FieldType::F64, 3, hvi::kPersistent);
  d.mass = d.table.add_column("mass", hvi::FieldType::F64, 1, hvi::kPersistent);
  d.velocity = d.table.add_column("velocity", hvi::FieldType::F64, 3, hvi::kPersistent);
  d.failed = d.table.add_column("failed", hvi::FieldType::U8, 1, hvi::kPersistent);
  const std::vector<std::size_t> mine = initial_share(c.size(), comm, seed);
  d.table.resize(mine.size());
  d.n_owned = mine.size();
  for (std::size_t r = 0; r < mine.size(); ++r) {
    const std::size_t i = mine[r];
    d.table.get<std::uint64_t>(d.id)[r] = c.id[i];
    d.table.get<double>(d.mass)[r] = c.mass[i];
    d.table.get<std::uint8_t>(d.failed)[r] = c.failed[i];
    for (int k = 0; k < 3; ++k) {
      d.table.get<double>(d.position)[3 * r + k] = c.x[3 * i + k];
      d.table.get<double>(d.velocity)[3 * r + k] = c.v[3 * i + k];
    }
  }
  if (layout == Layout::Slabs) {
    hvi::analysis::distribute_in_slabs(d.table, d.n_owned, d.position, kEps, d.slab_halo, comm);
  } else {
    d.cells = std::make_unique<hvi::parallel::Decomposition>(comm, 1.1);
    d.cells->rebuild(d.table, d.n_owned, d.position, kEps, true);
  }
}

FragmentResult run(const Distributed& d, const ClusterOptions& o, MPI_Comm comm) {
  hvi::analysis::PointSet p;
  p.n_owned = d.n_owned;
  p.position = d.table.get<double>(d.position);
  p.id = d.table.get<std::uint64_t>(d.id);
  p.mass = d.table.get<double>(d.mass);
  p.velocity = d.table.get<double>(d.velocity);
  p.failed = d.table.get<std::uint8_t>(d.failed);
  return hvi::analysis::find_fragments(p, d.halo(), o, comm);
}

// Fragment id of every particle, by id, on every rank.
std::map<std::uint64_t, std::int64_t> fragment_of_id(const Distributed& d, const FragmentResult& r, MPI_Comm comm) {
  const int n = static_cast<int>(d.n_owned), size = hvi::test::comm_size(comm);
  std::vector<int> counts(size), displs(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int k = 1; k < size; ++k) displs[k] = displs[k - 1] + counts[k - 1];
  const int total = displs.back() + counts.back();
  std::vector<std::uint64_t> ids(total);
  std::vector<std::int64_t> fragments(total);
  MPI_Allgatherv(d.table.get<std::uint64_t>(d.id).data(), n, MPI_UINT64_T, ids.data(), counts.data(), displs.data(),
                 MPI_UINT64_T, comm);
  MPI_Allgatherv(r.fragment.data(), n, MPI_INT64_T, fragments.data(), counts.data(), displs.data(), MPI_INT64_T, comm);
  std::map<std::uint64_t, std::int64_t> of;
  for (int i = 0; i < total; ++i) of[ids[i]] = fragments[i];
  return of;
}

// Exactly the expected fragments: the same partition of the particles, numbered by mass (ties by
// smallest id), with the right counts and masses; the rest dust.
void expect_known(const Scenario& s, const FragmentResult& r, const std::map<std::uint64_t, std::int64_t>& of,
                  MPI_Comm comm) {
  const Cloud& c = s.cloud;
  ASSERT_EQ(of.size(), c.size()) << "every particle owned exactly once";
  std::vector<std::pair<double, std::uint64_t>> order;  // (mass, smallest id) per expected fragment
  for (const Expected& e : s.fragments) {
    std::uint64_t smallest = ~std::uint64_t{0};
    for (const std::size_t i : e.members) smallest = std::min(smallest, c.id[i]);
    order.emplace_back(e.mass, smallest);
  }
  std::vector<std::size_t> rank_of(s.fragments.size());
  std::iota(rank_of.begin(), rank_of.end(), 0);
  std::sort(rank_of.begin(), rank_of.end(), [&](std::size_t a, std::size_t b) {
    return order[a].first != order[b].first ? order[a].first > order[b].first : order[a].second < order[b].second;
  });
  EXPECT_EQ(r.fragments, static_cast<std::int64_t>(s.fragments.size()));
  EXPECT_EQ(r.dust_particles, s.dust);
  std::vector<bool> in_fragment(c.size(), false);
  for (std::size_t k = 0; k < rank_of.size(); ++k) {
    const Expected& e = s.fragments[rank_of[k]];
    for (const std::size_t i : e.members) {
      in_fragment[i] = true;
      ASSERT_EQ(of.at(c.id[i]), static_cast<std::int64_t>(k) + 1) << "particle " << i << " of expected fragment " << k;
    }
    if (hvi::test::comm_rank(comm) == 0) {
      ASSERT_GT(r.table.size(), k);
      EXPECT_EQ(r.table[k].fragment, static_cast<std::int64_t>(k) + 1);
      EXPECT_EQ(r.table[k].particles, static_cast<std::int64_t>(e.members.size()));
      EXPECT_EQ(r.table[k].mass, e.mass);
    }
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!in_fragment[i]) {
      EXPECT_EQ(of.at(c.id[i]), 0) << "particle " << i << " should be dust";
    }
  }
}

ClusterOptions options_for(ClusterOptions::Method method) {
  ClusterOptions o;
  o.method = method;
  o.eps = kEps;
  o.min_points = 3;
  o.dust = 2;
  return o;
}

class Fragments : public ::testing::TestWithParam<std::tuple<ClusterOptions::Method, Layout>> {};

TEST_P(Fragments, KnownBlobsChainsAndDust) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const auto [method, layout] = GetParam();
  const Scenario s = known_clouds();
  for (const unsigned seed : {1u, 2u}) {
    Distributed d;
    distribute(s.cloud, layout, comm, seed, d);
    const FragmentResult r = run(d, options_for(method), comm);
    expect_known(s, r, fragment_of_id(d, r, comm), comm);
    if (hvi::test::comm_size(comm) > 1 && layout == Layout::Slabs) {
      EXPECT_GT(r.merge_rounds, 2) << "the serpentines cross the slab cuts: several rounds expected";
    }
    if (hvi::test::comm_rank(comm) == 0 && seed == 1)
      std::printf("  %s, %s, %d ranks: %lld fragments, %d label rounds\n",
                  method == ClusterOptions::Dbscan ? "dbscan" : "connectivity",
                  layout == Layout::Slabs ? "slabs" : "work cells", hvi::test::comm_size(comm),
                  static_cast<long long>(r.fragments), r.merge_rounds);
  }
}

TEST_P(Fragments, TouchingBlocksJoinAndSeparatedOnesDoNot) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const auto [method, layout] = GetParam();
  const Scenario s = touching_and_apart();
  Distributed d;
  distribute(s.cloud, layout, comm, 5, d);
  const FragmentResult r = run(d, options_for(method), comm);
  expect_known(s, r, fragment_of_id(d, r, comm), comm);
}

INSTANTIATE_TEST_SUITE_P(BothMethodsBothLayouts, Fragments,
                         ::testing::Combine(::testing::Values(ClusterOptions::Connectivity, ClusterOptions::Dbscan),
                                            ::testing::Values(Layout::Slabs, Layout::WorkCells)));

TEST(FragmentsFailed, AFailedParticleCutsAChain) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  Scenario s;
  Expected chain;
  add_serpentine(s, chain, 60, 3, 0.0, 1.0);
  // Fail the 40th point of the chain: the rest falls into two fragments, the failed one is dust.
  const std::size_t cut = chain.members[40];
  s.cloud.failed[cut] = 1;
  s.fragments.resize(2);  // before and after the cut
  for (std::size_t k = 0; k < chain.members.size(); ++k) {
    if (k == 40) continue;
    Expected& e = s.fragments[k < 40 ? 0 : 1];
    e.members.push_back(chain.members[k]);
    e.mass += 1.0;
  }
  s.dust = 1;
  s.cloud.shuffle_ids(3);
  Distributed d;
  distribute(s.cloud, Layout::Slabs, comm, 8, d);
  const FragmentResult r = run(d, options_for(ClusterOptions::Connectivity), comm);
  expect_known(s, r, fragment_of_id(d, r, comm), comm);
}

// Random blobs in noise: the same fragment for every particle and the same table, bit for bit,
// as one process holding the whole cloud.
Cloud random_cloud(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Cloud c;
  for (int b = 0; b < 12; ++b) {
    const double cx = 60 * u(rng), cy = 20 * u(rng), cz = 20 * u(rng), spread = 1.0 + 2.0 * u(rng);
    for (int i = 0; i < 150; ++i) c.add(cx + spread * g(rng), cy + spread * g(rng), cz + spread * g(rng), 0.1 + u(rng));
  }
  for (int i = 0; i < 600; ++i) c.add(60 * u(rng), 20 * u(rng), 20 * u(rng), 0.1 + u(rng));
  for (std::size_t i = 0; i < c.size(); i += 17) c.failed[i] = 1;
  c.shuffle_ids(seed);
  return c;
}

TEST(FragmentsRandom, SameAsOneProcessBitForBit) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const Cloud c = random_cloud(21);
  for (const auto method : {ClusterOptions::Connectivity, ClusterOptions::Dbscan})
    for (const Layout layout : {Layout::Slabs, Layout::WorkCells}) {
      ClusterOptions o = options_for(method);
      o.min_points = 5;
      o.dust = 3;
      Distributed all;  // every particle on this process alone
      distribute(c, Layout::Slabs, MPI_COMM_SELF, 0, all);
      const FragmentResult reference = run(all, o, MPI_COMM_SELF);
      Distributed d;
      distribute(c, layout, comm, 4, d);
      const FragmentResult r = run(d, o, comm);
      const auto of = fragment_of_id(d, r, comm);
      const auto expected = fragment_of_id(all, reference, MPI_COMM_SELF);
      ASSERT_EQ(of, expected);
      EXPECT_GT(reference.fragments, 5);
      EXPECT_GT(reference.dust_particles, 50);
      EXPECT_EQ(r.fragments, reference.fragments);
      EXPECT_EQ(r.dust_particles, reference.dust_particles);
      EXPECT_EQ(r.dust_mass, reference.dust_mass);
      EXPECT_EQ(r.total_mass, reference.total_mass);
      if (hvi::test::comm_rank(comm) == 0) {
        ASSERT_EQ(r.table.size(), reference.table.size());
        for (std::size_t k = 0; k < r.table.size(); ++k) {
          const auto &a = r.table[k], &b = reference.table[k];
          EXPECT_EQ(a.particles, b.particles);
          EXPECT_EQ(a.mass, b.mass);
          EXPECT_EQ(a.x, b.x);
          EXPECT_EQ(a.y, b.y);
          EXPECT_EQ(a.z, b.z);
          EXPECT_EQ(a.vx, b.vx);
          EXPECT_EQ(a.kinetic_energy, b.kinetic_energy);
        }
      }
    }
}

// hvi fragments on files: a CSV point cloud and an hvi-style .h5 of the known clouds.
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

void expect_table_file(const Scenario& s, const std::string& table) {
  std::vector<double> masses;
  for (const Expected& e : s.fragments) masses.push_back(e.mass);
  std::sort(masses.rbegin(), masses.rend());
  const auto rows = read_csv(table);
  ASSERT_EQ(rows.size(), masses.size() + 1);
  EXPECT_EQ(rows[0].size(), 11u);
  EXPECT_EQ(rows[0][0], "fragment");
  EXPECT_EQ(rows[0][10], "kinetic_energy");
  for (std::size_t k = 0; k < masses.size(); ++k) {
    EXPECT_EQ(std::stoll(rows[k + 1][0]), static_cast<long long>(k) + 1);
    EXPECT_DOUBLE_EQ(std::stod(rows[k + 1][2]), masses[k]);
  }
  const auto distribution = read_csv(hvi::analysis::distribution_path(table));
  ASSERT_GE(distribution.size(), 2u);
  EXPECT_EQ(distribution[0][0], "mass");
  EXPECT_EQ(distribution[0][1], "count_greater_or_equal");
  EXPECT_EQ(std::stoll(distribution.back()[1]), static_cast<long long>(masses.size()));
}

TEST(FragmentsCommand, CsvAndH5InputsOnAnyNumberOfRanks) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const std::string dir = hvi::test::scratch_dir("analysis_fragments_command", comm);
  const Scenario s = known_clouds();
  const Cloud& c = s.cloud;
  // CSV: rows in id order (ids are the row order for CSV input).
  {
    std::ostringstream csv;
    csv.precision(17);
    csv << "x,y,z,mass,vx,vy,vz\n";
    for (std::size_t i = 0; i < c.size(); ++i)
      csv << c.x[3 * i] << ',' << c.x[3 * i + 1] << ", " << c.x[3 * i + 2] << ',' << c.mass[i] << ',' << c.v[3 * i]
          << ',' << c.v[3 * i + 1] << ',' << c.v[3 * i + 2] << (i % 50 == 0 ? "\r\n\n" : "\n");
    hvi::test::write_text_file(dir + "/cloud.csv", csv.str(), comm);
  }
  for (const std::string method : {"connectivity", "dbscan"}) {
    hvi::analysis::FragmentsOptions o;
    o.input = dir + "/cloud.csv";
    o.method = method;
    o.eps = kEps;
    if (method == "dbscan") o.min_points = 3;
    o.csv = dir + "/csv_" + method + ".csv";
    EXPECT_EQ(hvi::analysis::run_fragments_command(o, comm), 0);
    if (hvi::test::comm_rank(comm) == 0) expect_table_file(s, *o.csv);
  }
  // .h5 with ids, velocities, smoothing lengths (default eps 1.2 x 1.25 = 1.5) and failed flags.
  {
    hvi::io::H5File file = hvi::io::H5File::create(dir + "/output_000003.h5", comm);
    const bool root = hvi::test::comm_rank(comm) == 0;
    auto rows = [&](const auto& v) { return std::span(v.data(), root ? v.size() : 0); };
    const std::vector<double> h(c.size(), 1.25);
    file.write_rows<std::uint64_t>("/particles/id", rows(c.id));
    file.write_rows<double>("/particles/position", rows(c.x), 3);
    file.write_rows<double>("/particles/velocity", rows(c.v), 3);
    file.write_rows<double>("/particles/mass", rows(c.mass));
    file.write_rows<double>("/particles/smoothing_length", rows(h));
    file.write_rows<std::uint8_t>("/particles/failed", rows(c.failed));
    file.close();
  }
  hvi::analysis::FragmentsOptions o;
  o.input = dir + "/output_000003.h5";
  EXPECT_EQ(hvi::analysis::run_fragments_command(o, comm), 0);
  if (hvi::test::comm_rank(comm) == 0) expect_table_file(s, dir + "/output_000003_fragments.csv");
}

TEST(FragmentsCommand, BadInputIsReportedOnEveryRank) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const std::string dir = hvi::test::scratch_dir("analysis_fragments_bad", comm);
  std::string text = "x,y,z,mass\n";
  for (int i = 0; i < 300; ++i) text += std::to_string(i) + ",0,0,1\n";
  text += "1,2,oops,1\n";  // line 302
  for (int i = 0; i < 300; ++i) text += std::to_string(i) + ",5,0,1\n";
  hvi::test::write_text_file(dir + "/bad.csv", text, comm);
  hvi::test::write_text_file(dir + "/header.csv", "x,y,mass\n1,2,3\n", comm);
  hvi::test::write_text_file(dir + "/mass.csv", "x,y,z,mass\n1,2,3,4\n1,2,3,-1\n", comm);
  auto message = [&](const std::string& file, std::optional<double> eps, std::optional<std::string> method) {
    hvi::analysis::FragmentsOptions o;
    o.input = dir + "/" + file;
    o.eps = eps;
    o.method = method;
    try {
      hvi::analysis::run_fragments_command(o, comm);
    } catch (const hvi::InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("bad.csv", 1.5, {}).find("bad.csv:302: error: 'z': expected a number, got 'oops'"), std::string::npos)
      << message("bad.csv", 1.5, {});
  EXPECT_NE(message("header.csv", 1.5, {}).find("header.csv:1: error: expected the header"), std::string::npos);
  EXPECT_NE(message("mass.csv", 1.5, {}).find("mass.csv:3: error: 'mass': must be positive"), std::string::npos);
  EXPECT_NE(message("missing.csv", 1.5, {}).find("cannot open file"), std::string::npos);
  EXPECT_NE(message("bad.csv", {}, {}).find("'--eps': is required for a CSV point cloud"), std::string::npos);
  EXPECT_NE(message("bad.csv", 1.5, std::string("kmeans")).find("'--method': expected connectivity or dbscan"),
            std::string::npos);
}

}  // namespace
