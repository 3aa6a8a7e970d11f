#include "hydro/database/netcdf_guard.h"

#include <fcntl.h>
#include <netcdf.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <tuple>
#include <vector>

#include "base/error.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define FLAPFARM_GUARD_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define FLAPFARM_GUARD_SANITIZED 1
#endif
#if defined(FLAPFARM_GUARD_SANITIZED)
#include <sanitizer/common_interface_defs.h>
#endif

namespace flapfarm::hydro {

namespace {

namespace fs = std::filesystem;

// Child limits (NetcdfProbeLimits). Reading a database holds it in memory a few times over (the
// library's chunk cache, flapfarm's arrays): 16 bytes of address space per byte of file, at least
// 1 GiB (a netCDF-4 file of a few kB maps about 100 MB through libhdf5), is far above what the
// readers need and far below the gigabytes a corrupt header made libnetcdf ask for (25 GB).
constexpr size_t kMinimumExtraAddressSpace = size_t{1} << 30;  // [bytes]
constexpr size_t kExtraAddressSpacePerFileByte = 16;
// CPU time: reading flapfarm's largest databases takes well under a second per 10 MB in a plain
// build and about 20 times longer under ASan; 60 s plus 1 s per MB leaves room for both.
constexpr double kMinimumCpuTime = 60.0;        // [s]
constexpr double kCpuTimePerFileByte = 1.0e-6;  // [s/byte]
constexpr double kWallTimePerCpuTime = 4.0;     // a shared, busy machine
constexpr size_t kMaxCapturedStderr = 4096;     // [bytes] kept of the child's error output
constexpr int kExitInputError = 3;              // the child's exit code for a library error

// ---- 1. Structure against the file's size --------------------------------------------------

// Reads big-endian integers from a file held in memory; any read past the end throws, naming the
// field, as a truncated header.
class Header {
 public:
  Header(std::string path, std::string bytes, size_t file_size)
      : path_(std::move(path)), bytes_(std::move(bytes)), file_size_(file_size) {}
  uint64_t Read(int width, const std::string& field) {
    if (at_ + static_cast<size_t>(width) > bytes_.size()) Fail(field, "the file ends inside it");
    uint64_t v = 0;
    for (int i = 0; i < width; ++i) v = (v << 8) | static_cast<unsigned char>(bytes_[at_ + i]);
    at_ += static_cast<size_t>(width);
    return v;
  }
  void Skip(uint64_t n, const std::string& field) {
    if (n > bytes_.size() - at_) Fail(field, "the file ends inside it");
    at_ += static_cast<size_t>(n);
  }
  size_t left() const { return bytes_.size() - at_; }
  size_t at() const { return at_; }
  size_t file_size() const { return file_size_; }
  // `at`: the header byte the field was read from (default: the current one).
  [[noreturn]] void Fail(const std::string& field, const std::string& why,
                         size_t at = std::string::npos) const {
    const size_t where = at == std::string::npos ? at_ : at;
    throw InputError(path_, 0, field,
                     "truncated or corrupt netCDF file: " + field + " (header byte " +
                         std::to_string(where) + "): " + why + " (" + std::to_string(file_size_) +
                         " bytes in the file)");
  }
  // A declared count of elements of at least `min_bytes` each must fit in what is left.
  void CheckCount(uint64_t count, size_t min_bytes, const std::string& field) const {
    if (count > left() / min_bytes) {
      Fail(field, "declares " + std::to_string(count) + " entries of at least " +
                      std::to_string(min_bytes) + " bytes, but only " + std::to_string(left()) +
                      " bytes follow");
    }
  }

