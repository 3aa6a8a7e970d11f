#include "hydro/database/netcdf_guard.h"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <filesystem>
#include <string>
#include <vector>

#include "base/error.h"
#include "hydro/database/database_io.h"
#include "tests/unit/hydro/database/test_database.h"

namespace flapfarm::hydro {
namespace {

using testing_db::RandomLayoutDatabase;
using testing_db::TempPath;

// The inputs with which fuzz_netcdf made Debian's libnetcdf / libhdf5 crash or allocate
// gigabytes inside nc_open (tests/data/fuzz/README-netcdf-libraries.md).
std::string KeptInput(const std::string& name) {
  return std::string(FLAPFARM_SOURCE_DIR) + "/tests/data/fuzz/netcdf/" + name;
}

// Runs `read` and returns the InputError's message; fails the test when nothing is thrown.
template <typename F>
std::string InputErrorOf(F read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(GuardNetcdfFile, TheClassicHeaderOfAHugeRankIsRefusedBeforeTheLibraryAllocates) {
  // Issue 16: libnetcdf's new_x_NC_var allocated 25 GB for the rank this header declares.
  const std::string path = KeptInput("libnetcdf-nc3-variable-rank.nc");
  const std::string message = InputErrorOf([&] { CheckNetcdfStructure(path); });
  EXPECT_TRUE(Has(message, path)) << message;
  EXPECT_TRUE(Has(message, "rank")) << message;
  EXPECT_TRUE(Has(message, "truncated or corrupt netCDF file")) << message;
}

TEST(GuardNetcdfFile, TheClassicHeaderOfAHugeNameIsRefusedBeforeTheLibraryAllocates) {
  // Issue 16: libnetcdf's new_NC_string allocated the 4 GiB name this header declares.
  const std::string path = KeptInput("libnetcdf-nc3-string-length.nc");
  const std::string message = InputErrorOf([&] { CheckNetcdfStructure(path); });
  EXPECT_TRUE(Has(message, path)) << message;
  EXPECT_TRUE(Has(message, "name")) << message;
}

TEST(GuardNetcdfFile, ALibraryCrashInTheChildBecomesAnInputErrorNamingTheFile) {
  // Issue 16: libhdf5 frees never-set link fields (SEGV, heap corruption) inside nc_open. The
  // superblock is sound, so only the child process can find it.
  const std::string path = KeptInput("libhdf5-free-of-uninitialised-link.nc");
  EXPECT_NO_THROW(CheckNetcdfStructure(path));
  const std::string message = InputErrorOf([&] { ProbeNetcdfInChild(path); });
  EXPECT_TRUE(Has(message, path)) << message;
  EXPECT_TRUE(Has(message, "the netCDF/HDF5 library") || Has(message, "cannot be read")) << message;
}

TEST(GuardNetcdfFile, EveryKeptInputGivesAnInputErrorThroughReadDatabase) {
  for (const std::string name : {"libnetcdf-nc3-variable-rank.nc", "libnetcdf-nc3-string-length.nc",
                                 "libhdf5-free-of-uninitialised-link.nc"}) {
    const std::string path = KeptInput(name);
    const std::string message = InputErrorOf([&] { ReadDatabase(path); });
    EXPECT_TRUE(Has(message, path)) << message;
    EXPECT_TRUE(Has(message, "corrupt")) << message;
  }
}

TEST(GuardNetcdfFile, ATruncatedHdf5FileIsRefusedByItsSuperblock) {
  const std::string path = TempPath("guard_truncated.nc");
  WriteDatabase(RandomLayoutDatabase(1), path, DatabaseFormat::kFlapfarm);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 1);
  const std::string message = InputErrorOf([&] { CheckNetcdfStructure(path); });
  EXPECT_TRUE(Has(message, "superblock says it ends at byte " + std::to_string(size))) << message;
}

TEST(GuardNetcdfFile, AValidFileOfEachFormatPassesBothChecks) {
  for (const DatabaseFormat format :
       {DatabaseFormat::kFlapfarm, DatabaseFormat::kCapytaine, DatabaseFormat::kBemio}) {
    const std::string path = TempPath("guard_valid_" + ToString(format) + ".nc");
    WriteDatabase(RandomLayoutDatabase(1), path, format);
    EXPECT_NO_THROW(CheckNetcdfStructure(path)) << ToString(format);
    EXPECT_NO_THROW(ProbeNetcdfInChild(path)) << ToString(format);
  }
}

// A valid netCDF-4 file whose one variable, 64 MiB of zeros, deflates to a few hundred kB: reading
// it needs far more memory than the file's size.
std::string WriteDeflatedZeros(const std::string& name) {
  const std::string path = TempPath(name);
  constexpr size_t kValues = size_t{8} << 20;  // 64 MiB of doubles
  int id = 0, dim = 0, var = 0;
  EXPECT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id), NC_NOERR);
  EXPECT_EQ(nc_def_dim(id, "n", kValues, &dim), NC_NOERR);
  EXPECT_EQ(nc_def_var(id, "zeros", NC_DOUBLE, 1, &dim, &var), NC_NOERR);
  EXPECT_EQ(nc_def_var_deflate(id, var, 0, 1, 9), NC_NOERR);
  const std::vector<double> zeros(kValues, 0.0);
  EXPECT_EQ(nc_put_var_double(id, var, zeros.data()), NC_NOERR);
  EXPECT_EQ(nc_close(id), NC_NOERR);
  return path;
}

TEST(GuardNetcdfFile, TheChildsMemoryLimitIsEnforced) {
  const std::string path = WriteDeflatedZeros("guard_zeros.nc");
  EXPECT_NO_THROW(ProbeNetcdfInChild(path));  // the default limit: at least 1 GiB
  NetcdfProbeLimits limits;
  limits.extra_address_space_bytes = size_t{16} << 20;  // 16 MiB, a quarter of the variable
  const std::string message = InputErrorOf([&] { ProbeNetcdfInChild(path, limits); });
  EXPECT_TRUE(Has(message, path)) << message;
}

TEST(GuardNetcdfFile, TheChildsWallTimeLimitIsEnforced) {
  const std::string path = WriteDeflatedZeros("guard_zeros_wall.nc");
  NetcdfProbeLimits limits;
  limits.wall_time_s = 1e-9;  // no fork and open finishes within a nanosecond
  const std::string message = InputErrorOf([&] { ProbeNetcdfInChild(path, limits); });
  EXPECT_TRUE(Has(message, "did not finish reading the file within")) << message;
}

}  // namespace
}  // namespace flapfarm::hydro
