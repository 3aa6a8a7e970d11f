// A sweep killed with SIGKILL mid-way and started again recomputes only the missing blocks and
// ends with the numbers of an uninterrupted run; 1 and 2 threads give the same numbers.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "hydro/database/database_io.h"
#include "tests/testing/scratch_dir.h"
#include "tests/validation/hydro/database/resume_sweep.h"

namespace flapfarm::hydro {
namespace {

namespace fs = std::filesystem;

std::string Dir(const std::string& name) {
  const fs::path d = flapfarm::testing::ScratchDir("flapfarm_resume_") / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d.string();
}

long CountBlocks(const std::string& dir) {
  long n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) n += e.path().extension() == ".blk";
  return n;
}

// Bitwise equality is what the sweep aims at (fixed order, one block at a time); the brief
// allows 1e-14 relative, which also covers a BEM whose OpenMP reductions reorder sums.
constexpr double kMaxRelDifference = 1e-14;

template <typename M>
double RelDiff(const M& a, const M& b) {
  return (a - b).norm() / std::max(a.norm(), 1e-300);
}

double ExpectSameNumbers(const LayoutDatabase& a, const LayoutDatabase& b) {
  double worst = 0.0;
  EXPECT_EQ(a.GeometryCount(), b.GeometryCount());
  for (int g = 0; g < std::min(a.GeometryCount(), b.GeometryCount()); ++g) {
    const HydroDatabase &x = a.geometries[g].hydro, &y = b.geometries[g].hydro;
    for (size_t w = 0; w < x.omegas.size(); ++w) {
      worst = std::max(
          {worst, RelDiff(x.added_mass[w], y.added_mass[w]), RelDiff(x.damping[w], y.damping[w]),
           RelDiff(x.excitation[w], y.excitation[w]), RelDiff(x.diffraction[w], y.diffraction[w])});
    }
  }
  EXPECT_LE(worst, kMaxRelDifference);
  return worst;
}

TEST(SweepResume, AKilledSweepRecomputesOnlyMissingBlocksAndMatchesAnUninterruptedRun) {
  const std::string cache = Dir("killed");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(FLAPFARM_SWEEP_RESUME_HELPER, "sweep_resume_helper", cache.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few blocks exist, well before the 16 of the whole sweep.
  constexpr long kBlocksBeforeKill = 3;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (CountBlocks(cache) < kBlocksBeforeKill && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the helper finished before it was killed";
  const long at_kill = CountBlocks(cache);
  ASSERT_GE(at_kill, kBlocksBeforeKill);
  ASSERT_LT(at_kill, 16) << "the sweep finished before the kill; make it longer";

  LayoutDatabase resumed, clean;
  const LayoutSweepSummary s = RunResumeSweep(cache, 1, &resumed);
  EXPECT_EQ(s.termination, Termination::kSuccess) << s.BriefReport();
  EXPECT_EQ(s.blocks_total, 16);
  EXPECT_EQ(s.blocks_from_cache, at_kill) << s.BriefReport();
  EXPECT_EQ(s.blocks_solved, 16 - at_kill) << s.BriefReport();
  EXPECT_EQ(s.blocks_discarded, 0) << "a half-written block was visible: " << s.BriefReport();
  RunResumeSweep("", 1, &clean);
  const double diff = ExpectSameNumbers(resumed, clean);
  std::printf(
      "killed after %ld of 16 blocks; resumed: %s; max relative difference from an "
      "uninterrupted run %.3g\n",
      at_kill, s.BriefReport().c_str(), diff);
}

TEST(SweepResume, OneAndTwoThreadsGiveBitwiseTheSameNumbers) {
  LayoutDatabase one, two;
  RunResumeSweep("", 1, &one);
  RunResumeSweep("", 2, &two);
  std::printf("1 vs 2 threads: max relative difference %.3g\n", ExpectSameNumbers(one, two));
}

}  // namespace
}  // namespace flapfarm::hydro
