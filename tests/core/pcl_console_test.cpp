// PCL's console output goes through one place (core/pcl_console.hpp): by
// default nothing PCL prints reaches stderr; set_pcl_console_verbose(true),
// the CLI's --verbose, shows it, in the process and in the worker processes
// `run` forks. The warning is real: greedy projection (area.gpt_mesh) on a
// raw random leaf with few neighbours per point prints "Not enough
// neighbors are considered".
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/pcl_console.hpp"
#include "datasets/write.hpp"
#include "harness/executor.hpp"
#include "methods/method.hpp"
#include "support/area_shapes.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using namespace tb::test;

namespace {

constexpr const char* kWarning = "Not enough neighbors are considered";

// A flat leaf of random points, meshed raw (no down-sampling, no MLS) with
// a long search radius and only 10 neighbours: GPT runs out of neighbours.
Sample warning_leaf() {
  return make_ellipse_leaf(ellipse_spec(0.06, 0.03, std::numeric_limits<double>::infinity(), 4000), "leaf");
}
const Settings kFewNeighbours = {{"voxel_spacings", "0"}, {"mls_spacings", "0"}, {"radius_spacings", "10"},
                                 {"max_neighbours", "10"}};
const char* kSetFewNeighbours =
    "--set area.gpt_mesh:voxel_spacings=0 --set area.gpt_mesh:mls_spacings=0 "
    "--set area.gpt_mesh:radius_spacings=10 --set area.gpt_mesh:max_neighbours=10";

// stderr (file descriptor 2, where PCL's fprintf goes) while the method runs.
std::string stderr_of_gpt_mesh(const Sample& leaf) {
  testing::internal::CaptureStderr();
  const MethodOutcome r = run_one(builtin_methods().get("area.gpt_mesh"), leaf, {.settings = kFewNeighbours});
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(r.error, "");  // the method still measures; only PCL complained
  return err;
}

// Puts the process back to the default after a test that turned PCL on.
struct RestoreQuiet {
  ~RestoreQuiet() { set_pcl_console_verbose(false); }
};

}  // namespace

TEST(PclConsole, QuietByDefaultAndTheWarningShowsWhenVerbose) {
  const RestoreQuiet restore;
  const Sample leaf = warning_leaf();
  EXPECT_FALSE(pcl_console_verbose());
  EXPECT_EQ(stderr_of_gpt_mesh(leaf), "");
  set_pcl_console_verbose(true);
  EXPECT_TRUE(pcl_console_verbose());
  EXPECT_NE(stderr_of_gpt_mesh(leaf).find(kWarning), std::string::npos);
  set_pcl_console_verbose(false);
  EXPECT_EQ(stderr_of_gpt_mesh(leaf), "");
}

// The CLI: measure (in process) and run (units in forked worker processes,
// the default) are quiet unless --verbose.
TEST(PclConsole, CliHidesPclUnlessVerboseAlsoInWorkerProcesses) {
  const TempDir dir;
  write_ply(dir.path() / "leaf.ply", warning_leaf().cloud, Precision::Double);
  dir.write("manifest.csv", "sample_id,path,level,unit\nleaf,leaf.ply,leaf,m\n");
  const std::string measure = " --method area.gpt_mesh --set voxel_spacings=0 --set mls_spacings=0 "
                              "--set radius_spacings=10 --set max_neighbours=10 '" + (dir.path() / "leaf.ply").string() + "'";
  const CliResult quiet = run_cli("measure" + measure);
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find(kWarning), std::string::npos) << quiet.err;
  const CliResult verbose = run_cli("measure --verbose" + measure);
  ASSERT_EQ(verbose.code, 0) << verbose.err;
  EXPECT_NE(verbose.err.find(kWarning), std::string::npos) << verbose.err;
  EXPECT_EQ(verbose.out.find(kWarning), std::string::npos);  // stdout keeps only the JSON object

  const std::string run = "run --dataset '" + dir.path().string() + "' --methods area.gpt_mesh --jobs 1 --bootstrap 0 " +
                          kSetFewNeighbours + " --quiet --out '";
  const CliResult run_quiet = run_cli(run + (dir.path() / "out-quiet").string() + "'");
  ASSERT_EQ(run_quiet.code, 0) << run_quiet.err;
  EXPECT_EQ(run_quiet.err.find(kWarning), std::string::npos) << run_quiet.err;
  const CliResult run_verbose = run_cli(run + (dir.path() / "out-verbose").string() + "' --verbose");
  ASSERT_EQ(run_verbose.code, 0) << run_verbose.err;
  EXPECT_NE(run_verbose.err.find(kWarning), std::string::npos) << run_verbose.err;
}
