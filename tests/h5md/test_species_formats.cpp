// A mixture's species in every trajectory format (docs/formats.md): H5MD species / mass /
// diameter, the extended-XYZ species, masses and radius columns and the LAMMPS dump's type,
// radius and mass round-trip exactly with the positions; a one-species gas writes none of
// them; system.initial reads species from H5MD and XYZ, matched to the run's by name, and
// refuses unknown species, spheres of no size and overlaps at sigma_ij with one line; a
// mixture engine's checkpoint and final.h5 carry its species.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "io/final_state.hpp"
#include "io/h5_file.hpp"
#include "io/h5md.hpp"
#include "io/initial_state_file.hpp"
#include "io/particle_check.hpp"
#include "io/xyz_dump.hpp"

namespace grangas {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grangas_species_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// Species "Ar" (sigma 1, m 1) and "Xe" (sigma 2, m 8) on a cubic lattice of spacing 2.5 (no
// overlap at sigma_ij <= 2), ids out of array order as the engine stores them. Masses are
// powers of two, so the extended XYZ's momenta m v divide back to v exactly.
Snapshot mixture(int side, double time) {
  Snapshot s;
  s.time = time;
  s.box_length = 2.5 * side;
  RandomStream rs(11, Stream::Test, uint64_t(time * 10), 0);
  const int n = side * side * side;
  for (int i = 0; i < n; ++i) {
    s.id.push_back(uint32_t((i * 7 + 3) % n));  // n is not a multiple of 7: a permutation
    s.pos.push_back(
        {0.1 + 2.5 * (i % side), 0.2 + 2.5 * ((i / side) % side), 0.3 + 2.5 * (i / (side * side))});
    s.vel.push_back({rs.uniform() - 0.5, std::sqrt(2.0) * (rs.uniform() - 0.5), 1.0 / 3.0 + i});
    s.species.push_back(uint8_t((i * i) % 3 == 0 ? 1 : 0));
  }
  s.species_name = {"Ar", "Xe"};
  s.species_diameter = {1.0, 2.0};
  s.species_mass = {1.0, 8.0};
  return s;
}

const RunSpecies kRun{{"Ar", "Xe"}, {1.0, 2.0}, {1.0, 8.0}};

// Species, positions and velocities by id, exactly.
void expect_same_by_id(const Snapshot& s, const InitialState& r, bool velocities = true) {
  ASSERT_EQ(r.pos.size(), s.pos.size());
  ASSERT_EQ(r.species.size(), s.pos.size());
  for (size_t k = 0; k < s.id.size(); ++k) {
    const uint32_t id = s.id[k];
    EXPECT_EQ(r.species[id], s.species[k]) << "id " << id;
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(r.pos[id][a], s.pos[k][a]);
      if (velocities) {
        EXPECT_EQ(r.vel[id][a], s.vel[k][a]);
      }
    }
  }
}

