// `mpirun -np K flapfarm run` (issue 17, studies/distributed.h) against the serial run of the same
// study, on a coarse BEM study (1 thread per rank on 2 and 3 ranks, and 2 threads on 2 ranks) and
// on the optimum-separation study at its regression setting (1 thread, 2 and 3 ranks): summary.json
// and every CSV table the same byte for byte, but for the fields that time the run; and a sweep
// whose rank 1 is killed mid-way, rerun, that solves only the blocks missing from the cache and
// ends with the serial results.
//
// Excluded from the comparison, because they time the run: summary.json's "created_utc", every
// headline whose key ends in "_time_s" (bem_wall_time_s), the seconds at the end of the BEM
// sweep's note ("... 0 failed), 9.67 s"), and every CSV column whose name ends in "time_s"
// (solver_terminations.csv: wall_time_s). Everything else, numbers as printed, must be equal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/regression/studies/cli_runner.h"
#include "tests/regression/studies/coarse_settings.h"

extern char** environ;

namespace {

using namespace flapfarm_regression;

// One thread per rank (the brief of the tests: rank counts, not thread counts, vary here), and
// mpirun allowed to run as root (containers and CI run as root).
class MpiEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    setenv("OMP_NUM_THREADS", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  }
};
const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new MpiEnvironment);

// A coarse flap_coefficients (3 m panels; the browser check's setting with four periods more):
// 4 geometries x 8 periods = 32 blocks, a quarter of a second each on one core.
const char kCoarseBem[] =
    "--set flap.panel_size_m=3.0 "
    "--set sweep.periods_s=[5.0,6.0,7.0,8.0,9.0,10.0,11.0,12.0] "
    "--set sweep.separations_m=[10.0,33.0,45.0]";
constexpr long kCoarseBemBlocks = 4 * 8;

std::string Mpirun(int ranks, int threads = 1) {
  const std::string launcher =
      std::string(FLAPFARM_MPIEXEC) + " -np " + std::to_string(ranks) + " --oversubscribe ";
  if (threads == 1) return launcher;
  return "env OMP_NUM_THREADS=" + std::to_string(threads) + " " + launcher +
         "--bind-to none -x OMP_NUM_THREADS ";
}

// Runs `flapfarm run STUDY` (under mpirun with `ranks` > 0) into dir/out with its own cache
// dir/cache, so every run solves its blocks itself.
CliResult RunStudy(const fs::path& dir, const std::string& study, const std::string& settings,
                   int ranks, int threads = 1) {
  const std::string command = (ranks > 0 ? Mpirun(ranks, threads) : std::string()) + FLAPFARM_CLI +
                              " run " + Study(study) + " --out " + (dir / "out").string() +
                              " --cache " + (dir / "cache").string() + " " + settings + " 2>&1";
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The seconds (and, with `counts`, the block counts) of the BEM sweep's note masked.
std::string MaskSweepNote(const std::string& text, bool counts) {
  static const std::regex seconds(R"(failed\), [-+0-9.e]+ s)");
  static const std::regex blocks(R"(blocks \([0-9]+ solved, [0-9]+ from cache)");
  std::string out = std::regex_replace(text, seconds, "failed), <s> s");
  if (counts) out = std::regex_replace(out, blocks, "blocks (<n> solved, <n> from cache");
  return out;
}

nlohmann::json MaskedSummary(const fs::path& out, bool counts) {
  nlohmann::json j = ReadJson(out / "summary.json");
  j.erase("created_utc");
  for (auto& [key, value] : j["results"].items()) {
    if (key.size() > 7 && key.compare(key.size() - 7, 7, "_time_s") == 0) value.erase("value");
  }
  for (const char* list : {"notes", "provenance", "warnings"}) {
    for (auto& line : j[list]) {
      if (line.is_string()) line = MaskSweepNote(line.get<std::string>(), counts);
    }
  }
  return j;
}

// A CSV table without its columns named *time_s.
std::string MaskedCsv(const fs::path& path) {
  std::istringstream in(ReadText(path));
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (header) {
      for (const std::string& c : cells) {
        keep.push_back(!(c.size() >= 6 && c.compare(c.size() - 6, 6, "time_s") == 0));
      }
      header = false;
    }
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i >= keep.size() || keep[i]) out += cells[i] + ",";
    }
    out += "\n";
  }
  return out;
}

