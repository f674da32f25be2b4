// Fragment detection on one process (fragments.hpp) against brute force over all pairs: DBSCAN
// (core, border and noise points, the border rule "smallest label among the core neighbours",
// dust) and connectivity (with and without failed particles) on small random clouds of dense blobs
// in sparse noise, shuffled ids, far-flung points; and the union-find against a naive labelling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <vector>

#include "hvi/analysis/fragments.hpp"
#include "hvi/analysis/union_find.hpp"
#include "hvi/core/field_table.hpp"

namespace {

using hvi::analysis::ClusterOptions;
using hvi::analysis::FragmentResult;

struct Cloud {
  std::vector<double> x, mass, v;
  std::vector<std::uint64_t> id;
  std::vector<std::uint8_t> failed;
  std::size_t size() const { return id.size(); }
};

// Blobs of different densities in uniform noise; masses are small multiples of 1/4 (exact sums),
// ids a random permutation of a sparse set.
Cloud random_cloud(int seed, int blobs, int per_blob, int noise, double failed_fraction = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Cloud c;
  auto add = [&](double px, double py, double pz) {
    c.x.insert(c.x.end(), {px, py, pz});
    c.mass.push_back(0.25 * static_cast<double>(1 + rng() % 8));
    for (int k = 0; k < 3; ++k) c.v.push_back(100.0 * (u(rng) - 0.5));
    c.failed.push_back(u(rng) < failed_fraction);
  };
  for (int b = 0; b < blobs; ++b) {
    const double cx = u(rng), cy = u(rng), cz = u(rng), spread = 0.02 + 0.05 * u(rng);
    for (int i = 0; i < per_blob; ++i) add(cx + spread * g(rng), cy + spread * g(rng), cz + spread * g(rng));
  }
  for (int i = 0; i < noise; ++i) add(u(rng), u(rng), u(rng));
  c.id.resize(c.mass.size());
  std::iota(c.id.begin(), c.id.end(), 0);
  for (auto& id : c.id) id = 3 * id + 11;
  std::shuffle(c.id.begin(), c.id.end(), rng);
  return c;
}

FragmentResult run(const Cloud& c, const ClusterOptions& options) {
  hvi::FieldTable table;  // the halo only needs the row count: one rank, no ghosts
  table.add_column("position", hvi::FieldType::F64, 3, hvi::kPersistent);
  table.resize(c.size());
  hvi::parallel::HaloPlan halo;
  halo.build(table, c.size(), {}, MPI_COMM_SELF);
  hvi::analysis::PointSet points;
  points.n_owned = c.size();
  points.position = c.x;
  points.id = c.id;
  points.mass = c.mass;
  points.velocity = c.v;
  points.failed = c.failed;
  return hvi::analysis::find_fragments(points, halo, options, MPI_COMM_SELF);
}

// Brute-force reference: cluster label per point (smallest id among the cluster's core points, or
// points for connectivity), ~0 for noise.
constexpr std::uint64_t kNoise = ~std::uint64_t{0};

bool close(const Cloud& c, std::size_t a, std::size_t b, double eps) {
  const double dx = c.x[3 * a] - c.x[3 * b], dy = c.x[3 * a + 1] - c.x[3 * b + 1], dz = c.x[3 * a + 2] - c.x[3 * b + 2];
  return dx * dx + dy * dy + dz * dz < eps * eps;
}

// Labels of the components of the graph over `member` points with edges `linked`.
template <class Linked>
std::vector<std::uint64_t> component_labels(const Cloud& c, const std::vector<bool>& member, Linked linked) {
  const std::size_t n = c.size();
  std::vector<int> comp(n, -1);
  std::vector<std::uint64_t> comp_label;
  for (std::size_t s = 0; s < n; ++s) {
    if (!member[s] || comp[s] >= 0) continue;
    const int k = static_cast<int>(comp_label.size());
    comp_label.push_back(c.id[s]);
    std::vector<std::size_t> stack{s};
    comp[s] = k;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      comp_label[k] = std::min(comp_label[k], c.id[a]);
      for (std::size_t b = 0; b < n; ++b)
        if (member[b] && comp[b] < 0 && linked(a, b)) {
          comp[b] = k;
          stack.push_back(b);
        }
    }
  }
  std::vector<std::uint64_t> label(n, kNoise);
  for (std::size_t a = 0; a < n; ++a)
    if (comp[a] >= 0) label[a] = comp_label[comp[a]];
  return label;
}

struct Reference {
  std::vector<std::uint64_t> label;
  int core = 0, border = 0, noise = 0;
};

