// experiment --resume (harness/experiment.hpp, "Resume"): an experiment
// killed with SIGKILL part-way (in its main run, in a data sweep's run, in
// an option sweep) and resumed writes the same files, seconds aside, as one
// that ran straight through; another experiment's folder or journal is
// refused naming what differs, and --force replaces it. And `merge --out`
// follows run's folder rule.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "harness/experiment.hpp"
#include "harness/journal.hpp"
#include "harness/worker_pool.hpp"
#include "support/cli.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace tb;
using tb::test::message_of;
using tb::test::TempDir;

namespace {

// Small, and slow enough to be killed part-way: area.gpt_mesh meshes every
// leaf; a noise sweep of two values; an option sweep of two.
std::string experiment_text(int seed) {
  return "name: resumable\npreset: eggplant-kinect\ncount: 3\nseed: " + std::to_string(seed) +
         "\nmethods: 'lw.pca_box,area.gpt_mesh'\nbootstrap: 50\n"
         "sweeps:\n"
         "  - {name: noise, parameter: noise_mm, values: [0, 1], sensor: ideal, density_per_mm2: 0.25, count: 2}\n"
         "  - {name: mu, parameter: option, method: area.gpt_mesh, option: mu, values: [4, 6]}\n";
}

ExperimentContext in_process() {
  ExperimentContext ctx;
  ctx.jobs = 1;
  ctx.execution.isolate = false;
  return ctx;
}

std::size_t lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

// A CSV with its timing columns blanked: the only values a resumed
// experiment may write differently (the units that ran again took their own
// time).
std::string without_timings(const fs::path& file) {
  const CsvTable t = read_csv(file);
  std::string out;
  for (const auto& h : t.header) out += h + ",";
  out += "\n";
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      out += (i < t.header.size() && t.header[i].find("seconds") != std::string::npos ? "" : row[i]) + ",";
    out += "\n";
  }
  return out;
}

// Every file of an experiment folder but the journals (whose lines come in
// the order units ended), by relative path: CSVs without their timings,
// the rest as bytes, but for the lines that print a wall time.
std::map<std::string, std::string> contents(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), root).generic_string();
    if (e.path().extension() == ".jsonl") {
      out[rel] = "(journal)";
      continue;
    }
    if (e.path().extension() == ".csv") {
      out[rel] = without_timings(e.path());
      continue;
    }
    if (e.path().extension() == ".png" || e.path().extension() == ".html" || e.path().filename() == "summary.json" ||
        e.path().filename() == "run.json") {
      out[rel] = "(present)";  // carry the seconds (charts of runtime, provenance)
      continue;
    }
    // Reports: a table whose last column is "s / sample" loses that column;
    // a "wall time" line is dropped.
    std::ifstream in(e.path(), std::ios::binary);
    std::string line, text;
    bool timed_table = false;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] != '|') timed_table = false;
      if (line.size() >= 14 && line.compare(line.size() - 14, 14, "| s / sample |") == 0) timed_table = true;
      if (line.find("wall time") != std::string::npos) continue;
      if (timed_table && line.size() > 1) line = line.substr(0, line.rfind('|', line.size() - 2) + 1);
      text += line + "\n";
    }
    out[rel] = text;
  }
  return out;
}

}  // namespace

TEST(ExperimentResume, KilledPartWayAndResumedWritesTheSameFiles) {
  TempDir d;
  const auto file = d.write("x.yaml", experiment_text(2));
  const ExperimentSpec spec = read_experiment(file);
  const auto straight = d.path() / "straight";
  (void)run_experiment(spec, straight, in_process());
  const auto expected = contents(straight);
  ASSERT_TRUE(expected.count("report.md"));
  ASSERT_TRUE(expected.count("sweeps/mu/journals/mu_4.jsonl"));

  // Where to kill: a run step's journal holding at least `units` units.
  struct KillPoint {
    std::string journal;
    std::size_t units;
  };
  const std::vector<KillPoint> kill_points = {{"run/journal.jsonl", 2},  // the main run
                                              {"sweeps/noise/runs/noise_mm_1/run/journal.jsonl", 1},
                                              {"sweeps/mu/journals/mu_6.jsonl", 1}};
  for (std::size_t k = 0; k < kill_points.size(); ++k) {
    const KillPoint& at = kill_points[k];
    const auto out = d.path() / ("killed_" + std::to_string(k));
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        (void)run_experiment(spec, out, in_process());
      } catch (...) {
        std::_Exit(3);
      }
      std::_Exit(0);
    }
    for (int waited = 0; waited < 60000 && lines_of(out / at.journal) < at.units + 1; ++waited)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << at.journal << ": the experiment finished before it was killed: "
                                     << describe_wait_status(status);
    EXPECT_FALSE(fs::exists(out / "report.md")) << at.journal;

    // Without --resume the folder is the same experiment's: it starts again
    // (not tried here); with it, it goes on.
    ExperimentContext resume = in_process();
    resume.resume = true;
    (void)run_experiment(spec, out, resume);
    const auto got = contents(out);
    ASSERT_EQ(got.size(), expected.size()) << at.journal;
    for (const auto& [rel, text] : expected) {
      ASSERT_TRUE(got.count(rel)) << at.journal << ": " << rel << " missing";
      EXPECT_TRUE(got.at(rel) == text) << at.journal << ": " << rel << " differs:\n" << got.at(rel);
    }
  }
}

