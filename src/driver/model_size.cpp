#include "hvi/driver/model_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "hvi/core/error.hpp"
#include "hvi/core/format.hpp"
#include "hvi/geometry/particles_from_shape.hpp"

namespace hvi::driver {

namespace {

bool uniform_mesh(const deck::Shape& shape) {
  switch (shape.kind) {
    case deck::ShapeKind::Box:
      return !shape.grading;
    case deck::ShapeKind::Cylinder:
    case deck::ShapeKind::Sphere:
    case deck::ShapeKind::Revolved:
      return true;
    default:
      return false;
  }
}

// Items of one body: volume / spacing^3 (an FE body with a non-uniform mesh, a mesh or particle
// file: 0).
double body_items(const deck::Body& body) {
  if (body.method == deck::Method::Fem && !uniform_mesh(body.shape)) return 0.0;
  if (body.shape.kind == deck::ShapeKind::MeshFile || body.shape.kind == deck::ShapeKind::ParticleFile) return 0.0;
  return geometry::shape_volume(body.shape) / (body.spacing * body.spacing * body.spacing);
}

// MemAvailable of this node in bytes (0: unknown, not Linux).
double available_memory() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kilobytes = 0.0;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit)
    if (key == "MemAvailable:") return kilobytes * 1024.0;
  return 0.0;
}

std::string gigabytes(double bytes) { return format("%.3g GB", bytes / 1e9); }

std::string count(double n) { return format(n < 1e6 ? "%.0f" : "%.3g", n); }

}  // namespace

std::string describe_model_size(const ModelSize& size, int ranks) {
  return "memory: about " + gigabytes(size.bytes) + " (" + gigabytes(size.bytes / ranks) + " per rank) for about " +
         count(size.particles) + " particles and " + count(size.elements) + " elements" +
         (size.elements_known ? "" : " (graded, biased and imported meshes not counted)");
}

ModelSize estimate_model_size(const deck::Model& model) {
  ModelSize size;
  for (const deck::Body& body : model.bodies) {
    const double n = body_items(body);
    if (body.method == deck::Method::Sph) {
      size.particles += n;
    } else {
      size.elements += n;
      if (n == 0.0) size.elements_known = false;
    }
  }
  size.bytes = size.particles * kBytesPerParticle + size.elements * kBytesPerElement;
  return size;
}

void refuse_models_that_cannot_fit(const deck::Model& model, const ModelSize& size, MPI_Comm comm) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int node_ranks = 1, node_rank = 0;
  MPI_Comm_size(node, &node_ranks);
  MPI_Comm_rank(node, &node_rank);
  MPI_Comm_free(&node);
  // Every rank decides on the same figures: the smallest node's memory per rank.
  double per_rank_available = available_memory() / node_ranks;
  if (per_rank_available <= 0.0) per_rank_available = std::numeric_limits<double>::max();
  MPI_Allreduce(MPI_IN_PLACE, &per_rank_available, 1, MPI_DOUBLE, MPI_MIN, comm);

  const double per_rank = size.bytes / ranks;
  const double items_per_rank = (size.particles + size.elements) / ranks;
  // Neighbour lists and halo plans index rows with 32-bit offsets.
  const bool too_many = items_per_rank > 0.5 * static_cast<double>(std::numeric_limits<std::int32_t>::max());
  if (per_rank <= per_rank_available && !too_many) return;

  std::string largest;
  double largest_items = 0.0;
  for (const deck::Body& body : model.bodies)
    if (body_items(body) > largest_items) {
      largest_items = body_items(body);
      largest = "[[body]] '" + body.name + "' (" + body.where.file + ":" + std::to_string(body.where.line) +
                "): " + count(largest_items) + (body.method == deck::Method::Sph ? " particles" : " elements") +
                " at spacing " + format("%g m", body.spacing);
    }
  throw InputError("the model will not fit: about " + count(size.particles) + " particles and " +
                   count(size.elements) + " elements need about " + gigabytes(size.bytes) + " (" +
                   gigabytes(per_rank) + " per rank on " + std::to_string(ranks) +
                   (ranks == 1 ? " rank" : " ranks") + "), " +
                   (too_many ? "more items per rank than 32-bit offsets hold"
                             : "more than the " + gigabytes(per_rank_available) + " per rank this machine has available") +
                   ". The largest is " + largest +
                   ". Is a size or the spacing in another unit (the deck is in metres)? Otherwise use more ranks.");
}

}  // namespace hvi::driver
