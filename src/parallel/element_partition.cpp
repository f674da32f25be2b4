#include "hvi/parallel/element_partition.hpp"

#include <metis.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hvi::parallel {

namespace {

std::vector<std::int32_t> metis_dual_partition(std::span<const std::int64_t> connectivity, std::int64_t n_nodes,
                                               int parts) {
  idx_t ne = static_cast<idx_t>(connectivity.size() / 8), nn = static_cast<idx_t>(n_nodes);
  std::vector<idx_t> eptr(ne + 1), eind(connectivity.begin(), connectivity.end());
  for (idx_t e = 0; e <= ne; ++e) eptr[e] = 8 * e;
  idx_t ncommon = 4, nparts = parts, objval = 0;
  std::vector<idx_t> epart(ne, 0), npart(nn, 0);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // deterministic
  options[METIS_OPTION_NUMBERING] = 0;
  const int status = METIS_PartMeshDual(&ne, &nn, eptr.data(), eind.data(), nullptr, nullptr, &ncommon, &nparts,
                                        nullptr, options, &objval, epart.data(), npart.data());
  if (status != METIS_OK) throw std::runtime_error("METIS_PartMeshDual failed with status " + std::to_string(status));
  return {epart.begin(), epart.end()};
}

}  // namespace

std::vector<std::int32_t> partition_elements(std::span<const std::int64_t> connectivity, std::int64_t n_nodes,
                                             MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::int64_t n = static_cast<std::int64_t>(connectivity.size() / 8);
  std::vector<std::int32_t> part(static_cast<std::size_t>(n), 0);
  if (size == 1 || n == 0) return part;
  // METIS wants at least a few elements per part; a tiny mesh is cut into id blocks instead.
  if (n < 4 * static_cast<std::int64_t>(size)) {
    for (std::int64_t e = 0; e < n; ++e) part[e] = static_cast<std::int32_t>(e * size / n);
    return part;
  }
  int failed = 0;
  if (rank == 0) {
    try {
      part = metis_dual_partition(connectivity, n_nodes, size);
    } catch (const std::runtime_error&) {
      failed = 1;
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, comm);
  if (failed) throw std::runtime_error("METIS could not partition the hexahedral mesh");
  MPI_Bcast(part.data(), static_cast<int>(n), MPI_INT32_T, 0, comm);
  return part;
}

std::vector<std::int32_t> node_owners(std::span<const std::int64_t> connectivity,
                                      std::span<const std::int32_t> element_rank, std::int64_t n_nodes) {
  std::vector<std::int32_t> owner(static_cast<std::size_t>(n_nodes), -1);
  for (std::size_t e = 0; e < element_rank.size(); ++e)
    for (int I = 0; I < 8; ++I) {
      std::int32_t& o = owner[static_cast<std::size_t>(connectivity[8 * e + I])];
      o = o < 0 ? element_rank[e] : std::min(o, element_rank[e]);
    }
  return owner;
}

}  // namespace hvi::parallel