// Another experiment file (here: another seed) into the folder: refused
// with and without --resume, naming what differs; --force replaces it.
TEST(ExperimentResume, AnotherExperimentsFolderIsRefusedUnlessForced) {
  TempDir d;
  const std::string small = "name: small\npreset: eggplant-kinect\ncount: 2\nmethods: lw.pca_box\nbootstrap: 0\nseed: ";
  const auto a = read_experiment(d.write("a.yaml", small + "1\n"));
  const auto b = read_experiment(d.write("b.yaml", small + "2\n"));
  const auto out = d.path() / "out";
  (void)run_experiment(a, out, in_process());
  ExperimentContext resume = in_process();
  resume.resume = true;
  const std::string journal = (out / "journal.jsonl").string();
  EXPECT_EQ(message_of([&] { (void)run_experiment(b, out, resume); }),
            "experiment --resume: " + journal + " is the journal of a different experiment (file_hash (journal \"" +
                a.file_hash + "\", this run \"" + b.file_hash +
                "\"); seed (journal 1, this run 2) differ); run without --resume into another folder, or with --force "
                "to start this one again");
  EXPECT_NE(message_of([&] { (void)run_experiment(b, out, in_process()); })
                .find("experiment --out " + out.string() + " holds the outputs of a different experiment"),
            std::string::npos);
  // The same experiment resumed: nothing to do but the files again.
  (void)run_experiment(a, out, resume);
  // Outputs with no journal (written before experiments had one).
  fs::remove(out / "journal.jsonl");
  EXPECT_EQ(message_of([&] { (void)run_experiment(a, out, in_process()); }),
            "experiment --out " + out.string() +
                " holds the outputs of an unknown experiment (no journal.jsonl) (data, report.md, run); choose a new "
                "folder, --resume it, or --force to remove them and run again");
  ExperimentContext force = in_process();
  force.force = true;
  (void)run_experiment(b, out, force);
  EXPECT_TRUE(fs::exists(out / "report.md"));
  const auto fp = journal_fingerprint(out / "journal.jsonl");
  ASSERT_TRUE(fp.has_value());
  EXPECT_EQ(*fp, experiment_fingerprint(b));
}

// merge --out into a folder holding another run's outputs: refused unless
// --force; the same merge again is allowed.
TEST(MergeCli, AnotherRunsFolderIsRefusedUnlessForced) {
  TempDir d;
  const std::string p = d.path().string();
  for (const char* shard : {"0/2", "1/2"}) {
    const auto r = test::run_cli(std::string("run --methods lw.pca_box --bootstrap 0 --quiet --shard ") + shard +
                                 " --out '" + p + "/s" + shard[0] + "'");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  auto r = test::run_cli("run --methods lw.chord --bootstrap 0 --quiet --out '" + p + "/other'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string merge = "merge --bootstrap 0 '" + p + "/s0' '" + p + "/s1' --out '" + p + "/other'";
  r = test::run_cli(merge);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out " + p + "/other holds the outputs of a different run"), std::string::npos) << r.err;
  r = test::run_cli(merge + " --force");
  ASSERT_EQ(r.code, 0) << r.err;
  r = test::run_cli(merge);  // the same merge again
  EXPECT_EQ(r.code, 0) << r.err;
  r = test::run_cli("run --methods lw.chord --bootstrap 0 --quiet --out '" + p + "/other'");
  EXPECT_EQ(r.code, 2);  // a run into the merge's folder: refused in turn
  EXPECT_NE(r.err.find("holds the outputs of a different run"), std::string::npos) << r.err;
}
