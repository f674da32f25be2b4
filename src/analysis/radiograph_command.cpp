// `hvi radiograph` (radiograph.hpp): options, the frames of an output folder shared among the
// ranks, one camera for all of them, the PNGs and FXRIP's sequence file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "hvi/analysis/radiograph.hpp"
#include "hvi/core/error.hpp"
#include "hvi/core/log.hpp"
#include "hvi/io/png.hpp"
#include "radiograph_render.hpp"

namespace hvi::analysis {

namespace {

InputError radiograph_option_error(std::string_view option, const std::string& message) {
  return InputError({"command line", 0, 0}, std::string(option), message);
}

double parse_double(std::string_view option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
    throw radiograph_option_error(option, "expected a number, got '" + text + "'");
  return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

// The field outputs of a run folder in order, or the one file given.
std::vector<std::filesystem::path> frames_of(const std::string& input) {
  const std::filesystem::path path(input);
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) return {path};
  if (!std::filesystem::is_directory(path, error))
    throw InputError({input, 0, 0}, "", "no such output file or folder");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(path)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("output_", 0) == 0 && entry.path().extension() == ".h5") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError({input, 0, 0}, "", "holds no field outputs (output_NNNNNN.h5)");
  return files;
}

// Per frame, what rank 0 needs for the sequence file: time, the markers' pixels, per body and for
// the largest fragment (when the output labels fragments) its mass, centre (pixels) and
// principal-axis angle (radians, y up).
constexpr int kFrameHeader = 7;
int frame_record(int bodies) { return kFrameHeader + 4 * (bodies + 1); }

// Mass, centre and principal-axis angle of the points `group` puts in group g (-1: none).
template <class Group>
void describe_groups(const Scene& scene, const Camera& camera, int groups, Group group, double* out) {
  std::vector<double> m(groups, 0.0), su(groups, 0.0), sv(groups, 0.0);
  for (const MassPoint& p : scene.points) {
    const int g = group(p);
    if (g < 0) continue;
    const auto [u, v] = camera.to_pixels(p.x);
    m[g] += p.mass, su[g] += p.mass * u, sv[g] += p.mass * v;
  }
  std::vector<double> ixx(groups, 0.0), iyy(groups, 0.0), ixy(groups, 0.0);
  for (const MassPoint& p : scene.points) {
    const int g = group(p);
    if (g < 0) continue;
    const auto [u, v] = camera.to_pixels(p.x);
    const double a = u - su[g] / m[g], b = -(v - sv[g] / m[g]);  // y up
    ixx[g] += p.mass * a * a, iyy[g] += p.mass * b * b, ixy[g] += p.mass * a * b;
  }
  for (int g = 0; g < groups; ++g) {
    double* record = out + 4 * g;
    record[0] = m[g];
    if (!(m[g] > 0)) continue;
    record[1] = su[g] / m[g], record[2] = sv[g] / m[g];
    record[3] = 0.5 * std::atan2(2.0 * ixy[g], ixx[g] - iyy[g]);  // the axis of the largest spread
  }
}

void describe_bodies(const Scene& scene, const Camera& camera, int bodies, double* out) {
  describe_groups(scene, camera, bodies, [](const MassPoint& p) { return p.body; }, out);
  // The largest fragment: the label with the most mass (the lowest label of equal ones).
  std::map<long long, double> mass;
  for (const MassPoint& p : scene.points)
    if (p.fragment >= 0) mass[p.fragment] += p.mass;
  if (mass.empty()) return;
  long long largest = mass.begin()->first;
  for (const auto& [label, m] : mass)
    if (m > mass[largest]) largest = label;
  describe_groups(scene, camera, 1, [largest](const MassPoint& p) { return p.fragment == largest ? 0 : -1; },
                  out + 4 * bodies);
}

std::string json_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

}  // namespace

