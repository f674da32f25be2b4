#include "hvi/driver/particle_setup.hpp"

#include <algorithm>
#include <cmath>

#include "hvi/contact/walls.hpp"
#include "hvi/geometry/particles_from_shape.hpp"
#include "hvi/material/damage.hpp"
#include "hvi/material/explosive_burn.hpp"
#include "hvi/material/eos.hpp"

namespace hvi::driver {

namespace {

void apply_initial_conditions(const deck::Model& model, sph::ParticleSet& p, MPI_Comm comm) {
  const std::size_t n = p.n_owned;
  const auto x0 = p.f64(p.col.initial_position);
  const auto body = p.i32(p.col.body);
  const auto mass = p.f64(p.col.mass);
  auto v = p.f64(p.col.velocity);
  auto e = p.f64(p.col.internal_energy);
  for (const deck::Initial& init : model.initials) {
    double local_mass = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (body[i] == init.body && geometry::in_region(init.region, &x0[3 * i])) local_mass += mass[i];
    double region_mass = 0.0;
    MPI_Allreduce(&local_mass, &region_mass, 1, MPI_DOUBLE, MPI_SUM, comm);
    for (std::size_t i = 0; i < n; ++i) {
      if (body[i] != init.body || !geometry::in_region(init.region, &x0[3 * i])) continue;
      if (init.velocity || init.angular_velocity) {
        const deck::Vec3 now = init.velocity_at(&x0[3 * i], {v[3 * i], v[3 * i + 1], v[3 * i + 2]});
        for (int c = 0; c < 3; ++c) v[3 * i + c] = now[c];
      }
      if (init.internal_energy && region_mass > 0.0) e[i] += *init.internal_energy / region_mass;
    }
  }
}

void apply_constraints(const deck::Model& model, sph::ParticleSet& p) {
  const std::size_t n = p.n_owned;
  const auto x0 = p.f64(p.col.initial_position);
  const auto body = p.i32(p.col.body);
  auto mask = p.u8(p.col.fix_mask);
  auto fixed_v = p.f64(p.col.fix_velocity);
  auto v = p.f64(p.col.velocity);
  for (const deck::Boundary& bc : model.boundaries)
    for (std::size_t i = 0; i < n; ++i) {
      if (body[i] != bc.body || !geometry::in_region(bc.region, &x0[3 * i])) continue;
      for (int c = 0; c < 3; ++c) {
        if (!bc.fix[c]) continue;
        mask[i] |= static_cast<std::uint8_t>(1u << c);
        fixed_v[3 * i + c] = bc.velocity[c];
        v[3 * i + c] = bc.velocity[c];
      }
    }
}

}  // namespace

void create_particles(const deck::Model& model, const std::vector<material::MaterialModel>& materials,
                      sph::ParticleSet& p, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);

  std::vector<geometry::ParticleCloud> clouds;
  std::vector<std::size_t> first_id;
  std::size_t total = 0;
  for (const deck::Body& body : model.bodies) {
    // FE bodies are meshed by FemDomain; they keep their place (no particles) so body indices hold.
    clouds.push_back(body.method == deck::Method::Fem ? geometry::ParticleCloud{}
                                                      : geometry::generate_particles(body));
    first_id.push_back(total);
    total += clouds.back().position.size();
  }
  const std::size_t lo = total * static_cast<std::size_t>(rank) / size;
  const std::size_t hi = total * static_cast<std::size_t>(rank + 1) / size;
  p.table.resize(hi - lo);
  p.n_owned = hi - lo;

  auto id = p.id();
  auto body_of = p.i32(p.col.body);
  auto material_of = p.i32(p.col.material);
  auto x = p.f64(p.col.position), x0 = p.f64(p.col.initial_position), v = p.f64(p.col.velocity);
  auto mass = p.f64(p.col.mass), spacing = p.f64(p.col.spacing), rho = p.f64(p.col.density);
  auto radius = p.f64(p.col.contact_radius);
  auto h = p.f64(p.col.smoothing_length), h0 = p.f64(p.col.initial_smoothing_length);
  auto T = p.f64(p.col.temperature);
  auto damage = p.f64(p.col.damage), critical_work = p.f64(p.col.critical_work);
  auto lighting = p.f64(p.col.lighting_time), e = p.f64(p.col.internal_energy);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const deck::Body& body = model.bodies[b];
    const material::MaterialModel& mat = materials[body.material];
    const geometry::ParticleCloud& cloud = clouds[b];
    const std::size_t begin = std::max(lo, first_id[b]);
    const std::size_t end = std::min(hi, first_id[b] + cloud.position.size());
    for (std::size_t g = begin; g < end; ++g) {
      const std::size_t i = g - lo, k = g - first_id[b];
      id[i] = g;
      body_of[i] = static_cast<std::int32_t>(b);
      material_of[i] = body.material;
      for (int c = 0; c < 3; ++c) {
        x[3 * i + c] = x0[3 * i + c] = cloud.position[k][c];
        v[3 * i + c] = body.velocity[c];
      }
      mass[i] = mat.rho0 * cloud.volume[k];
      spacing[i] = cloud.spacing[k];
      radius[i] = contact::contact_radius(model.walls, cloud.position[k].data(), cloud.spacing[k]);
      rho[i] = mat.rho0;
      // One smoothing length per body: h_factor times the deck spacing (thesis 3.3.4).
      h[i] = h0[i] = model.sph.h_factor * body.spacing;
      T[i] = mat.thermal.room_temperature;
      damage[i] = material::initial_damage(mat.damage, g, cloud.position[k].data());
      critical_work[i] = -1.0;
      lighting[i] = mat.is_explosive() ? material::lighting_time(model.detonations, static_cast<int>(b),
                                                                 cloud.position[k].data(),
                                                                 mat.explosive.detonation_velocity)
                                       : HUGE_VAL;
      // An explosive starts with its detonation energy E0 (per unit initial volume, 4.1.27).
      if (mat.eos.params.kind == deck::EosKind::Jwl) e[i] = mat.eos.params.E0 / mat.rho0;
    }
  }
  apply_initial_conditions(model, p, comm);
  apply_constraints(model, p);

  // Unburnt explosive has no pressure yet (F = 0).
  auto pressure = p.f64(p.col.pressure);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    pressure[i] = materials[material_of[i]].is_explosive()
                      ? 0.0
                      : material::eos_pressure(materials[material_of[i]].eos, rho[i], e[i]);
}

}  // namespace hvi::driver
