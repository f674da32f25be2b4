#pragma once
// One radiograph (radiograph.hpp): the camera that maps space to pixels and the image it makes of a
// scene.
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "radiograph_scene.hpp"

namespace hvi::analysis {

using Point3 = std::array<double, 3>;

// Pixels: x to the right along `right`, y down against `up`, (0, 0) the centre of the top-left
// pixel. A parallel beam along `beam`, or rays from `source` (source_distance > 0 before the plane
// through `center` normal to the beam) onto a detector plane detector_distance behind that plane,
// fixed in space. Detector coordinates are divided by the centre plane's magnification, so that
// `pixel` is metres per pixel in the centre plane and a point of that plane seen from the first
// anode (the source before `center`) lands where a parallel beam puts it.
struct Camera {
  Point3 center{0, 0, 0}, beam{0, 1, 0}, right{1, 0, 0}, up{0, 0, 1};
  double pixel = 1e-4;
  int width = 800, height = 600;
  double source_distance = 0.0, detector_distance = 0.0;
  Point3 source{0, 0, 0};

  // The camera of a beam along axis 0, 1 or 2 (y-beam: right +x, up +z; z: +x, +y; x: +y, +z).
  static Camera along_axis(int axis);
  // Frame k's anode: the source source_distance before the centre plane, k * spacing to the right.
  Camera for_anode(int k, double spacing) const;
  // The pixel coordinates of p, and the coordinates of p's projection in the centre plane
  // (right, up; metres from the centre).
  std::array<double, 2> plane(const Point3& p) const;
  std::array<double, 2> to_pixels(const Point3& p) const;
};

struct RenderSettings {
  std::map<int, double> mu;
  double default_mu = 0.03;
  double noise = 0.0;
  unsigned long long seed = 1;
  // Reference markers: points of the centre plane, drawn as dark dots of this radius (pixels).
  std::vector<Point3> markers;
  double marker_radius = 4.0;
};

// The transmitted intensity (1: open beam) as 16-bit samples, row by row from the top. `frame`
// seeds the noise, so each frame's is its own and the same on any rank.
std::vector<std::uint16_t> render(const Scene& scene, const Camera& camera, const RenderSettings& settings, int frame);

}  // namespace hvi::analysis