bool is_radiograph_option(std::string_view o) {
  return o == "--beam" || o == "--size" || o == "--pixel" || o == "--center" || o == "--mu" || o == "--noise" ||
         o == "--seed" || o == "--source-distance" || o == "--anode-spacing" || o == "--detector-distance";
}

void set_radiograph_option(RadiographOptions& options, std::string_view option, const std::string& value) {
  if (option == "--beam") {
    if (value != "x" && value != "y" && value != "z") throw radiograph_option_error(option, "expected x, y or z, got '" + value + "'");
    options.beam = value[0] - 'x';
  } else if (option == "--size") {
    const auto parts = split(value, ',');
    if (parts.size() != 2) throw radiograph_option_error(option, "expected W,H in pixels, got '" + value + "'");
    const double w = parse_double(option, parts[0]), h = parse_double(option, parts[1]);
    if (w != std::floor(w) || h != std::floor(h) || w < 16 || h < 16 || w > 16384 || h > 16384)
      throw radiograph_option_error(option, "W and H must be whole numbers of pixels in 16-16384, got '" + value + "'");
    options.width = static_cast<int>(w), options.height = static_cast<int>(h);
  } else if (option == "--pixel") {
    options.pixel = parse_double(option, value);
    if (!(*options.pixel > 0)) throw radiograph_option_error(option, "must be positive (metres per pixel)");
  } else if (option == "--center") {
    const auto parts = split(value, ',');
    if (parts.size() != 3) throw radiograph_option_error(option, "expected X,Y,Z in metres, got '" + value + "'");
    options.center = std::array<double, 3>{parse_double(option, parts[0]), parse_double(option, parts[1]),
                                           parse_double(option, parts[2])};
  } else if (option == "--mu") {
    for (const std::string& item : split(value, ',')) {
      const auto pair = split(item, '=');
      if (pair.size() != 2) throw radiograph_option_error(option, "expected MATERIAL_INDEX=M2_PER_KG,..., got '" + item + "'");
      const double index = parse_double(option, pair[0]), mu = parse_double(option, pair[1]);
      if (index < 0 || index != std::floor(index)) throw radiograph_option_error(option, "a material index is a whole number >= 0, got '" + pair[0] + "'");
      if (mu < 0) throw radiograph_option_error(option, "an attenuation coefficient must not be negative, got '" + pair[1] + "'");
      options.mu[static_cast<int>(index)] = mu;
    }
  } else if (option == "--noise") {
    options.noise = parse_double(option, value);
    if (options.noise < 0) throw radiograph_option_error(option, "must not be negative");
  } else if (option == "--seed") {
    const double seed = parse_double(option, value);
    if (seed < 0 || seed != std::floor(seed)) throw radiograph_option_error(option, "expected a whole number >= 0, got '" + value + "'");
    options.seed = static_cast<unsigned long long>(seed);
  } else if (option == "--source-distance") {
    options.source_distance = parse_double(option, value);
    if (options.source_distance < 0) throw radiograph_option_error(option, "must not be negative (0: a parallel beam)");
  } else if (option == "--anode-spacing") {
    options.anode_spacing = parse_double(option, value);
  } else if (option == "--detector-distance") {
    options.detector_distance = parse_double(option, value);
    if (options.detector_distance < 0) throw radiograph_option_error(option, "must not be negative");
  }
}