 private:
  std::string path_;
  std::string bytes_;
  size_t file_size_;
  size_t at_ = 0;
};

size_t ClassicTypeSize(uint64_t type, int version) {
  switch (type) {
    case NC_BYTE:
    case NC_CHAR:
      return 1;
    case NC_SHORT:
      return 2;
    case NC_INT:
    case NC_FLOAT:
      return 4;
    case NC_DOUBLE:
      return 8;
    case NC_UBYTE:
      return version == 5 ? 1 : 0;
    case NC_USHORT:
      return version == 5 ? 2 : 0;
    case NC_UINT:
      return version == 5 ? 4 : 0;
    case NC_INT64:
    case NC_UINT64:
      return version == 5 ? 8 : 0;
    default:
      return 0;
  }
}

uint64_t Padded4(uint64_t n) { return n + (4 - n % 4) % 4; }

// The classic format's header (netCDF User Guide, "File Format Specifications": CDF-1, CDF-2
// (64-bit offset) and CDF-5 (64-bit data)).
void CheckClassicHeader(Header* h, int version) {
  const int count_width = version == 5 ? 8 : 4;   // NON_NEG
  const int offset_width = version == 1 ? 4 : 8;  // OFFSET of a variable's data
  constexpr uint64_t kDimensionTag = 0x0A, kVariableTag = 0x0B, kAttributeTag = 0x0C;
  const uint64_t streaming = version == 5 ? ~uint64_t{0} : 0xFFFFFFFFu;
  const uint64_t numrecs = h->Read(count_width, "numrecs");
  const auto name = [&](const std::string& field) {
    const uint64_t length = h->Read(count_width, field + " name length");
    h->CheckCount(length, 1, field + " name");
    h->Skip(Padded4(length), field + " name");
  };
  const auto list = [&](uint64_t expected_tag, const std::string& what) -> uint64_t {
    const uint64_t tag = h->Read(4, what + " list tag");
    const uint64_t n = h->Read(count_width, what + " count");
    if (tag == 0 && n == 0) return 0;
    if (tag != expected_tag) h->Fail(what + " list tag", "unexpected tag " + std::to_string(tag));
    return n;
  };
  const auto attributes = [&](const std::string& owner) {
    const uint64_t n = list(kAttributeTag, owner + " attribute");
    // name length + type + value count: at least 12 bytes each.
    h->CheckCount(n, 12, owner + " attribute count");
    for (uint64_t i = 0; i < n; ++i) {
      const std::string field = owner + " attribute " + std::to_string(i);
      name(field);
      const uint64_t type = h->Read(4, field + " type");
      const size_t size = ClassicTypeSize(type, version);
      if (size == 0) h->Fail(field + " type", "unknown type " + std::to_string(type));
      const uint64_t values = h->Read(count_width, field + " value count");
      h->CheckCount(values, size, field + " values");
      h->Skip(Padded4(values * size), field + " values");
    }
  };

  const uint64_t ndims = list(kDimensionTag, "dimension");
  h->CheckCount(ndims, 8, "dimension count");
  std::vector<uint64_t> dim_length(ndims);
  for (uint64_t i = 0; i < ndims; ++i) {
    name("dimension " + std::to_string(i));
    dim_length[i] = h->Read(count_width, "dimension " + std::to_string(i) + " length");
  }
  attributes("global");
  const uint64_t nvars = list(kVariableTag, "variable");
  bool any_record = false;
  std::string data_error;  // the first variable whose data lies outside the file
  size_t data_error_at = 0;
  h->CheckCount(nvars, 24, "variable count");
  for (uint64_t i = 0; i < nvars; ++i) {
    const std::string field = "variable " + std::to_string(i);
    name(field);
    const uint64_t rank = h->Read(count_width, field + " rank");
    h->CheckCount(rank, static_cast<size_t>(count_width), field + " rank");
    bool record = false;
    uint64_t elements = 1;
    bool overflow = false;
    for (uint64_t k = 0; k < rank; ++k) {
      const uint64_t dim = h->Read(count_width, field + " dimension id");
      if (dim >= ndims) {
        h->Fail(field + " dimension id",
                "dimension " + std::to_string(dim) + " of " + std::to_string(ndims));
      }
      if (dim_length[dim] == 0) {
        if (k == 0) {
          record = true;
          continue;
        }
        elements = 0;
      }
      if (elements != 0 && dim_length[dim] > UINT64_MAX / elements) overflow = true;
      elements *= dim_length[dim];
    }
    any_record = any_record || record;
    attributes(field);
    const uint64_t type = h->Read(4, field + " type");
    const size_t size = ClassicTypeSize(type, version);
    if (size == 0) h->Fail(field + " type", "unknown type " + std::to_string(type));
    h->Read(count_width, field + " vsize");
    const uint64_t begin = h->Read(offset_width, field + " data offset");
    const uint64_t file_size = h->file_size();
    std::string why;
    if (begin > file_size) {
      why = "its data starts at byte " + std::to_string(begin) + ", past the end of the file";
    } else if (!record && (overflow || elements > (file_size - begin) / size)) {
      // A fixed-size variable's data lies wholly in the file (libnetcdf pads a new file to the
      // size its header declares); record variables grow with numrecs and are not checked.
      why = "its data (" + (overflow ? std::string("more than 2^64") : std::to_string(elements)) +
            " values of " + std::to_string(size) + " bytes from byte " + std::to_string(begin) +
            ") runs past the end of the file";
    }
    if (!why.empty() && data_error.empty()) {
      data_error = field + " data offset: " + why;
      data_error_at = h->at() - static_cast<size_t>(offset_width);
    }
  }
  // The header's own counts first: they are what makes libnetcdf allocate.
  if (!data_error.empty()) {
    const size_t colon = data_error.find(':');
    h->Fail(data_error.substr(0, colon), data_error.substr(colon + 2), data_error_at);
  }
  // Every record holds at least one byte of each record variable.
  if (any_record && numrecs != streaming && numrecs > h->file_size()) {
    h->Fail("numrecs", "declares " + std::to_string(numrecs) + " records");
  }
}

// The HDF5 superblock (HDF5 File Format Specification, section II.A, versions 0 to 3): found at
// byte 0, 512, 1024, 2048, ...; its end-of-file address plus base address is the file's size.
void CheckHdf5Superblock(const std::string& path, std::ifstream& in, size_t file_size) {
  const std::string signature("\x89HDF\r\n\x1a\n", 8);
  for (size_t at = 0; at + 8 <= file_size; at = at == 0 ? 512 : 2 * at) {
    std::string block(96, '\0');
    in.clear();
    in.seekg(static_cast<std::streamoff>(at));
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    block.resize(static_cast<size_t>(in.gcount()));
    if (block.compare(0, 8, signature) != 0) continue;
    const auto byte = [&](size_t i) -> unsigned {
      return i < block.size() ? static_cast<unsigned char>(block[i]) : 0u;
    };
    const unsigned version = byte(8);
    size_t offsets = 0, first_address = 0;
    if (version == 0 || version == 1) {
      offsets = byte(13);
      first_address = version == 0 ? 24 : 28;
    } else if (version == 2 || version == 3) {
      offsets = byte(9);
      first_address = 12;
    } else {
      return;  // a newer superblock: left to the library
    }
    if (offsets != 2 && offsets != 4 && offsets != 8) {
      throw InputError(path, 0, "superblock",
                       "corrupt HDF5 file: the superblock at byte " + std::to_string(at) +
                           " declares " + std::to_string(offsets) + "-byte addresses");
    }
    // Addresses are little-endian; base address first, end-of-file address third.
    const auto address = [&](size_t index) {
      const size_t start = first_address + index * offsets;
      if (start + offsets > block.size()) {
        throw InputError(path, 0, "superblock",
                         "corrupt HDF5 file: the file ends inside its superblock (" +
                             std::to_string(file_size) + " bytes)");
      }
      uint64_t v = 0;
      for (size_t i = offsets; i-- > 0;) v = (v << 8) | byte(start + i);
      return v;
    };
    const uint64_t base = address(0);
    const uint64_t eof = address(2);
    const uint64_t undefined = offsets == 8 ? ~uint64_t{0} : (uint64_t{1} << (8 * offsets)) - 1;
    if (eof == undefined || base == undefined) return;
    if (base > file_size || eof > file_size - base) {
      throw InputError(path, 0, "superblock",
                       "truncated or corrupt HDF5 file: its superblock says it ends at byte " +
                           std::to_string(base + eof) + ", but it has " +
                           std::to_string(file_size) + " bytes");
    }
    return;
  }
}

// ---- 2. A child process reads everything -------------------------------------------------

size_t AtomicTypeSize(nc_type type) {
  switch (type) {
    case NC_BYTE:
    case NC_CHAR:
    case NC_UBYTE:
      return 1;
    case NC_SHORT:
    case NC_USHORT:
      return 2;
    case NC_INT:
    case NC_UINT:
    case NC_FLOAT:
      return 4;
    case NC_DOUBLE:
    case NC_INT64:
    case NC_UINT64:
      return 8;
    default:
      return 0;  // NC_STRING and user-defined types
  }
}

// Reads every attribute and atomic or string variable of group `id` and its subgroups; returns
// the first library error (NC_NOERR if none) and sets *what.
int WalkGroup(int id, std::string* what) {
  int ndims = 0, nvars = 0, natts = 0, unlimited = 0;
  if (int s = nc_inq(id, &ndims, &nvars, &natts, &unlimited); s != NC_NOERR) {
    *what = "group";
    return s;
  }
  const auto read_attributes = [&](int var, int count, const std::string& owner) {
    for (int a = 0; a < count; ++a) {
      char name[NC_MAX_NAME + 1] = {0};
      nc_type type = 0;
      size_t length = 0;
      *what = "attribute " + std::to_string(a) + " of " + owner;
      int s = nc_inq_attname(id, var, a, name);
      if (s == NC_NOERR) *what = "attribute " + std::string(name) + " of " + owner;
      if (s == NC_NOERR) s = nc_inq_att(id, var, name, &type, &length);
      if (s == NC_NOERR && type == NC_STRING) {
        std::vector<char*> values(length, nullptr);
        s = nc_get_att_string(id, var, name, values.data());
        if (s == NC_NOERR) nc_free_string(length, values.data());
      } else if (s == NC_NOERR && AtomicTypeSize(type) > 0) {
        std::vector<unsigned char> values(length * AtomicTypeSize(type) + 1);
        s = nc_get_att(id, var, name, values.data());
      }
      if (s != NC_NOERR) return s;
    }
    return static_cast<int>(NC_NOERR);
  };
  if (int s = read_attributes(NC_GLOBAL, natts, "the group"); s != NC_NOERR) return s;
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    nc_type type = 0;
    int rank = 0, var_atts = 0;
    *what = "variable " + std::to_string(v);
    int s = nc_inq_var(id, v, name, &type, &rank, nullptr, &var_atts);
    if (s == NC_NOERR) *what = "variable " + std::string(name);
    std::vector<int> dims(static_cast<size_t>(std::max(rank, 0)));
    if (s == NC_NOERR) s = nc_inq_vardimid(id, v, dims.data());
    size_t elements = 1;
    for (size_t k = 0; s == NC_NOERR && k < dims.size(); ++k) {
      size_t length = 0;
      s = nc_inq_dimlen(id, dims[k], &length);
      if (s == NC_NOERR && length != 0 && elements > SIZE_MAX / 16 / length) s = NC_ENOMEM;
      elements *= length;
    }
    if (s == NC_NOERR) s = read_attributes(v, var_atts, "variable " + std::string(name));
    if (s == NC_NOERR) *what = "variable " + std::string(name);
    if (s == NC_NOERR && type == NC_STRING) {
      std::vector<char*> values(elements, nullptr);
      s = nc_get_var_string(id, v, values.data());
      if (s == NC_NOERR) nc_free_string(elements, values.data());
    } else if (s == NC_NOERR && AtomicTypeSize(type) > 0 && elements > 0) {
      std::vector<unsigned char> values(elements * AtomicTypeSize(type));
      s = nc_get_var(id, v, values.data());
    }
    if (s != NC_NOERR) return s;
  }
  int ngroups = 0;
  if (int s = nc_inq_grps(id, &ngroups, nullptr); s != NC_NOERR || ngroups == 0) {
    if (s != NC_NOERR) *what = "subgroups";
    return s;
  }
  std::vector<int> groups(static_cast<size_t>(ngroups));
  if (int s = nc_inq_grps(id, nullptr, groups.data()); s != NC_NOERR) {
    *what = "subgroups";
    return s;
  }
  for (int g : groups) {
    if (int s = WalkGroup(g, what); s != NC_NOERR) return s;
  }
  return NC_NOERR;
}

[[noreturn]] void ChildMain(const std::string& path, int message_fd, int stderr_fd,
                            size_t extra_address_space, double cpu_time) {
  // A crash here is the expected outcome of a bad file: no core dump, no handler of the parent
  // (libFuzzer's would write a crash artifact, a sanitizer's death callback run the parent's).
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE, SIGXCPU, SIGTERM, SIGINT}) {
    signal(sig, SIG_DFL);
  }
