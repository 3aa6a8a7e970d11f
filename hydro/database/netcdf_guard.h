#ifndef FLAPFARM_HYDRO_DATABASE_NETCDF_GUARD_H_
#define FLAPFARM_HYDRO_DATABASE_NETCDF_GUARD_H_

// Protection of flapfarm against netCDF/HDF5 files that make the libraries themselves fail.
// Debian's libnetcdf and libhdf5 crash, hang or allocate gigabytes inside nc_open on some corrupt
// files (fuzz/README.md, tests/data/fuzz-debian-libraries/), before flapfarm's reader sees a byte.
// Every netCDF/HDF5 file is therefore checked in two steps before the process opens it:
//   1. CheckNetcdfStructure: the classic header's counts, name lengths, sizes and data offsets, or
//      the HDF5 superblock's end-of-file address, against the file's size (cheap, in-process);
//   2. ProbeNetcdfInChild: a forked child process with limits on address space, CPU time and wall
//      time opens the file and reads every group, attribute and variable through libnetcdf; a
//      crash, a limit reached or a library error in the child becomes an InputError naming the
//      file, and the parent never opens such a file.
// GuardNetcdfFile does both once per file path and content (hash) per process.

#include <cstddef>
#include <string>

namespace flapfarm::hydro {

// Limits of the child process of ProbeNetcdfInChild. The defaults scale with the file's size.
struct NetcdfProbeLimits {
  // Address space the child may add to what the parent had mapped [bytes]; 0: the default,
  // max(kMinimum, kPerFileByte * file size) (netcdf_guard.cc).
  size_t extra_address_space_bytes = 0;
  double cpu_time_s = 0.0;   // 0: the default (netcdf_guard.cc)
  double wall_time_s = 0.0;  // 0: the default; a deadlocked child uses no CPU time
};

// Throws InputError naming the file and the first inconsistent field when a file that starts as a
// classic netCDF (CDF-1, CDF-2, CDF-5) or HDF5 file declares more than it holds. Other files pass.
void CheckNetcdfStructure(const std::string& path);

// Opens and reads all of `path` through libnetcdf in a forked child under `limits`; throws
// InputError naming the file when the child does not finish cleanly (library error: its message;
// crash: the signal; a limit reached: the limit).
void ProbeNetcdfInChild(const std::string& path, const NetcdfProbeLimits& limits = {});

// CheckNetcdfStructure and ProbeNetcdfInChild, skipped for a file (path, size, content hash)
// that passed both in this process. Call before any nc_open of an untrusted file.
void GuardNetcdfFile(const std::string& path);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_DATABASE_NETCDF_GUARD_H_
