#ifndef FLAPFARM_TESTS_TESTING_SCRATCH_DIR_H_
#define FLAPFARM_TESTS_TESTING_SCRATCH_DIR_H_

// The scratch folders of a test program: `ScratchDir("flapfarm_x_")` is
// <temp>/flapfarm_x_<pid>, created on first use and removed with everything in it when the
// program exits (set FLAPFARM_KEEP_SCRATCH=1 to keep them for a look after a failure). One
// registry per program (an inline function's static), safe to call from several threads.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <system_error>

namespace flapfarm::testing {

class ScratchRegistry {
 public:
  static ScratchRegistry& Get() {
    static ScratchRegistry registry;
    return registry;
  }
  std::filesystem::path Dir(const std::string& prefix) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()));
    std::lock_guard<std::mutex> lock(mutex_);
    std::filesystem::create_directories(dir);
    dirs_.insert(dir);
    return dir;
  }
  ~ScratchRegistry() {
    const char* keep = std::getenv("FLAPFARM_KEEP_SCRATCH");
    if (keep != nullptr && std::string(keep) == "1") return;
    for (const std::filesystem::path& dir : dirs_) {
      std::error_code ignored;  // a folder already gone, or busy, is left as it is
      std::filesystem::remove_all(dir, ignored);
    }
  }

 private:
  ScratchRegistry() = default;
  std::mutex mutex_;
  std::set<std::filesystem::path> dirs_;
};

inline std::filesystem::path ScratchDir(const std::string& prefix) {
  return ScratchRegistry::Get().Dir(prefix);
}

}  // namespace flapfarm::testing

#endif  // FLAPFARM_TESTS_TESTING_SCRATCH_DIR_H_
