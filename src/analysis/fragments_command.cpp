#include "hvi/analysis/fragments_command.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "hvi/analysis/fragment_files.hpp"
#include "hvi/analysis/fragments.hpp"
#include "hvi/analysis/slab_decomposition.hpp"
#include "hvi/core/error.hpp"
#include "hvi/core/log.hpp"
#include "point_cloud_input.hpp"

namespace hvi::analysis {

namespace {

constexpr double kEpsPerSmoothingLength = 1.2;
constexpr long long kDefaultDust = 2, kDefaultMinPoints = 4;
constexpr int kLargestShown = 5;

InputError option_error(std::string_view option, const std::string& message) {
  return InputError({"command line", 0, 0}, std::string(option), message);
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Everything about the clustering that does not depend on the data.
ClusterOptions check_options(const FragmentsOptions& options) {
  ClusterOptions cluster;
  cluster.skip_failed = options.skip_failed;
  const std::string method = options.method.value_or("connectivity");
  if (method == "dbscan")
    cluster.method = ClusterOptions::Dbscan;
  else if (method != "connectivity")
    throw option_error("--method", "expected connectivity or dbscan, got '" + method + "'");
  if (options.min_points && cluster.method != ClusterOptions::Dbscan)
    throw option_error("--min-points", "only applies to --method dbscan");
  const long long min_points = options.min_points.value_or(kDefaultMinPoints);
  if (min_points < 1 || min_points > INT_MAX) throw option_error("--min-points", "must be between 1 and " + std::to_string(INT_MAX));
  cluster.min_points = static_cast<int>(min_points);
  cluster.dust = static_cast<int>(std::min<long long>(options.dust.value_or(kDefaultDust), INT_MAX));
  if (options.eps && !(*options.eps > 0.0)) throw option_error("--eps", "must be positive");
  return cluster;
}

enum class InputKind { HviOutput, Csv };

InputKind input_kind(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".h5" || extension == ".hdf5") return InputKind::HviOutput;
  if (extension == ".csv") return InputKind::Csv;
  throw InputError({path, 0, 0}, "", "unknown input type '" + extension +
                                         "' (expected an hvi output .h5 or a .csv point cloud)");
}

std::string table_path(const FragmentsOptions& options) {
  if (options.csv) return *options.csv;
  std::filesystem::path path(options.input);
  return path.replace_filename(path.stem().string() + "_fragments.csv").string();
}

// Rank 0 writes; every rank learns whether it worked, so all throw alike.
void write_files(const std::string& table, const std::string& distribution, const FragmentResult& result,
                 MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string failure;
  if (rank == 0) {
    try {
      write_fragment_table(table, result.table);
      write_mass_distribution(distribution, result.table);
    } catch (const std::exception& error) {
      failure = error.what();
    }
  }
  int length = static_cast<int>(failure.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  failure.resize(length);
  MPI_Bcast(failure.data(), length, MPI_CHAR, 0, comm);
  if (!failure.empty()) throw option_error("--csv", failure);
}

struct Timings {
  double read = 0, distribute = 0, cluster = 0, write = 0;
  double total() const { return read + distribute + cluster + write; }
};

std::string summary(const FragmentsOptions& options, const ClusterOptions& cluster, const std::string& eps_origin,
                    const FragmentResult& result, const std::string& table, const std::string& distribution,
                    const Timings& time, int ranks) {
  auto percent = [&](double mass) { return format("%.2f %%", result.total_mass > 0 ? 100.0 * mass / result.total_mass : 0.0); };
  std::string text = "hvi fragments: " + options.input + " (" + std::to_string(result.particles) + " particles, " +
                     std::to_string(ranks) + (ranks == 1 ? " rank)\n" : " ranks)\n");
  text += "  method:    " + std::string(cluster.method == ClusterOptions::Dbscan ? "dbscan" : "connectivity") +
          ", eps " + format("%.4e m", cluster.eps) + eps_origin;
  if (cluster.method == ClusterOptions::Dbscan) text += ", min-points " + std::to_string(cluster.min_points);
  text += ", dust: clusters of fewer than " + std::to_string(cluster.dust) + " particles\n";
  double fragment_mass = 0.0;
  std::int64_t fragment_particles = 0;
  for (const FragmentRow& f : result.table) {
    fragment_mass += f.mass;
    fragment_particles += f.particles;
  }
  text += "  fragments: " + std::to_string(result.fragments) + " (" + std::to_string(fragment_particles) +
          " particles, " + percent(fragment_mass) + " of the mass " + format("%.4e kg", result.total_mass) + ")\n";
  if (!result.table.empty()) {
    text += "  largest:  ";
    for (std::size_t i = 0; i < result.table.size() && i < kLargestShown; ++i)
      text += " #" + std::to_string(i + 1) + " " + format("%.4e kg", result.table[i].mass) + " (" +
              std::to_string(result.table[i].particles) + ")";
    text += "\n";
  }
  text += "  dust:      " + std::to_string(result.dust_particles) + " particles, " + format("%.4e kg", result.dust_mass) +
          ", " + percent(result.dust_mass) + " of the mass\n";
  text += "  wrote:     " + table + ", " + distribution + "\n";
  text += "  time:      read " + format("%.3f s", time.read) + ", distribute " + format("%.3f s", time.distribute) +
          ", cluster " + format("%.3f s", time.cluster) + " (" + std::to_string(result.merge_rounds) +
          " label rounds), write " + format("%.3f s", time.write) + "; " +
          format("%.3e", result.particles / std::max(time.total(), 1e-9) / ranks) + " points/s per rank";
  return text;
}

}  // namespace

bool is_fragments_option(std::string_view option) {
  return option == "--method" || option == "--eps" || option == "--min-points" || option == "--dust" ||
         option == "--csv" || option == "--bodies";
}

void set_fragments_option(FragmentsOptions& options, std::string_view option, const std::string& value) {
  auto count = [&]() {
    char* end = nullptr;
    const long long n = std::strtoll(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || n < 0) throw option_error(option, "expected a non-negative integer, got '" + value + "'");
    return n;
  };
  if (option == "--method") {
    options.method = value;
  } else if (option == "--eps") {
    char* end = nullptr;
    const double eps = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(eps)) throw option_error(option, "expected a number, got '" + value + "'");
    options.eps = eps;
  } else if (option == "--min-points") {
    options.min_points = count();
  } else if (option == "--dust") {
    options.dust = count();
  } else if (option == "--csv") {
    options.csv = value;
  } else if (option == "--bodies") {
    std::vector<int> bodies;
    std::size_t begin = 0;
    while (begin <= value.size()) {
      const std::size_t comma = std::min(value.find(',', begin), value.size());
      const std::string item = value.substr(begin, comma - begin);
      char* end = nullptr;
      const long body = std::strtol(item.c_str(), &end, 10);
      if (item.empty() || *end != '\0' || body < 0 || body > INT_MAX)
        throw option_error(option, "expected body indices like 0,2, got '" + value + "'");
      bodies.push_back(static_cast<int>(body));
      begin = comma + 1;
    }
    options.bodies = bodies;
  } else {
    throw option_error(option, "is not an option of hvi fragments");
  }
}

int run_fragments_command(const FragmentsOptions& options, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  ClusterOptions cluster = check_options(options);
  const InputKind kind = input_kind(options.input);
  if (kind == InputKind::Csv && options.bodies)
    throw option_error("--bodies", "only applies to an hvi output (.h5), whose /particles/body names the bodies");
  if (kind == InputKind::Csv && !options.eps)
    throw option_error("--eps", "is required for a CSV point cloud (it has no smoothing lengths to derive it from)");
  Timings time;
  auto lap = [&, start = std::chrono::steady_clock::now()]() mutable {
    MPI_Barrier(comm);
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start).count();
    start = now;
    return seconds;
  };