std::string error_of(const std::string& spec, const RunSpecies& run = kRun) {
  try {
    read_initial_state(spec, run);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SpeciesFormats, H5mdRoundTripsSpeciesDiametersMassesAndPositions) {
  const fs::path p = tmp("mix.h5");
  const Snapshot a = mixture(4, 1.0), b = mixture(4, 2.0);
  {
    H5mdWriter w(p, a.box_length, a.pos.size(), "test");
    w.append(a);
    w.append(b);
    w.close();
  }
  H5mdReader r(p);
  for (std::size_t f = 0; f < 2; ++f) {
    const Snapshot& want = f == 0 ? a : b;
    const Snapshot got = r.read(f);  // id order
    EXPECT_EQ(got.species_name, want.species_name);
    EXPECT_EQ(got.species_diameter, want.species_diameter);
    EXPECT_EQ(got.species_mass, want.species_mass);
    ASSERT_EQ(got.species.size(), want.pos.size());
    for (size_t k = 0; k < want.id.size(); ++k) {
      EXPECT_EQ(got.species[want.id[k]], want.species[k]);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(got.pos[want.id[k]][c], want.pos[k][c]);
    }
    // The engine's order gives the particles back as the run held them, species included.
    const Snapshot eo = r.read_engine_order(f);
    EXPECT_EQ(eo.id, want.id);
    EXPECT_EQ(eo.species, want.species);
  }
  // As H5MD 1.1 names them: an Enumeration `species` (names in the type), Float `mass`, and
  // the grangas `diameter`, each one value per particle in id order.
  h5::quiet();
  const hid_t file = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t ds = H5Dopen2(file, "particles/all/species", H5P_DEFAULT);
  ASSERT_GE(ds, 0);
  const hid_t type = H5Dget_type(ds);
  EXPECT_EQ(H5Tget_class(type), H5T_ENUM);
  EXPECT_EQ(H5Tget_nmembers(type), 2);
  H5Tclose(type);
  H5Dclose(ds);
  const std::vector<double> mass = h5::read_f64(file, "particles/all/mass");
  const std::vector<double> diameter = h5::read_f64(file, "particles/all/diameter");
  ASSERT_EQ(mass.size(), a.pos.size());
  for (size_t k = 0; k < a.id.size(); ++k) {
    EXPECT_EQ(mass[a.id[k]], a.species_mass[a.species[k]]);
    EXPECT_EQ(diameter[a.id[k]], a.species_diameter[a.species[k]]);
  }
  H5Fclose(file);
}

TEST(SpeciesFormats, OneSpeciesGasWritesNoSpeciesElementsOrColumns) {
  Snapshot s = mixture(3, 1.0);
  s.species.clear(), s.species_name.clear(), s.species_diameter.clear(), s.species_mass.clear();
  const fs::path p = tmp("mono.h5");
  {
    H5mdWriter w(p, s.box_length, s.pos.size(), "test");
    w.append(s);
    w.close();
  }
  h5::quiet();
  const hid_t file = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* leaf : {"species", "mass", "diameter"})
    EXPECT_FALSE(h5::exists(file, std::string("particles/all/") + leaf)) << leaf;
  H5Fclose(file);
  EXPECT_FALSE(H5mdReader(p).read(0).has_species());
  // The text formats keep their one-species columns.
  const std::string xyz = extxyz_frame(s), dump = lammps_frame(s, 0);
  EXPECT_NE(xyz.find("Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3 Time="),
            std::string::npos);
  EXPECT_NE(dump.find("ITEM: ATOMS id type x y z vx vy vz radius v_time\n"), std::string::npos);
}

TEST(SpeciesFormats, ExtendedXyzRoundTripsSpeciesByName) {
  const Snapshot a = mixture(4, 3.0);
  const std::string text = extxyz_frame(a);
  EXPECT_NE(text.find("Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3:radius:R:1 "),
            std::string::npos);
  const fs::path p = tmp("mix.xyz");
  write_extxyz(p, std::span<const Snapshot>(&a, 1));
  expect_same_by_id(a, read_initial_state(p.string(), kRun));
  // The run's species may be listed in another order: the names decide.
  const RunSpecies swapped{{"Xe", "Ar"}, {2.0, 1.0}, {8.0, 1.0}};
  const InitialState s = read_initial_state(p.string(), swapped);
  for (size_t k = 0; k < a.id.size(); ++k) EXPECT_EQ(s.species[a.id[k]], 1 - a.species[k]);
}

TEST(SpeciesFormats, LammpsDumpHasTypeRadiusAndMass) {
  const Snapshot a = mixture(3, 4.0);
  std::istringstream in(lammps_frame(a, 5));
  std::vector<std::string> l;
  for (std::string x; std::getline(in, x);) l.push_back(x);
  ASSERT_EQ(l.size(), a.pos.size() + 9);
  EXPECT_EQ(l[8], "ITEM: ATOMS id type x y z vx vy vz radius mass v_time");
  for (size_t row = 0; row < a.pos.size(); ++row) {
    std::istringstream r(l[9 + row]);
    uint64_t id = 0;
    int type = 0;
    double x = 0, skip = 0, radius = 0, mass = 0;
    r >> id >> type >> x >> skip >> skip >> skip >> skip >> skip >> radius >> mass;
    size_t k = 0;
    while (a.id[k] != id - 1) ++k;  // rows in id order, ids 1-based
    EXPECT_EQ(id, row + 1);
    EXPECT_EQ(type, a.species[k] + 1);
    EXPECT_EQ(x, a.pos[k].x);
    EXPECT_EQ(radius, 0.5 * a.species_diameter[a.species[k]]);
    EXPECT_EQ(mass, a.species_mass[a.species[k]]);
  }
}

