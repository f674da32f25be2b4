// Rendering a radiograph (radiograph_render.hpp). Each mass point's mass is spread over the pixels
// with a Gaussian of 0.6 times its projected size (at least half a pixel), normalised on the pixels
// it reaches, so the image's areal density holds every point's mass exactly; the intensity follows
// Beer-Lambert's law, I = exp(-sum_m mu_m sigma_m) (thesis 5.2). Points a size apart then ripple the
// areal density by 2 exp(-2 pi^2 0.36) = 0.16 % (at half the size: 1.4 %, 5 % measured across a rod).
#include "radiograph_render.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace hvi::analysis {

namespace {

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Point3 minus(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

}  // namespace

Camera Camera::along_axis(int axis) {
  Camera c;
  static const Point3 unit[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  c.beam = unit[axis];
  c.right = axis == 0 ? unit[1] : unit[0];
  c.up = axis == 2 ? unit[1] : unit[2];
  return c;
}

Camera Camera::for_anode(int k, double spacing) const {
  Camera c = *this;
  for (int d = 0; d < 3; ++d) c.source[d] = center[d] - source_distance * beam[d] + k * spacing * right[d];
  return c;
}

std::array<double, 2> Camera::plane(const Point3& p) const {
  if (!(source_distance > 0)) {
    const Point3 r = minus(p, center);
    return {dot(r, right), dot(r, up)};
  }
  // Along the ray from the source to where it meets the detector, then back to centre-plane units.
  Point3 detector;
  for (int d = 0; d < 3; ++d) detector[d] = center[d] + detector_distance * beam[d];
  const Point3 ray = minus(p, source);
  const double t = dot(minus(detector, source), beam) / dot(ray, beam);
  Point3 r;
  for (int d = 0; d < 3; ++d) r[d] = source[d] + t * ray[d] - detector[d];
  const double magnification = (source_distance + detector_distance) / source_distance;
  return {dot(r, right) / magnification, dot(r, up) / magnification};
}

std::array<double, 2> Camera::to_pixels(const Point3& p) const {
  const auto [a, b] = plane(p);
  return {0.5 * (width - 1) + a / pixel, 0.5 * (height - 1) - b / pixel};
}

std::vector<std::uint16_t> render(const Scene& scene, const Camera& camera, const RenderSettings& settings, int frame) {
  const int w = camera.width, h = camera.height;
  std::vector<double> absorption(static_cast<std::size_t>(w) * h, 0.0);  // sum mu sigma
  std::vector<double> weight;
  for (const MassPoint& p : scene.points) {
    const auto mu = settings.mu.find(p.material);
    const double coefficient = mu == settings.mu.end() ? settings.default_mu : mu->second;
    // A point source magnifies a point nearer to it more than the centre plane (whose scale the
    // pixels have), its size too.
    double magnification = 1.0;
    if (camera.source_distance > 0)
      magnification = camera.source_distance / dot(minus(p.x, camera.source), camera.beam);
    const double sigma = std::max(0.6 * p.size * magnification / camera.pixel, 0.5);
    const auto [u, v] = camera.to_pixels(p.x);
    const int reach = static_cast<int>(std::ceil(3.0 * sigma));
    const int x0 = std::max(0, static_cast<int>(std::floor(u)) - reach), x1 = std::min(w - 1, static_cast<int>(std::ceil(u)) + reach);
    const int y0 = std::max(0, static_cast<int>(std::floor(v)) - reach), y1 = std::min(h - 1, static_cast<int>(std::ceil(v)) + reach);
    if (x0 > x1 || y0 > y1) continue;  // outside the image
    weight.assign(static_cast<std::size_t>(x1 - x0 + 1) * (y1 - y0 + 1), 0.0);
    double total = 0.0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double r2 = (x - u) * (x - u) + (y - v) * (y - v);
        const double g = r2 > 9.0 * sigma * sigma ? 0.0 : std::exp(-0.5 * r2 / (sigma * sigma));
        weight[static_cast<std::size_t>(y - y0) * (x1 - x0 + 1) + (x - x0)] = g;
        total += g;
      }
    if (!(total > 0)) continue;
    // sigma_m = mass / pixel area on the plane (magnified: the shadow's area grows by M^2).
    const double areal = coefficient * p.mass / (camera.pixel * camera.pixel) * magnification * magnification / total;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        absorption[static_cast<std::size_t>(y) * w + x] += areal * weight[static_cast<std::size_t>(y - y0) * (x1 - x0 + 1) + (x - x0)];
  }
  // Markers: tungsten-like dots, absorption 3 at the centre falling off over a pixel at the rim.
  for (const Point3& marker : settings.markers) {
    const auto [u, v] = camera.to_pixels(marker);
    const double r = settings.marker_radius;
    for (int y = std::max(0, static_cast<int>(v - r - 2)); y <= std::min(h - 1, static_cast<int>(v + r + 2)); ++y)
      for (int x = std::max(0, static_cast<int>(u - r - 2)); x <= std::min(w - 1, static_cast<int>(u + r + 2)); ++x) {
        const double d = std::hypot(x - u, y - v);
        absorption[static_cast<std::size_t>(y) * w + x] += 3.0 * std::clamp(r + 0.5 - d, 0.0, 1.0);
      }
  }
  std::mt19937_64 random(settings.seed * 1000003ULL + static_cast<unsigned long long>(frame));
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::uint16_t> samples(absorption.size());
  for (std::size_t i = 0; i < absorption.size(); ++i) {
    double intensity = std::exp(-absorption[i]);
    if (settings.noise > 0) intensity += settings.noise * normal(random);
    samples[i] = static_cast<std::uint16_t>(std::lround(65535.0 * std::clamp(intensity, 0.0, 1.0)));
  }
  return samples;
}

}  // namespace hvi::analysis
