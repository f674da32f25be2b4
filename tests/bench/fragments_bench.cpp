// Fragment detection throughput (issue "Performance", thesis 4.5): N points in a few thousand
// blobs (jittered cubic lattices, spacing 1 mm, smoothing length 1.3 mm as hvi writes them) plus
// 5 % dust scattered through the domain are written to an hvi-style output file; then `hvi
// fragments` (run_fragments_command) runs end to end on it: read, distribute, cluster, write the
// table. Prints the command's summary (with its phase times) and points per second per core.
//   mpirun -n 1 build/tests/bench/fragments_bench [points] [blobs] [connectivity|dbscan] [dir]
//   mpirun -n 2 build/tests/bench/fragments_bench 10000000 4000
// Defaults: 10^6 points, 2000 blobs, connectivity, the current directory (the file is removed
// afterwards). The generated cloud is the same for any number of ranks.
#include <mpi.h>
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hvi/analysis/fragments_command.hpp"
#include "hvi/core/log.hpp"
#include "hvi/io/h5file.hpp"

namespace {

constexpr double kSpacing = 1e-3, kDustFraction = 0.05;

// A reproducible uniform number in [0, 1) from (point, stream): the cloud does not depend on ranks.
double hashed_uniform(std::uint64_t point, std::uint64_t stream) {
  std::uint64_t z = point * 0x9e3779b97f4a7c15ULL + stream * 0xbf58476d1ce4e5b9ULL + 0x94d049bb133111ebULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1p-53;
}

struct Cloud {
  std::vector<std::uint64_t> id;
  std::vector<double> position, velocity, mass, smoothing_length;
  std::vector<std::uint8_t> failed;
};

// Points [first, first + count) of the global cloud: blob points first (blob b holds points
// [b * per_blob, (b + 1) * per_blob)), then dust.
Cloud make_points(std::int64_t total, int blobs, std::int64_t first, std::int64_t count) {
  const std::int64_t dust = static_cast<std::int64_t>(kDustFraction * total);
  const std::int64_t per_blob = (total - dust) / blobs;
  const std::int64_t in_blobs = per_blob * blobs;
  const int edge = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(per_blob))));
  const int grid = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(blobs))));
  const double pitch = (edge + 4) * kSpacing;  // blobs 4 spacings apart: separate for eps < 4 dx
  const double domain = grid * pitch;
  Cloud c;
  c.id.reserve(count);
  c.position.reserve(3 * count);
  c.velocity.reserve(3 * count);
  c.mass.reserve(count);
  c.smoothing_length.reserve(count);
  c.failed.reserve(count);
  for (std::int64_t p = first; p < first + count; ++p) {
    double x[3];
    if (p < in_blobs) {
      const std::int64_t b = p / per_blob, k = p % per_blob;
      const std::int64_t cell[3] = {k % edge, (k / edge) % edge, k / (static_cast<std::int64_t>(edge) * edge)};
      const std::int64_t at[3] = {b % grid, (b / grid) % grid, b / (static_cast<std::int64_t>(grid) * grid)};
      for (int d = 0; d < 3; ++d)
        x[d] = at[d] * pitch + (cell[d] + 0.1 * (hashed_uniform(p, d) - 0.5)) * kSpacing;
    } else {
      for (int d = 0; d < 3; ++d) x[d] = domain * hashed_uniform(p, d);
    }
    c.id.push_back(static_cast<std::uint64_t>(p));
    c.position.insert(c.position.end(), x, x + 3);
    for (int d = 0; d < 3; ++d) c.velocity.push_back(100.0 * (hashed_uniform(p, 3 + d) - 0.5));
    c.mass.push_back(7.85e-6);
    c.smoothing_length.push_back(1.3 * kSpacing);
    c.failed.push_back(0);
  }
  return c;
}

void write_cloud(const std::string& path, std::int64_t total, int blobs, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::int64_t first = total * rank / size, count = total * (rank + 1) / size - first;
  const Cloud c = make_points(total, blobs, first, count);
  hvi::io::H5File file = hvi::io::H5File::create(path, comm);
  file.write_rows<std::uint64_t>("/particles/id", c.id);
  file.write_rows<double>("/particles/position", c.position, 3);
  file.write_rows<double>("/particles/velocity", c.velocity, 3);
  file.write_rows<double>("/particles/mass", c.mass);
  file.write_rows<double>("/particles/smoothing_length", c.smoothing_length);
  file.write_rows<std::uint8_t>("/particles/failed", c.failed);
  file.close();
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t points = argc > 1 ? std::atoll(argv[1]) : 1000000;
  const int blobs = argc > 2 ? std::atoi(argv[2]) : 2000;
  const std::string method = argc > 3 ? argv[3] : "connectivity";
  const std::string dir = argc > 4 ? argv[4] : ".";
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  hvi::Log::instance().set_comm(PETSC_COMM_WORLD);
  const std::string path = dir + "/fragments_bench_" + std::to_string(points) + ".h5";
  write_cloud(path, points, blobs, PETSC_COMM_WORLD);

  hvi::analysis::FragmentsOptions options;
  options.input = path;
  options.method = method;
  MPI_Barrier(PETSC_COMM_WORLD);
  const auto start = std::chrono::steady_clock::now();
  hvi::analysis::run_fragments_command(options, PETSC_COMM_WORLD);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rank == 0) {
    std::printf("fragments_bench: %lld points, %d blobs, %s on %d rank(s): %.3f s end to end, %.3e points/s per core\n",
                static_cast<long long>(points), blobs, method.c_str(), size, seconds, points / seconds / size);
    std::filesystem::remove(path);
    std::filesystem::remove(dir + "/fragments_bench_" + std::to_string(points) + "_fragments.csv");
    std::filesystem::remove(dir + "/fragments_bench_" + std::to_string(points) + "_fragments_distribution.csv");
  }
  PetscFinalize();
  return 0;
}
