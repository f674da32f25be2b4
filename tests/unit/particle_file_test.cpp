// SPH bodies from a particle file (shape kind "particle_file", docs/deck.md): positions, volumes and
// the spacing as written, and bad files or keys refused at their line or key.
#include <gtest/gtest.h>

#include <cmath>

#include "hvi/geometry/particles_from_shape.hpp"
#include "test_support.hpp"

namespace {

std::string deck_with(const std::string& body_keys) {
  return "[run]\nend_time = 1e-6\n[[material]]\nname = \"steel\"\ninclude = \"materials/steel_elastic.toml\"\n"
         "[[body]]\nname = \"cloud\"\nmaterial = \"steel\"\nspacing = 1e-3\n" + body_keys;
}

hvi::deck::Model parse_with(const std::string& dir, const std::string& csv, const std::string& body_keys) {
  hvi::test::write_text_file(dir + "/cloud.csv", csv);
  return hvi::test::parse_deck_text(dir, "deck.toml", deck_with(body_keys));
}

std::string error_of(const std::string& name, const std::string& csv, const std::string& body_keys) {
  const std::string dir = hvi::test::scratch_dir("particle_file_" + name);
  try {
    const hvi::deck::Model model = parse_with(dir, csv, body_keys);
    hvi::geometry::generate_particles(model.bodies[0]);
  } catch (const hvi::InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kShape = "shape = { kind = \"particle_file\", file = \"cloud.csv\", scale = 1e-3 }\n";

TEST(ParticleFile, PositionsVolumesAndSpacingInMetres) {
  const std::string dir = hvi::test::scratch_dir("particle_file_read");
  const hvi::deck::Model model =
      parse_with(dir, "# two particles in mm\nx,y,z,volume\n0,0,0,1\n\n2, 0.5 ,-1,8\n", kShape);
  const hvi::geometry::ParticleCloud cloud = hvi::geometry::generate_particles(model.bodies[0]);
  ASSERT_EQ(cloud.position.size(), 2u);
  EXPECT_DOUBLE_EQ(cloud.position[1][0], 2e-3);
  EXPECT_DOUBLE_EQ(cloud.position[1][2], -1e-3);
  EXPECT_DOUBLE_EQ(cloud.volume[1], 8e-9);
  EXPECT_DOUBLE_EQ(cloud.spacing[1], 2e-3) << "the cube root of the volume";
}

TEST(ParticleFile, BadFilesAndKeysAreRefusedWhereTheyAre) {
  EXPECT_NE(error_of("header", "x,y,z\n0,0,0\n", kShape).find("cloud.csv:1: error: the first line must be the header"),
            std::string::npos);
  EXPECT_NE(error_of("number", "x,y,z,volume\n0,0,0,1\n0,zero,0,1\n", kShape)
                .find("cloud.csv:3: error: expected a number for y, got 'zero'"),
            std::string::npos);
  EXPECT_NE(error_of("volume", "x,y,z,volume\n0,0,0,-1\n", kShape).find("cloud.csv:2: error: a particle's volume must be positive"),
            std::string::npos);
  EXPECT_NE(error_of("empty", "x,y,z,volume\n", kShape).find("holds no particles"), std::string::npos);
  EXPECT_NE(error_of("fem", "x,y,z,volume\n0,0,0,1\n", "method = \"fem\"\n" + kShape).find("it needs method = \"sph\""),
            std::string::npos);
  EXPECT_NE(error_of("distribution", "x,y,z,volume\n0,0,0,1\n", "distribution = \"lattice\"\n" + kShape)
                .find("the particle file places the particles"),
            std::string::npos);
}

}  // namespace