  detail::PointCloud cloud = kind == InputKind::Csv ? detail::read_csv_points(options.input, comm)
                                                    : detail::read_hvi_output(options.input, comm,
                                                                              options.bodies ? &*options.bodies : nullptr);
  time.read = lap();
  std::string eps_origin;
  if (options.eps) {
    cluster.eps = *options.eps;
  } else if (cloud.median_smoothing_length) {
    cluster.eps = kEpsPerSmoothingLength * *cloud.median_smoothing_length;
    eps_origin = " (" + format("%.1f", kEpsPerSmoothingLength) + " x the median smoothing length)";
  } else {
    throw option_error("--eps", "is required: " + options.input + " has no /particles/smoothing_length to derive it from");
  }

  parallel::HaloPlan halo;
  distribute_in_slabs(cloud.table, cloud.n_owned, cloud.position, cluster.eps, halo, comm);
  time.distribute = lap();

  const FieldTable& t = cloud.table;
  PointSet points;
  points.n_owned = cloud.n_owned;
  points.position = t.get<double>(cloud.position);
  points.id = t.get<std::uint64_t>(cloud.id);
  points.mass = t.get<double>(cloud.mass);
  if (cloud.velocity >= 0) points.velocity = t.get<double>(cloud.velocity);
  if (cloud.failed >= 0) points.failed = t.get<std::uint8_t>(cloud.failed);
  if (cloud.excluded >= 0) points.excluded = t.get<std::uint8_t>(cloud.excluded);
  const FragmentResult result = find_fragments(points, halo, cluster, comm);
  time.cluster = lap();

  const std::string table = table_path(options), distribution = distribution_path(table);
  write_files(table, distribution, result, comm);
  time.write = lap();
  log_info(summary(options, cluster, eps_origin, result, table, distribution, time, size));
  return kExitOk;
}

}  // namespace hvi::analysis
