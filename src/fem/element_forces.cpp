#include "hvi/fem/element_forces.hpp"

#include <cmath>
#include <cstddef>

#include "element_kernels.hpp"
#include "hex_lanes.hpp"

namespace hvi::fem {

namespace {

bool finite_forces(const HexVectors& f) {
  double sum = 0.0;
  for (int I = 0; I < 8; ++I) sum += f.x[I] + f.y[I] + f.z[I];
  return std::isfinite(sum);
}

std::uint8_t erosion_reasons(const ElementOutcome& out, const ErosionLimits& limits) {
  if (out.inverted || !finite_forces(out.force) || !std::isfinite(out.time_step)) return kErodedInverted;
  std::uint8_t reasons = 0;
  if (limits.erode_failed && out.failed) reasons |= kErodedFailed;
  if (out.plastic_strain > limits.max_plastic_strain) reasons |= kErodedPlasticStrain;
  if (out.time_step < limits.min_time_step) reasons |= kErodedTimeStep;
  return reasons;
}

// Where an element's nodal forces go: added to the node's row, or stored at the corner's place in
// the interface buffer of the corner sum plan (ElementForceInput::corner_slot). Every element
// deposits at each of its nodes, an eroded one 0: a node's sum then has the same terms whether it
// is taken here or, on another partition, by the plan.
struct Deposit {
  const std::int64_t* conn;
  const std::int32_t* slot;  // null: every corner adds
  double* node_force;
  double* interface_force;

  void operator()(std::size_t e, const HexVectors* force) const {
    for (int I = 0; I < 8; ++I) {
      const double f[3] = {force ? force->x[I] : 0.0, force ? force->y[I] : 0.0, force ? force->z[I] : 0.0};
      const std::int32_t s = slot ? slot[8 * e + I] : -1;
      if (s < 0) {
        double* to = node_force + 3 * conn[8 * e + I];
        for (int c = 0; c < 3; ++c) to[c] += f[c];
      } else {
        double* to = interface_force + 3 * static_cast<std::ptrdiff_t>(s);
        for (int c = 0; c < 3; ++c) to[c] = f[c];
      }
    }
  }
};

// The kernel of an element with these settings (ElementForceInput::body_settings).
deck::ElementKind kernel_of(bool eight_points, const ElementForceInput& in, const deck::FemSettings& settings) {
  if (!eight_points) return deck::ElementKind::OnePoint;
  if (in.body_settings.empty() && settings.element == deck::ElementKind::OnePoint) return deck::ElementKind::BBar;
  return settings.element;
}

ElementOutcome calc_element(deck::ElementKind kind, const ElementStep& step, const ElementArrays& arrays,
                            std::size_t e) {
  switch (kind) {
    case deck::ElementKind::BBar: return calc_bbar_hex(step, arrays, e);
    case deck::ElementKind::AssumedStrain: return calc_assumed_strain_hex(step, arrays, e);
    case deck::ElementKind::OnePoint: break;
  }
  return calc_one_point_hex(step, arrays, e);
}

}  // namespace

ElementForceResult calc_forces_for_elements(const ElementForceInput& in, ElementSet& elements,
                                            std::span<double> node_force) {
  ElementForceResult result;
  const ElementArrays arrays = ElementArrays::of(elements);
  const std::int64_t* conn = elements.connectivity().data();
  const std::int32_t* material = elements.i32(elements.col.material).data();
  const std::int32_t* body = elements.i32(elements.col.body).data();
  std::uint8_t* eroded = elements.u8(elements.col.eroded).data();
  const double* X = in.node_position.data();
  const double* V = in.node_velocity.data();
  const bool eight_points = elements.formulation() == ElementFormulation::EightPoint;
  const double half_dt = 0.5 * in.dt;
  const Deposit deposit{conn, in.corner_slot.empty() ? nullptr : in.corner_slot.data(), node_force.data(),
                        in.interface_force.data()};

  HexVectors x, x_mid, v;
  for (std::size_t e = in.first; e < in.last; ++e) {
    if (eroded[e]) {
      deposit(e, nullptr);
      continue;
    }
    const std::int64_t* nodes = conn + 8 * e;
    // Gathered into vector registers and stored whole (hex_lanes.hpp: the kernels load them whole).
    Lanes xl[3], vl[3];
    for (int I = 0; I < 8; ++I) {
      const std::int64_t n = 3 * nodes[I];
      for (int c = 0; c < 3; ++c) {
        xl[c][I] = X[n + c];
        vl[c][I] = V[n + c];
      }
    }
    double* const xs[3] = {x.x, x.y, x.z};
    double* const vs[3] = {v.x, v.y, v.z};
    double* const ms[3] = {x_mid.x, x_mid.y, x_mid.z};
    for (int c = 0; c < 3; ++c) {
      store_lanes(xl[c], xs[c]);
      store_lanes(vl[c], vs[c]);
      store_lanes(xl[c] - half_dt * vl[c], ms[c]);
    }
    const deck::FemSettings& settings = in.body_settings.empty() ? in.settings : in.body_settings[body[e]];
    const ElementStep step{x, x_mid, v, in.dt, in.time, in.materials[material[e]], settings};
    const ElementOutcome out = calc_element(kernel_of(eight_points, in, settings), step, arrays, e);
    if (const std::uint8_t reasons = erosion_reasons(out, in.erosion)) {
      eroded[e] = reasons;
      ++result.newly_eroded;
      deposit(e, nullptr);
      continue;
    }
    deposit(e, &out.force);
    result.hourglass_work += out.hourglass_work;
    if (!in.body_hourglass_work.empty()) in.body_hourglass_work[body[e]] += out.hourglass_work;
    if (out.time_step < result.min_time_step) {
      result.min_time_step = out.time_step;
      result.min_time_step_element = static_cast<std::int64_t>(e);
    }
  }
  return result;
}

}  // namespace hvi::fem