Reference brute_force_dbscan(const Cloud& c, const ClusterOptions& o) {
  const std::size_t n = c.size();
  std::vector<bool> in(n), core(n);
  for (std::size_t a = 0; a < n; ++a) in[a] = !(o.skip_failed && c.failed[a]);
  for (std::size_t a = 0; a < n; ++a) {
    if (!in[a]) continue;
    int count = 0;
    for (std::size_t b = 0; b < n; ++b) count += in[b] && close(c, a, b, o.eps);
    core[a] = count >= o.min_points;
  }
  Reference ref;
  ref.label = component_labels(c, core, [&](std::size_t a, std::size_t b) { return close(c, a, b, o.eps); });
  for (std::size_t a = 0; a < n; ++a) {
    if (core[a]) {
      ++ref.core;
      continue;
    }
    if (in[a])
      for (std::size_t b = 0; b < n; ++b)
        if (core[b] && close(c, a, b, o.eps)) ref.label[a] = std::min(ref.label[a], ref.label[b]);
    ++(ref.label[a] == kNoise ? ref.noise : ref.border);
  }
  return ref;
}

std::vector<std::uint64_t> brute_force_connectivity(const Cloud& c, const ClusterOptions& o) {
  const std::vector<bool> all(c.size(), true);
  return component_labels(c, all, [&](std::size_t a, std::size_t b) {
    return close(c, a, b, o.eps) && !(o.skip_failed && (c.failed[a] || c.failed[b]));
  });
}

// Numbers reference clusters like find_fragments (mass descending, then label) and compares every
// point's fragment and every table row. Centroids are resolved to 2^-62 of the largest |m x| of
// the cloud (fixed-point sums), so far-flung clouds need a larger `position_tolerance`.
void expect_same_fragments(const Cloud& c, const std::vector<std::uint64_t>& label, int dust, const FragmentResult& got,
                           double position_tolerance = 1e-12) {
  std::map<std::uint64_t, std::vector<std::size_t>> members;
  for (std::size_t a = 0; a < c.size(); ++a)
    if (label[a] != kNoise) members[label[a]].push_back(a);
  struct Expected {
    std::uint64_t label;
    double mass, mx[3], mv[3];
    std::int64_t particles;
  };
  std::vector<Expected> fragments;
  for (const auto& [l, rows] : members) {
    if (static_cast<int>(rows.size()) < dust) continue;
    Expected e{l, 0.0, {0, 0, 0}, {0, 0, 0}, static_cast<std::int64_t>(rows.size())};
    for (const std::size_t a : rows) {
      e.mass += c.mass[a];
      for (int k = 0; k < 3; ++k) {
        e.mx[k] += c.mass[a] * c.x[3 * a + k];
        e.mv[k] += c.mass[a] * c.v[3 * a + k];
      }
    }
    fragments.push_back(e);
  }
  std::sort(fragments.begin(), fragments.end(),
            [](const Expected& a, const Expected& b) { return a.mass != b.mass ? a.mass > b.mass : a.label < b.label; });
  std::map<std::uint64_t, std::int64_t> id_of_label;
  for (std::size_t f = 0; f < fragments.size(); ++f) id_of_label[fragments[f].label] = static_cast<std::int64_t>(f) + 1;

  ASSERT_EQ(got.fragments, static_cast<std::int64_t>(fragments.size()));
  ASSERT_EQ(got.table.size(), fragments.size());
  std::int64_t dust_particles = static_cast<std::int64_t>(c.size());
  for (std::size_t f = 0; f < fragments.size(); ++f) {
    const auto& row = got.table[f];
    const Expected& e = fragments[f];
    EXPECT_EQ(row.fragment, static_cast<std::int64_t>(f) + 1);
    EXPECT_EQ(row.particles, e.particles);
    EXPECT_EQ(row.mass, e.mass);
    EXPECT_NEAR(row.x, e.mx[0] / e.mass, position_tolerance);
    EXPECT_NEAR(row.z, e.mx[2] / e.mass, position_tolerance);
    EXPECT_NEAR(row.vy, e.mv[1] / e.mass, 1e-10);
    dust_particles -= e.particles;
  }
  EXPECT_EQ(got.dust_particles, dust_particles);
  for (std::size_t a = 0; a < c.size(); ++a) {
    const auto it = id_of_label.find(label[a]);
    ASSERT_EQ(got.fragment[a], it == id_of_label.end() ? 0 : it->second) << "point " << a << " id " << c.id[a];
  }
}

TEST(AnalysisUnionFind, MatchesNaiveRelabelling) {
  std::mt19937_64 rng(5);
  const int n = 500;
  hvi::analysis::UnionFind sets(n);
  std::vector<int> naive(n);
  std::iota(naive.begin(), naive.end(), 0);
  for (int step = 0; step < 400; ++step) {
    const int a = static_cast<int>(rng() % n), b = static_cast<int>(rng() % n);
    const bool merged = naive[a] != naive[b];
    EXPECT_EQ(sets.unite(a, b), merged);
    const int from = naive[b], to = naive[a];
    for (int& l : naive)
      if (l == from) l = to;
    if (step % 50 != 0) continue;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; j += 7) {
        ASSERT_EQ(sets.find(i) == sets.find(j), naive[i] == naive[j]);
      }
  }
}