// Every CSV of `a` is in `b` with the same bytes outside the timing columns, and the summaries
// agree outside the timing fields. Returns how many CSV tables were compared.
int ExpectSameReport(const fs::path& a, const fs::path& b, bool mask_counts = false) {
  EXPECT_EQ(MaskedSummary(a, mask_counts).dump(1), MaskedSummary(b, mask_counts).dump(1));
  int tables = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    if (entry.path().extension() != ".csv") continue;
    const fs::path other = b / entry.path().filename();
    EXPECT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(MaskedCsv(entry.path()), MaskedCsv(other)) << entry.path().filename();
    ++tables;
  }
  return tables;
}

long CountBlocks(const fs::path& cache) {
  long n = 0;
  for (const auto& entry : fs::directory_iterator(cache)) n += entry.path().extension() == ".blk";
  return n;
}

// "N blocks (S solved, C from cache, D discarded, F failed)" of the sweep's note.
std::map<std::string, long> SweepCounts(const fs::path& out) {
  const nlohmann::json j = ReadJson(out / "summary.json");
  static const std::regex note(
      R"(([0-9]+) blocks \(([0-9]+) solved, ([0-9]+) from cache, ([0-9]+) discarded, ([0-9]+) failed\))");
  for (const auto& line : j["notes"]) {
    std::smatch m;
    const std::string text = line.get<std::string>();
    if (std::regex_search(text, m, note)) {
      return {{"total", std::stol(m[1])},
              {"solved", std::stol(m[2])},
              {"cached", std::stol(m[3])},
              {"discarded", std::stol(m[4])},
              {"failed", std::stol(m[5])}};
    }
  }
  return {};
}

TEST(Mpi, TheBemSweepOnTwoAndThreeRanksAndTwoThreadsGivesTheSerialReportBitForBit) {
  const fs::path root = Scratch("mpi_bem");
  const CliResult serial = RunStudy(root / "serial", "flap_coefficients.toml", kCoarseBem, 0);
  ASSERT_EQ(serial.exit_code, 0) << serial.output;
  for (int ranks : {2, 3}) {
    const fs::path dir = root / ("np" + std::to_string(ranks));
    const CliResult r = RunStudy(dir, "flap_coefficients.toml", kCoarseBem, ranks);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Every block solved once, by some rank, into the one cache folder.
    EXPECT_EQ(CountBlocks(dir / "cache"), kCoarseBemBlocks);
    // 4 geometries x (radiation, excitation).
    EXPECT_EQ(ExpectSameReport(root / "serial" / "out", dir / "out"), 8);
  }
  // And with two OpenMP threads in each of two ranks.
  const fs::path dir = root / "np2_threads2";
  const CliResult r = RunStudy(dir, "flap_coefficients.toml", kCoarseBem, 2, /*threads=*/2);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ExpectSameReport(root / "serial" / "out", dir / "out"), 8);
}

TEST(Mpi, TheOptimumSeparationStudyOnTwoAndThreeRanksGivesTheSerialReportBitForBit) {
  const fs::path root = Scratch("mpi_optimum_separation");
  const CliResult serial =
      RunStudy(root / "serial", "optimum_separation.toml", kCoarseOptimumSeparation, 0);
  ASSERT_EQ(serial.exit_code, 0) << serial.output;
  const std::map<std::string, long> counts = SweepCounts(root / "serial" / "out");
  ASSERT_FALSE(counts.empty());
  EXPECT_EQ(counts.at("solved"), 12 * 5);  // 11 build + 1 held-out separations x 5 periods
  for (int ranks : {2, 3}) {
    const fs::path dir = root / ("np" + std::to_string(ranks));
    const CliResult r = RunStudy(dir, "optimum_separation.toml", kCoarseOptimumSeparation, ranks);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_GE(ExpectSameReport(root / "serial" / "out", dir / "out"), 5);
  }
}

// Issue 17 with issue 14's layout search: the flap's characteristics (a block per frequency) and
// the layout optimisation's Ipopt starts (a block per start) shared out over two ranks give the
// serial report, optimum included.
TEST(Mpi, TheArrayLayoutStudyAndItsLayoutSearchOnTwoRanksGiveTheSerialReportBitForBit) {
  const fs::path root = Scratch("mpi_array_layout");
  const CliResult serial =
      RunStudy(root / "serial", "array_layout.toml", kCoarseArrayLayoutOptimisation, 0);
  ASSERT_EQ(serial.exit_code, 0) << serial.output;
  const fs::path dir = root / "np2";
  const CliResult r = RunStudy(dir, "array_layout.toml", kCoarseArrayLayoutOptimisation, 2);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GE(ExpectSameReport(root / "serial" / "out", dir / "out"), 2);
}

