#ifndef FLAPFARM_TESTS_UNIT_HYDRO_MESH_TEST_FILES_H_
#define FLAPFARM_TESTS_UNIT_HYDRO_MESH_TEST_FILES_H_

// Helpers shared by the mesh tests: scratch files and the reference folder.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/testing/scratch_dir.h"

namespace flapfarm::hydro::testing {

// Writes `text` to a fresh file named `name` in the test's scratch folder and returns its path.
inline std::string WriteScratchFile(const std::string& name, const std::string& text) {
  const std::string path = (flapfarm::testing::ScratchDir("flapfarm_mesh_test_") / name).string();
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

inline std::string ScratchPath(const std::string& name) { return WriteScratchFile(name, ""); }

// tests/data/reference (copies of ../shared/reference, tests/data/README.md), or "" when absent.
inline std::string ReferenceDir() {
  const std::filesystem::path dir = std::filesystem::path(FLAPFARM_TEST_DATA_DIR) / "reference";
  return std::filesystem::is_directory(dir) ? dir.string() : std::string();
}

}  // namespace flapfarm::hydro::testing

#define FLAPFARM_REQUIRE_REFERENCE(dir)                                          \
  const std::string dir = ::flapfarm::hydro::testing::ReferenceDir();            \
  if (dir.empty()) {                                                             \
    FAIL() << "test data folder " FLAPFARM_TEST_DATA_DIR "/reference is absent"; \
  }

#endif  // FLAPFARM_TESTS_UNIT_HYDRO_MESH_TEST_FILES_H_
