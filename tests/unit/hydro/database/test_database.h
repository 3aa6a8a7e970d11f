#ifndef FLAPFARM_TESTS_UNIT_HYDRO_DATABASE_TEST_DATABASE_H_
#define FLAPFARM_TESTS_UNIT_HYDRO_DATABASE_TEST_DATABASE_H_

// A synthetic database with full-precision random numbers (fixed seed), for round trips.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "hydro/database/layout_database.h"
#include "tests/testing/scratch_dir.h"

namespace flapfarm::hydro::testing_db {

inline GeometryData RandomGeometry(int modes, int omegas, int headings, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  GeometryData g;
  HydroDatabase& h = g.hydro;
  h.environment.rho_kg_m3 = 1025.0;
  h.environment.g_m_s2 = 9.81;
  h.environment.depth_m = 70.0;
  h.body_names = {"front_flap", "back_flap"};
  for (int m = 0; m < modes; ++m) {
    h.mode_names.push_back(h.body_names[m * 2 / modes] + "__mode" + std::to_string(m));
    h.mode_bodies.push_back(m * 2 / modes);
  }
  for (int w = 0; w < omegas; ++w)
    h.omegas.push_back(0.3 + 0.1 * w + 1e-3 * std::sin(w + 1.0));  // not round in binary
  for (int k = 0; k < headings; ++k) h.headings.push_back(0.1 * k);
  auto real = [&](double scale) {
    Eigen::MatrixXd m(modes, modes);
    for (int i = 0; i < modes * modes; ++i) m.data()[i] = scale * u(*rng);
    return m;
  };
  auto cplx = [&](double scale) {
    Eigen::MatrixXcd m(modes, headings);
    for (int i = 0; i < modes * headings; ++i) m.data()[i] = {scale * u(*rng), scale * u(*rng)};
    return m;
  };
  for (int w = 0; w < omegas; ++w) {
    h.added_mass.push_back(real(1e6));
    h.damping.push_back(real(1e5));
    h.excitation.push_back(cplx(1e6));
    h.froude_krylov.push_back(cplx(1e6));
    h.diffraction.push_back(cplx(1e6));
    h.haskind.push_back(cplx(1e6));
    BemSummary s;
    s.termination = Termination::kSuccess;
    s.message = "ok " + std::to_string(w);
    s.wall_time_s = 0.5 + u(*rng);
    s.panel_count = 504;
    s.reciprocal_condition = 1e-3;
    h.summaries.push_back(s);
  }
  h.restoring = real(1e7);
  g.added_mass_infinite = real(1e6);
  g.inertia = real(1e6);
  g.mesh_fingerprint = "0123456789abcdef";
  return g;
}

inline LayoutDatabase RandomLayoutDatabase(int geometries, int modes = 2, int omegas = 5,
                                           int headings = 3, unsigned seed = 42) {
  std::mt19937_64 rng(seed);
  LayoutDatabase db;
  db.metadata.source = "flapfarm-bem";
  db.metadata.flapfarm_version = "0.1.0 (test)";
  db.metadata.bem_options = "rankine_near_factor=6";
  for (int g = 0; g < geometries; ++g) {
    db.layout_values.push_back(10.0 + 5.0 * g);
    db.geometries.push_back(RandomGeometry(modes, omegas, headings, &rng));
  }
  return db;
}

inline std::string TempPath(const std::string& name) {
  return (flapfarm::testing::ScratchDir("flapfarm_db_test_") / name).string();
}

}  // namespace flapfarm::hydro::testing_db

#endif  // FLAPFARM_TESTS_UNIT_HYDRO_DATABASE_TEST_DATABASE_H_
