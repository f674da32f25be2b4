#include "hvi/analysis/fragment_files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "hvi/core/error.hpp"

namespace hvi::analysis {

namespace {

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw WriteError("cannot write " + path + errno_cause());
  return out;
}

void close_checked(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw WriteError("cannot write " + path + errno_cause());
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10e", value);
  return text;
}

}  // namespace

void write_fragment_table(const std::string& path, std::span<const FragmentRow> rows) {
  std::ofstream out = open_for_writing(path);
  out << "fragment,particles,mass,x,y,z,vx,vy,vz,speed,kinetic_energy\n";
  for (const FragmentRow& f : rows) {
    out << f.fragment << ',' << f.particles;
    for (const double v : {f.mass, f.x, f.y, f.z, f.vx, f.vy, f.vz, f.speed, f.kinetic_energy}) out << ',' << number(v);
    out << '\n';
  }
  close_checked(out, path);
}

void write_mass_distribution(const std::string& path, std::span<const FragmentRow> rows) {
  std::ofstream out = open_for_writing(path);
  out << "mass,count_greater_or_equal\n";
  // Equal masses share one point of the distribution: the count including all of them.
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (i + 1 == rows.size() || rows[i + 1].mass != rows[i].mass) out << number(rows[i].mass) << ',' << i + 1 << '\n';
  close_checked(out, path);
}

std::string distribution_path(const std::string& table_path) {
  std::filesystem::path path(table_path);
  return path.replace_filename(path.stem().string() + "_distribution.csv").string();
}

}  // namespace hvi::analysis