#if defined(FLAPFARM_GUARD_SANITIZED)
  __sanitizer_set_death_callback(nullptr);
#endif
  dup2(stderr_fd, STDERR_FILENO);
  rlimit none{0, 0};
  setrlimit(RLIMIT_CORE, &none);
  // Address space: what this process maps now (under ASan, its shadow memory) plus the budget.
  size_t mapped = 0;
  if (std::ifstream statm("/proc/self/statm"); statm) {
    size_t pages = 0;
    statm >> pages;
    mapped = pages * static_cast<size_t>(sysconf(_SC_PAGESIZE));
  }
  rlimit as{};
  as.rlim_cur = as.rlim_max = mapped + extra_address_space;
  setrlimit(RLIMIT_AS, &as);
  rlimit cpu{};
  cpu.rlim_cur = static_cast<rlim_t>(cpu_time) + 1;
  cpu.rlim_max = cpu.rlim_cur + 1;
  setrlimit(RLIMIT_CPU, &cpu);

  std::string what = "open";
  int id = 0;
  int status = nc_open(path.c_str(), NC_NOWRITE, &id);
  if (status == NC_NOERR) {
    what.clear();
    try {
      status = WalkGroup(id, &what);
    } catch (const std::exception&) {  // std::bad_alloc, std::length_error
      status = NC_ENOMEM;
      what += " (larger than the memory limit)";
    }
    const int closed = nc_close(id);
    if (status == NC_NOERR && closed != NC_NOERR) {
      status = closed;
      what = "close";
    }
  }
  if (status == NC_NOERR) _exit(0);
  const std::string message = what + ": " + nc_strerror(status);
  ssize_t ignored = write(message_fd, message.data(), message.size());
  (void)ignored;
  _exit(kExitInputError);
}