TEST(AnalysisDbscan, MatchesBruteForceWithCoreBorderAndNoise) {
  for (const int seed : {1, 2, 3, 4}) {
    const Cloud c = random_cloud(seed, 6, 120, 300);
    for (const int min_points : {1, 2, 4, 9}) {
      ClusterOptions o;
      o.method = ClusterOptions::Dbscan;
      o.eps = 0.035;
      o.min_points = min_points;
      o.dust = seed % 2 ? 1 : 5;
      const Reference ref = brute_force_dbscan(c, o);
      if (min_points == 4) {
        EXPECT_GT(ref.core, 100) << "the cloud should have core points";
        EXPECT_GT(ref.border, 10) << "the cloud should have border points";
        EXPECT_GT(ref.noise, 50) << "the cloud should have noise";
      }
      SCOPED_TRACE("seed " + std::to_string(seed) + " min_points " + std::to_string(min_points));
      expect_same_fragments(c, ref.label, o.dust, run(c, o));
    }
  }
}

TEST(AnalysisDbscan, BorderPointJoinsTheClusterWithTheSmallestLabel) {
  // Two lines of five points 0.1 apart, eps 0.25, min_points 4, and a point B 0.2 beyond the end
  // of each: B sees only the two line ends and itself (not core), and both ends are core (with B
  // they see four points). B joins the line whose smallest core id is smaller.
  Cloud c;
  auto add = [&](double x, std::uint64_t id) {
    c.x.insert(c.x.end(), {x, 0.0, 0.0});
    c.mass.push_back(1.0);
    c.v.insert(c.v.end(), {0.0, 0.0, 0.0});
    c.failed.push_back(0);
    c.id.push_back(id);
  };
  for (int i = 0; i < 5; ++i) add(0.1 * i, 50 + i);        // rows 0-4, core ids 51-54
  add(0.6, 7);                                             // row 5: B, the smallest id of all
  for (int i = 0; i < 5; ++i) add(0.8 + 0.1 * i, 20 + i);  // rows 6-10, core ids 20-23
  ClusterOptions o;
  o.method = ClusterOptions::Dbscan;
  o.eps = 0.25;
  o.min_points = 4;
  o.dust = 1;
  const Reference ref = brute_force_dbscan(c, o);
  EXPECT_EQ(ref.core, 8);
  EXPECT_EQ(ref.border, 3);
  const FragmentResult r = run(c, o);
  ASSERT_EQ(r.fragments, 2);
  EXPECT_EQ(r.fragment[5], 1);
  EXPECT_EQ(r.fragment[6], 1);
  EXPECT_EQ(r.fragment[0], 2);
  EXPECT_EQ(r.table[0].particles, 6);
  expect_same_fragments(c, ref.label, o.dust, r);
}

TEST(AnalysisConnectivity, MatchesBruteForceWithAndWithoutFailedParticles) {
  for (const int seed : {7, 8, 9}) {
    const Cloud c = random_cloud(seed, 5, 150, 250, 0.1);
    for (const bool skip_failed : {false, true})
      for (const int dust : {0, 2, 10}) {
        ClusterOptions o;
        o.eps = 0.03;
        o.dust = dust;
        o.skip_failed = skip_failed;
        SCOPED_TRACE("seed " + std::to_string(seed) + " skip_failed " + std::to_string(skip_failed));
        expect_same_fragments(c, brute_force_connectivity(c, o), dust, run(c, o));
      }
  }
}

TEST(AnalysisConnectivity, FarFlungPointsAndDuplicates) {
  // Points 10^15 eps apart need more than 64 bits of cell coordinates: the cells grow, the result
  // stays exact. Duplicated positions (distance 0) are linked.
  Cloud c = random_cloud(11, 3, 40, 20);
  for (std::size_t i = 0; i < 10; ++i) {
    c.x[3 * i] += 1e12;
    c.x[3 * i + 2] -= 3e11;
  }
  for (int k = 0; k < 3; ++k) c.x[3 * 20 + k] = c.x[3 * 21 + k];
  for (const auto method : {ClusterOptions::Connectivity, ClusterOptions::Dbscan}) {
    ClusterOptions o;
    o.method = method;
    o.eps = 0.03;
    o.dust = 1;
    const auto label = method == ClusterOptions::Dbscan ? brute_force_dbscan(c, o).label : brute_force_connectivity(c, o);
    expect_same_fragments(c, label, o.dust, run(c, o), 1e-5);
  }
}

}  // namespace
