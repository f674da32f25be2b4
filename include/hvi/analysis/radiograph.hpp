#pragma once
// `hvi radiograph OUTPUT [--out DIR] [--beam x|y|z] [--size W,H] [--pixel M] [--center X,Y,Z]
//                 [--mu I=M2_PER_KG,...] [--noise SIGMA] [--seed N] [--source-distance L]
//                 [--anode-spacing D] [--detector-distance E]`
// Synthetic flash X-ray images of hvi field outputs (thesis 5.2, docs/fxrip.md): for every
// output_NNNNNN.h5 of OUTPUT (a run's folder, or one file) a 16-bit greyscale PNG of the
// transmitted intensity I = exp(-sum mu_m sigma_m), sigma_m the areal density (kg/m^2) of material m
// along the beam, mu_m its mass attenuation coefficient (m^2/kg, --mu by material index; default
// 0.03, steel's near 100 keV), plus three reference markers fixed in space and optional Gaussian
// detector noise. The beam is parallel along --beam, or leaves a point source --source-distance
// before the image's centre plane (an anode) for a detector --detector-distance behind it; with
// --anode-spacing frame k's anode sits k D to the side, as the anodes of multi-anode cinematography
// (5.2.2) do, so each frame sees its own parallax, the markers (in the centre plane, near the
// object, as the thesis places them) too.
// DIR/sequence.json is FXRIP's sequence file (times, pixel scale, the markers' pixels) with, under
// "truth", each body's projected centre of mass and the angle of the principal axis of its
// projected mass (degrees, counter-clockwise on the image, unwrapped over the frames), and the
// same for the largest fragment when the outputs label fragments (the run's [fragments]).
// Frames are shared among the ranks; the images are the same on any rank count.
#include <mpi.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace hvi::analysis {

struct RadiographOptions {
  std::string input;
  std::string out;                    // default <OUTPUT folder>/radiographs
  int beam = 1;                       // axis index 0, 1, 2 (x, y, z)
  int width = 800, height = 600;      // pixels
  std::optional<double> pixel;        // m per pixel; default: every frame's bodies fit in 80 % of the image
  std::optional<std::array<double, 3>> center;  // the image centre; default the middle of all frames' bodies
  std::map<int, double> mu;           // by material index
  double default_mu = 0.03;
  double noise = 0.0;                 // standard deviation, a fraction of the open-beam intensity
  unsigned long long seed = 1;
  double source_distance = 0.0;       // 0: a parallel beam
  double anode_spacing = 0.0;
  double detector_distance = 0.0;
};

bool is_radiograph_option(std::string_view option);
// Stores the value of such an option; InputError ({"command line"}, option, ...) for a bad value.
void set_radiograph_option(RadiographOptions& options, std::string_view option, const std::string& value);

// Collective; returns the exit code. InputError for a missing or malformed input.
int run_radiograph_command(const RadiographOptions& options, MPI_Comm comm);

}  // namespace hvi::analysis