std::string FirstLine(const std::string& text) {
  size_t begin = text.find_first_not_of(" \t\r\n=");
  if (begin == std::string::npos) return "";
  const size_t end = text.find('\n', begin);
  std::string line = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  if (line.size() > 200) line = line.substr(0, 200) + "...";
  return line;
}

}  // namespace

void CheckNetcdfStructure(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the file");
  std::error_code ec;
  const size_t file_size = static_cast<size_t>(fs::file_size(path, ec));
  if (ec) throw InputError(path, 0, "", "cannot read the file's size: " + ec.message());
  char magic[8] = {0};
  in.read(magic, sizeof(magic));
  if (in.gcount() >= 4 && std::memcmp(magic, "CDF", 3) == 0 &&
      (magic[3] == 1 || magic[3] == 2 || magic[3] == 5)) {
    // The header is at the start of the file and never longer than the file.
    in.clear();
    in.seekg(0);
    std::string bytes(file_size, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(file_size));
    bytes.resize(static_cast<size_t>(in.gcount()));
    Header h(path, std::move(bytes), file_size);
    h.Skip(4, "magic");
    CheckClassicHeader(&h, magic[3]);
    return;
  }
  CheckHdf5Superblock(path, in, file_size);
}

void ProbeNetcdfInChild(const std::string& path, const NetcdfProbeLimits& limits) {
  std::error_code ec;
  const double file_size = static_cast<double>(fs::file_size(path, ec));
  const size_t extra = limits.extra_address_space_bytes > 0
                           ? limits.extra_address_space_bytes
                           : std::max(kMinimumExtraAddressSpace, static_cast<size_t>(file_size) *
                                                                     kExtraAddressSpacePerFileByte);
  const double cpu =
      limits.cpu_time_s > 0 ? limits.cpu_time_s : kMinimumCpuTime + kCpuTimePerFileByte * file_size;
  const double wall = limits.wall_time_s > 0 ? limits.wall_time_s : kWallTimePerCpuTime * cpu;

  int message_pipe[2], stderr_pipe[2];
  if (pipe2(message_pipe, O_CLOEXEC) != 0) {
    throw InputError(path, 0, "",
                     std::string("cannot start the check of the file: ") + std::strerror(errno));
  }
  if (pipe2(stderr_pipe, O_CLOEXEC) != 0) {
    close(message_pipe[0]);
    close(message_pipe[1]);
    throw InputError(path, 0, "",
                     std::string("cannot start the check of the file: ") + std::strerror(errno));
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(message_pipe[0]);
    close(stderr_pipe[0]);
    ChildMain(path, message_pipe[1], stderr_pipe[1], extra, cpu);
  }
  close(message_pipe[1]);
  close(stderr_pipe[1]);
  if (pid < 0) {
    close(message_pipe[0]);
    close(stderr_pipe[0]);
    throw InputError(
        path, 0, "",
        std::string("cannot start the check of the file (fork): ") + std::strerror(errno));
  }
  std::string message, errors;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wall);
  pollfd fds[2] = {{message_pipe[0], POLLIN, 0}, {stderr_pipe[0], POLLIN, 0}};
  int open_fds = 2;
  while (open_fds > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    const int ready = poll(fds, 2, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = read(fds[i].fd, buffer, sizeof(buffer));
      if (n > 0) {
        std::string& into = i == 0 ? message : errors;
        into.append(buffer, static_cast<size_t>(
                                std::min<ssize_t>(n, static_cast<ssize_t>(kMaxCapturedStderr))));
        if (into.size() > kMaxCapturedStderr) into.resize(kMaxCapturedStderr);
      } else if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  if (timed_out) kill(pid, SIGKILL);
  for (pollfd& f : fds) {
    if (f.fd >= 0) close(f.fd);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string prefix = "the netCDF/HDF5 library ";
  const std::string detail = FirstLine(errors).empty() ? "" : " (" + FirstLine(errors) + ")";
  if (timed_out) {
    throw InputError(path, 0, "",
                     prefix + "did not finish reading the file within " +
                         std::to_string(static_cast<int>(wall)) + " s: corrupt or unreadable");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitInputError) {
    throw InputError(path, 0, "",
                     "the file cannot be read: " + message + " (the file is truncated or corrupt)");
  }
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU) {
    throw InputError(path, 0, "",
                     prefix + "used more than " + std::to_string(static_cast<int>(cpu)) +
                         " s of CPU time reading the file: corrupt or unreadable");
  }
  const std::string how = WIFSIGNALED(status)
                              ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ", " +
                                    strsignal(WTERMSIG(status)) + ")"
                              : "failed (exit code " + std::to_string(WEXITSTATUS(status)) + ")";
  throw InputError(path, 0, "",
                   prefix + how + " reading the file, within a limit of " +
                       std::to_string(extra >> 20) + " MiB of memory: the file is corrupt" +
                       detail);
}

void GuardNetcdfFile(const std::string& path) {
  // A file that passed is known by its path and its content (FNV-1a hash), not by its time stamp:
  // a file rewritten within one tick of the file system's clock (the fuzzer's scratch file) is
  // checked again.
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the caller's open names the problem
  uint64_t hash = 14695981039346656037ull;
  uint64_t size = 0;
  std::vector<char> buffer(size_t{1} << 16);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
    const auto n = static_cast<size_t>(in.gcount());
    for (size_t i = 0; i < n; ++i) {
      hash = (hash ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
    }
    size += n;
  }
  std::error_code ec;
  const auto key = std::make_tuple(fs::weakly_canonical(path, ec).string(), size, hash);
  static std::mutex mutex;
  static std::set<std::tuple<std::string, uint64_t, uint64_t>> passed;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (passed.count(key) > 0) return;
  }
  CheckNetcdfStructure(path);
  ProbeNetcdfInChild(path);
  std::lock_guard<std::mutex> lock(mutex);
  passed.insert(key);
}

}  // namespace flapfarm::hydro
