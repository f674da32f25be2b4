// Cylindrical distribution (thesis 4.4.1, Fig. 4.7): the body is cut into slices along its axis
// and each slice into concentric rings with six more particles per ring. Spheres and revolved
// bodies use the radius at each slice's mid-plane, so the ring spacing varies a little from slice
// to slice ("particle size kept variable in a small range"), while each slice's particle volumes
// add up to the exact volume of the slice.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "distributions.hpp"
#include "hvi/geometry/ring_layout.hpp"
#include "solid_of_revolution.hpp"

namespace hvi::geometry {

namespace {

constexpr double kGoldenStep = std::numbers::phi - 1.0;    // (sqrt 5 - 1) / 2
constexpr double kSilverStep = std::numbers::sqrt2 - 1.0;  // sqrt 2 - 1

// Where ring `ring` of slice `slice` starts, as a fraction of its angular pitch. From one slice to
// the next every ring turns by the golden fraction (0.618) of its pitch, so neighbouring slices are
// offset by 0.38 of a pitch, and the golden step is the one whose multiples spread most evenly over
// the pitch: no slice comes back near the angles of a nearby slice, so no line of particles runs
// along the axis (the layers are "slightly shifted", Fig. 4.7). The silver step from ring to ring
// keeps the rings of a slice from all starting at angle zero, which would line them up into six
// radial spokes. 1, sqrt 2 and sqrt 5 are rationally independent: no two (slice, ring) pairs
// share a phase.
double ring_phase(long slice, long ring) {
  const double t = slice * kGoldenStep + ring * kSilverStep;
  return t - std::floor(t);
}

// Appends the particles of one slice, centred at axial position z with thickness dz.
void append_slice(const RingLayout& layout, long slice, double z, double dz, double slice_volume,
                  const AxisFrame& frame, ParticleCloud& cloud) {
  const double dr = layout.ring_spacing;
  // A section narrower than dx holds only its axis particle (a tip; sharp bodies are the limit of
  // the method, thesis 4.4.1). It is given at least the slice thickness as width, so its smoothing
  // length still reaches the particles of the neighbouring slices.
  const bool lone = layout.rings.size() == 1 && layout.rings.front().count == 1;
  const double radial = lone ? std::max(dr, dz) : dr;
  for (std::size_t k = 0; k < layout.rings.size(); ++k) {
    const Ring& ring = layout.rings[k];
    const double phase = ring_phase(slice, static_cast<long>(k));
    const double pitch = lone ? radial : ring.pitch;
    // Local spacing: geometric mean of the slice thickness, the ring spacing and the arc pitch,
    // the edges of the annulus sector the particle stands for.
    const double spacing = std::cbrt(dz * radial * pitch);
    for (int m = 0; m < ring.count; ++m) {
      const double angle = 2.0 * std::numbers::pi * (m + phase) / ring.count;
      cloud.position.push_back(
          frame.to_world({ring.radius * std::cos(angle), ring.radius * std::sin(angle), z}));
      cloud.volume.push_back(slice_volume * ring.area_fraction);
      cloud.spacing.push_back(spacing);
    }
  }
}

}  // namespace

ParticleCloud cylindrical_particles(const deck::Body& body) {
  const SolidOfRevolution solid(body.shape);
  const double dx = body.spacing;
  const double z0 = solid.z_begin();
  const double length = solid.z_end() - z0;
  const long slices = std::max(1L, std::lround(length / dx));
  const double dz = length / slices;
  ParticleCloud cloud;
  for (long j = 0; j < slices; ++j) {
    const double a = z0 + j * dz;
    const double b = j + 1 == slices ? solid.z_end() : z0 + (j + 1) * dz;
    // The exact volume of the slice, whatever its mid-plane radius: tips whose section is thinner
    // than dx still get their axis particle, and only slices of a zero-radius stretch get none.
    const double slice_volume = solid.volume(a, b);
    if (slice_volume <= 0.0) continue;
    const double z = 0.5 * (a + b);
    const double radius = solid.outer_radius(z);
    const RingLayout layout = solid.inner_radius() > 0.0
                                  ? tube_ring_layout(solid.inner_radius(), radius, dx)
                                  : solid_ring_layout(radius, dx);
    append_slice(layout, j, z, dz, slice_volume, solid.frame(), cloud);
  }
  return cloud;
}

}  // namespace hvi::geometry
