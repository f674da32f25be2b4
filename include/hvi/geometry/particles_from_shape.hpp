#pragma once
// Particle distributions for SPH bodies (thesis 4.4.1): positions and per-particle volumes.
// Deterministic: the same body gives the same particles in the same order on every rank.
#include <array>
#include <vector>

#include "hvi/deck/model.hpp"

namespace hvi::geometry {

using Vec3 = std::array<double, 3>;

struct ParticleCloud {
  std::vector<Vec3> position;
  std::vector<double> volume;   // sums to the shape's volume (to round-off for box, cylinder, tube,
                                // sphere and revolved; see shape_volume)
  std::vector<double> spacing;  // local particle spacing (edge of the cell the particle represents):
                                // lattice: dx (box: geometric mean of its three cell edges);
                                // cylindrical: geometric mean of slice thickness, ring spacing and
                                // arc pitch (the axis particle: dr for the pitch; a slice holding only
                                // its axis particle: its section diameter, at least the thickness)
};

// Exact volume of a shape (revolved: exact for the piecewise-linear profile).
double shape_volume(const deck::Shape& shape);

// Is point p inside the closed shape? Used for [[boundary]] / [[initial]] regions and lattice cuts.
bool shape_contains(const deck::Shape& shape, const Vec3& p);

// A [[boundary]] or [[initial]] region holds x (no region: the whole body).
inline bool in_region(const std::optional<deck::Shape>& region, const double* x) {
  return !region || shape_contains(*region, {x[0], x[1], x[2]});
}
// A perforated plate's test in its own frame (axis_frame.hpp): inside the plate, outside every hole.
bool perforated_plate_contains_local(const deck::Shape& plate, const Vec3& local);

// Generates the particles of an SPH body: body.distribution on body.shape with body.spacing.
// Throws InputError (at body.where) for combinations that cannot be generated: a spacing that is
// not positive or too coarse to put a single particle in the shape (key "spacing"), a shape without
// volume ("shape"), a cylindrical distribution on a box ("distribution"), a graded box
// ("shape.grading": grading is for FE meshes).
ParticleCloud generate_particles(const deck::Body& body);

}  // namespace hvi::geometry