TEST(SpeciesFormats, InitialStateReadsFinalStateSpecies) {
  const Snapshot a = mixture(4, 1.5);
  const fs::path dir = tmp("final_dir");
  fs::create_directories(dir);
  write_final_state(dir, a, "", 3);
  expect_same_by_id(a, read_initial_state((dir / "final.h5").string(), kRun));
}

// Each bad input is one line naming system.initial and the file, with what is wrong.
TEST(SpeciesFormats, BadSpeciesInInitialStatesAreRefusedWithOneLine) {
  const Snapshot a = mixture(4, 1.0);
  const fs::path h5 = tmp("bad_dir");
  fs::create_directories(h5);
  write_final_state(h5, a, "");
  const std::string final_h5 = (h5 / "final.h5").string();
  auto one_line = [](const std::string& e, const std::string& want) {
    EXPECT_NE(e.find(want), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_NE(e.find("system.initial"), std::string::npos) << e;
  };
  // A species the run does not have.
  one_line(error_of(final_h5, {{"Ar", "Kr"}, {1.0, 2.0}, {1.0, 8.0}}),
           "has species 'Xe', which is not one of the configuration's [[species]] (Ar, Kr)");
  // Another diameter or mass than the run's species of that name.
  one_line(error_of(final_h5, {{"Ar", "Xe"}, {1.0, 1.5}, {1.0, 8.0}}),
           "its species 'Xe' has diameter 2, but [[species]] 'Xe' has 1.5");
  one_line(error_of(final_h5, {{"Ar", "Xe"}, {1.0, 2.0}, {1.0, 4.0}}),
           "its species 'Xe' has mass 8, but [[species]] 'Xe' has 4");
  // Two species for a run without any, and no species for a run of two.
  one_line(error_of(final_h5, {}),
           "holds 2 species (Ar, Xe); the configuration has no [[species]]");
  Snapshot mono = a;
  mono.species.clear(), mono.species_name.clear(), mono.species_diameter.clear();
  mono.species_mass.clear();
  const fs::path mono_dir = tmp("mono_dir");
  fs::create_directories(mono_dir);
  write_final_state(mono_dir, mono, "");
  one_line(error_of((mono_dir / "final.h5").string()), "names no particle's species");
  // A diameter that is not positive (written by another program: the writer does not judge).
  Snapshot neg = a;
  neg.species_diameter[1] = -2.0;
  const fs::path neg_dir = tmp("neg_dir");
  fs::create_directories(neg_dir);
  write_final_state(neg_dir, neg, "");
  one_line(error_of((neg_dir / "final.h5").string()),
           "its species 'Xe' has diameter -2 (must be finite and > 0)");
  // An XYZ radius below 0, one species given two radii, a species the run does not have.
  const std::string header =
      "Lattice=\"5 0 0 0 5 0 0 0 5\" "
      "Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3:radius:R:1 pbc=\"T T T\"\n";
  const fs::path xyz = tmp("bad.xyz");
  std::ofstream(xyz) << "2\n" << header << "Ar 0 0 0 1 0 0 0 -0.5\nXe 2.5 2.5 2.5 8 0 0 0 1\n";
  one_line(error_of(xyz.string()), "its species 'Ar' has diameter -1 (must be finite and > 0)");
  std::ofstream(xyz) << "3\n"
                     << header
                     << "Ar 0 0 0 1 0 0 0 0.5\nAr 2.5 2.5 2.5 1 0 0 0 0.6\nXe 0 2.5 0 8 0 0 0 1\n";
  one_line(error_of(xyz.string()),
           "row 1 of frame 0 gives species 'Ar' another mass or radius than its first particle");
  std::ofstream(xyz) << "2\n" << header << "Ar 0 0 0 1 0 0 0 0.5\nKr 2.5 2.5 2.5 8 0 0 0 1\n";
  one_line(error_of(xyz.string()),
           "particle 1 has species 'Kr', which is not one of the configuration's [[species]]");
  // Two spheres closer than sigma_ij = 1.5 although farther apart than sigma = 1.
  Snapshot close = a;
  size_t ar = 0, xe = 0;
  while (close.species[ar] != 0) ++ar;
  while (close.species[xe] != 1) ++xe;
  close.pos[ar] = close.pos[xe] + Vec3{1.2, 0, 0};
  const fs::path close_dir = tmp("close_dir");
  fs::create_directories(close_dir);
  write_final_state(close_dir, close, "");
  one_line(error_of((close_dir / "final.h5").string()), "overlap: distance 1.2");
  one_line(error_of((close_dir / "final.h5").string()), "< sigma_ij = 1.5");
}

// The cell grid with per-particle radii finds the pair of least distance / sigma_ij that all
// pairs find, for random spheres of two sizes.
TEST(SpeciesFormats, OverlapSearchWithRadiiAgreesWithAllPairs) {
  RandomStream rs(5, Stream::Test, 0, 0);
  const double l = 9.0;
  std::vector<Vec3> pos;
  std::vector<double> radius;
  for (int i = 0; i < 300; ++i) {
    pos.push_back({l * rs.uniform(), l * rs.uniform(), l * rs.uniform()});
    radius.push_back(i % 4 == 0 ? 1.5 : 0.5);
  }
  double best = 1e300;
  for (size_t i = 0; i < pos.size(); ++i)
    for (size_t j = i + 1; j < pos.size(); ++j) {
      Vec3 d = pos[j] - pos[i];
      for (int k = 0; k < 3; ++k) d[k] -= l * std::round(d[k] / l);
      best = std::min(best, std::sqrt(norm2(d)) / (radius[i] + radius[j]));
    }
  ASSERT_LT(best, 1.0);  // 300 random spheres in a box of 9 overlap somewhere
  const auto o = find_overlap(pos, l, 1.0, &radius);
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR(o->distance / (radius[o->a] + radius[o->b]), best, 1e-14);
  EXPECT_FALSE(find_overlap(pos, l, best * 0.999, &radius).has_value());
}

// A mixture engine's state and its final.h5 carry the species: a checkpoint resumes with each
// particle's species, and system.initial of final.h5 gives them back by id.
TEST(SpeciesFormats, MixtureCheckpointAndFinalStateCarrySpecies) {
  EngineParams p;
  p.mixture = Mixture{{{1.0, 1.0, "Ar"}, {2.0, 8.0, "Xe"}}, {}};
  p.restitution = 0.8;
  const uint32_t n = 60;
  std::vector<uint8_t> species(n);
  std::vector<double> mass(n);
  for (uint32_t k = 0; k < n; ++k) species[k] = uint8_t(k % 3 == 0), mass[k] = k % 3 ? 1.0 : 8.0;
  p.box_length = 12;
  Engine a(p, lattice_positions(n, p.box_length, 2.0), maxwellian_velocities(n, 1.0, 3, mass), 0, 0,
           species);
  a.advance_to(2.0);
  const Snapshot sa = a.snapshot();
  ASSERT_TRUE(sa.has_species());
  EXPECT_EQ(sa.species_name, (std::vector<std::string>{"Ar", "Xe"}));
  for (size_t k = 0; k < sa.id.size(); ++k) EXPECT_EQ(sa.species[k], species[sa.id[k]]);
  const Engine b(p, a.save_state());
  const Snapshot sb = b.snapshot();
  EXPECT_EQ(sb.id, sa.id);
  EXPECT_EQ(sb.species, sa.species);
  const fs::path dir = tmp("engine_dir");
  fs::create_directories(dir);
  write_final_state(dir, sa, "", 1);
  expect_same_by_id(sa, read_initial_state((dir / "final.h5").string(), kRun));
}

}  // namespace
}  // namespace grangas