int run_radiograph_command(const RadiographOptions& options, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (options.anode_spacing != 0 && options.source_distance <= 0)
    throw radiograph_option_error("--anode-spacing", "needs --source-distance (the anodes are point sources)");
  if (options.detector_distance != 0 && options.source_distance <= 0)
    throw radiograph_option_error("--detector-distance", "needs --source-distance (a parallel beam has no magnification)");
  const std::vector<std::filesystem::path> files = frames_of(options.input);
  const int frames = static_cast<int>(files.size());
  // Frame f on rank f mod size; every rank reads its own (InputError is agreed below).
  std::vector<Scene> scenes;
  std::string failure;
  try {
    for (int f = rank; f < frames; f += size) scenes.push_back(read_scene(files[f].string()));
  } catch (const InputError& e) {
    failure = e.what();
  }
  int failed = failure.empty() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, comm);
  if (failed) {
    // The lowest failing rank's message for everybody.
    int from = failure.empty() ? size : rank;
    MPI_Allreduce(MPI_IN_PLACE, &from, 1, MPI_INT, MPI_MIN, comm);
    int length = static_cast<int>(failure.size());
    MPI_Bcast(&length, 1, MPI_INT, from, comm);
    failure.resize(length);
    MPI_Bcast(failure.data(), length, MPI_CHAR, from, comm);
    throw InputError(failure);
  }
  // One camera for all frames: the scene's box over every frame, unless given.
  Camera camera = Camera::along_axis(options.beam);
  camera.width = options.width, camera.height = options.height;
  camera.source_distance = options.source_distance;
  camera.detector_distance = options.detector_distance;
  double box[6] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL};  // -max stored as min
  int bodies = 0;
  for (const Scene& s : scenes)
    for (const MassPoint& p : s.points) {
      for (int d = 0; d < 3; ++d) box[d] = std::min(box[d], p.x[d]), box[3 + d] = std::min(box[3 + d], -p.x[d]);
      bodies = std::max(bodies, p.body + 1);
    }
  MPI_Allreduce(MPI_IN_PLACE, box, 6, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(MPI_IN_PLACE, &bodies, 1, MPI_INT, MPI_MAX, comm);
  if (bodies == 0) throw InputError({options.input, 0, 0}, "", "the outputs hold no particles and no active elements");
  for (int d = 0; d < 3; ++d) camera.center[d] = options.center ? (*options.center)[d] : 0.5 * (box[d] - box[3 + d]);
  const double extent_right = std::abs(camera.right[0] * (-box[3] - box[0]) + camera.right[1] * (-box[4] - box[1]) +
                                       camera.right[2] * (-box[5] - box[2]));
  const double extent_up = std::abs(camera.up[0] * (-box[3] - box[0]) + camera.up[1] * (-box[4] - box[1]) +
                                    camera.up[2] * (-box[5] - box[2]));
  camera.pixel = options.pixel.value_or(std::max({extent_right / (0.8 * camera.width), extent_up / (0.8 * camera.height), 1e-9}));
  RenderSettings settings;
  settings.mu = options.mu;
  settings.default_mu = options.default_mu;
  settings.noise = options.noise;
  settings.seed = options.seed;
  // Three markers in the centre plane near the image's corners (fixed in space: they move in the
  // images only with the anode).
  const double px = camera.pixel, half_w = 0.5 * camera.width * px, half_h = 0.5 * camera.height * px;
  for (const auto& [a, b] : {std::pair{-0.85, 0.8}, std::pair{0.85, 0.8}, std::pair{0.0, -0.85}})
    settings.markers.push_back({camera.center[0] + a * half_w * camera.right[0] + b * half_h * camera.up[0],
                                camera.center[1] + a * half_w * camera.right[1] + b * half_h * camera.up[1],
                                camera.center[2] + a * half_w * camera.right[2] + b * half_h * camera.up[2]});
  const std::filesystem::path out =
      options.out.empty() ? std::filesystem::path(files[0]).parent_path() / "radiographs" : std::filesystem::path(options.out);
  if (rank == 0) {
    std::error_code ignored;
    std::filesystem::create_directories(out, ignored);
  }
  MPI_Barrier(comm);
  const int record = frame_record(bodies);
  std::vector<double> records(static_cast<std::size_t>(frames) * record, 0.0);
  std::string write_failure;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const int f = rank + static_cast<int>(k) * size;
    const Camera view = camera.source_distance > 0 ? camera.for_anode(f, options.anode_spacing) : camera;
    const std::vector<std::uint16_t> image = render(scenes[k], view, settings, f);
    const std::string name = "radiograph_" + files[f].stem().string().substr(7) + ".png";
    if (write_failure.empty()) write_failure = io::write_png16((out / name).string(), view.width, view.height, image);
    double* r = &records[static_cast<std::size_t>(f) * record];
    r[0] = scenes[k].time;
    for (int m = 0; m < 3; ++m) {
      const auto [u, v] = view.to_pixels(settings.markers[m]);
      r[1 + 2 * m] = u, r[2 + 2 * m] = v;
    }
    describe_bodies(scenes[k], view, bodies, r + kFrameHeader);
  }
  int write_failed = write_failure.empty() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &write_failed, 1, MPI_INT, MPI_MAX, comm);
  if (write_failed) throw WriteError("a radiograph could not be written in " + out.string() + (write_failure.empty() ? "" : ": " + write_failure));
  MPI_Reduce(rank == 0 ? MPI_IN_PLACE : records.data(), records.data(), static_cast<int>(records.size()), MPI_DOUBLE, MPI_SUM, 0, comm);
  std::string json_failure;
  if (rank == 0) {
    std::ostringstream json;
    json << "{\"source\": \"hvi radiograph " << options.input << "\",\n \"pixel_scale\": " << json_number(camera.pixel)
         << ",\n \"beam\": \"" << static_cast<char>('x' + options.beam) << "\",\n \"frames\": [";
    for (int f = 0; f < frames; ++f) {
      const double* r = &records[static_cast<std::size_t>(f) * record];
      json << (f ? ",\n  " : "\n  ") << "{\"image\": \"radiograph_" << files[f].stem().string().substr(7)
           << ".png\", \"time\": " << json_number(r[0]) << ", \"refs\": [[" << json_number(r[1]) << ", " << json_number(r[2]) << "], ["
           << json_number(r[3]) << ", " << json_number(r[4]) << "], [" << json_number(r[5]) << ", " << json_number(r[6]) << "]]}";
    }
    json << "],\n \"truth\": {\"frames\": [";
    std::vector<double> previous(bodies + 1, 0.0);
    // A principal axis is known up to half a turn: take the one nearest the last frame's.
    auto entry = [&](const double* group, int g, int f) {
      double angle = group[3];
      if (f > 0) angle += std::numbers::pi * std::round((previous[g] - angle) / std::numbers::pi);
      previous[g] = angle;
      return "\"mass\": " + json_number(group[0]) + ", \"centre_px\": [" + json_number(group[1]) + ", " + json_number(group[2]) +
             "], \"angle_deg\": " + json_number(angle * 180.0 / std::numbers::pi);
    };
    for (int f = 0; f < frames; ++f) {
      const double* r = &records[static_cast<std::size_t>(f) * record];
      json << (f ? ",\n  " : "\n  ") << "{\"time\": " << json_number(r[0]) << ", \"bodies\": [";
      for (int b = 0; b < bodies; ++b)
        json << (b ? ", " : "") << "{\"body\": " << b << ", " << entry(r + kFrameHeader + 4 * b, b, f) << "}";
      json << "]";
      const double* fragment = r + kFrameHeader + 4 * bodies;
      if (fragment[0] > 0) json << ", \"largest_fragment\": {" << entry(fragment, bodies, f) << "}";
      json << "}";
    }
    json << "]}}\n";
    std::ofstream file(out / "sequence.json");
    file << json.str();
    file.flush();
    if (!file) json_failure = "cannot write " + (out / "sequence.json").string();
  }
  agree_on_root_write_failure(json_failure, comm);
  log_info("radiographs: " + std::to_string(frames) + " frame(s) of " + std::to_string(camera.width) + " x " +
           std::to_string(camera.height) + " px at " + json_number(camera.pixel) + " m per pixel in " + out.string() +
           " (sequence.json for scripts/fxrip)");
  return kExitOk;
}

}  // namespace hvi::analysis
