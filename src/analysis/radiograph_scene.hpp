#pragma once
// What a radiograph sees of one field output (radiograph.hpp): mass points with a size, a material
// and a body. A particle is one point (its size the cube root of m / rho); an active element is
// eight, at the centres of its octants (the trilinear map at xi, eta, zeta = +-1/2), each with an
// eighth of its mass. Eroded elements are gone; failed particles stay (dust still absorbs). A
// particle keeps its fragment label when the output has one (the run's [fragments], output.md).
#include <array>
#include <string>
#include <vector>

namespace hvi::analysis {

struct MassPoint {
  std::array<double, 3> x;
  double mass = 0.0, size = 0.0;
  int material = 0, body = 0;
  long long fragment = -1;  // /particles/fragment when the run detected fragments, else -1
};

struct Scene {
  double time = 0.0;
  std::vector<MassPoint> points;
};

// Reads the output file on this process alone; InputError naming the file and dataset.
Scene read_scene(const std::string& path);

}  // namespace hvi::analysis