TEST(Mpi, AnErrorOnRankZeroAloneEndsTheWholeJobWithItsExitCode) {
  // Rank 0 alone opens the output folder, and finds it taken; the other rank is already waiting
  // for blocks and must not be left waiting.
  const fs::path root = Scratch("mpi_error");
  fs::create_directories(root / "out");
  std::ofstream(root / "out" / "someone_elses_file.txt") << "keep";
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = RunStudy(root, "flap_coefficients.toml", kCoarseBem, 2);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("output folder exists and is not empty"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(root / "out" / "someone_elses_file.txt"));
  // Ended at once: a rank left waiting for blocks would hold the job until mpirun is killed.
  constexpr double kMaxSecondsForAnAbort = 30.0;  // mpirun start-up and abort take ~1 s here
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            kMaxSecondsForAnAbort);
}

// The ranks of an mpirun job: pid by OMPI_COMM_WORLD_RANK, the children of `mpirun`.
std::map<int, pid_t> RanksOf(pid_t mpirun) {
  std::map<int, pid_t> ranks;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(ReadText(entry.path() / "stat"));
    std::string pid, comm, state;
    long ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid != mpirun) continue;
    const std::string env = ReadText(entry.path() / "environ");
    const std::string key = std::string("OMPI_COMM_WORLD_RANK=");
    const size_t at = env.find(key);
    if (at != std::string::npos) ranks[std::stoi(env.substr(at + key.size()))] = std::stoi(pid);
  }
  return ranks;
}

TEST(Mpi, ARankKilledMidSweepIsResumedFromTheCacheSolvingOnlyTheMissingBlocks) {
  const fs::path root = Scratch("mpi_kill");
  const CliResult serial = RunStudy(root / "serial", "flap_coefficients.toml", kCoarseBem, 0);
  ASSERT_EQ(serial.exit_code, 0) << serial.output;

  // mpirun -np 2 in the background; rank 1 gets SIGKILL once two blocks are in the cache.
  const fs::path dir = root / "killed";
  fs::create_directories(dir / "cache");
  std::vector<std::string> args = {FLAPFARM_MPIEXEC,
                                   "-np",
                                   "2",
                                   "--oversubscribe",
                                   FLAPFARM_CLI,
                                   "run",
                                   Study("flap_coefficients.toml"),
                                   "--out",
                                   (dir / "out").string(),
                                   "--cache",
                                   (dir / "cache").string()};
  {
    std::istringstream settings(kCoarseBem);
    std::string word;
    while (settings >> word) args.push_back(word);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string log = (root / "killed.log").string();
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t mpirun = -1;
  ASSERT_EQ(posix_spawn(&mpirun, argv[0], &files, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);

  // A sweep of 32 blocks of ~0.25 s on 2 ranks takes seconds; 2 blocks show it has begun.
  constexpr long kBlocksBeforeKill = 2;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool killed = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (CountBlocks(dir / "cache") >= kBlocksBeforeKill) {
      const std::map<int, pid_t> ranks = RanksOf(mpirun);
      if (ranks.count(1)) {
        killed = ::kill(ranks.at(1), SIGKILL) == 0;
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int status = 0;
  waitpid(mpirun, &status, 0);
  ASSERT_TRUE(killed) << ReadText(log);
  // The job ended with its rank and wrote no report.
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << ReadText(log);
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  const long cached = CountBlocks(dir / "cache");
  ASSERT_GE(cached, kBlocksBeforeKill);
  ASSERT_LT(cached, kCoarseBemBlocks) << "the sweep finished before the kill: nothing to resume";

  // The rerun (3 ranks this time) reads the finished blocks and solves only the others.
  const CliResult rerun = RunStudy(dir, "flap_coefficients.toml", kCoarseBem + std::string(""), 3);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  const std::map<std::string, long> counts = SweepCounts(dir / "out");
  ASSERT_FALSE(counts.empty());
  EXPECT_EQ(counts.at("total"), kCoarseBemBlocks);
  EXPECT_EQ(counts.at("cached"), cached);
  EXPECT_EQ(counts.at("solved"), kCoarseBemBlocks - cached);
  EXPECT_EQ(counts.at("discarded"), 0);
  EXPECT_EQ(CountBlocks(dir / "cache"), kCoarseBemBlocks);
  ExpectSameReport(root / "serial" / "out", dir / "out", /*mask_counts=*/true);
}

}  // namespace
