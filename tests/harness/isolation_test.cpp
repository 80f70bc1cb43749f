// Runs that survive (issue 15): units in worker processes, where a unit
// that crashes, hangs or allocates too much costs only its own rows
// (harness/executor.hpp, harness/worker_pool.hpp); the journal and --resume
// (harness/journal.hpp), down to a run killed with SIGKILL at a seeded
// random point; Ctrl-C; the output folder rule; the progress line.
//
// The crashing, hanging and allocating methods exist only here: they are
// handed to run_methods directly (the builtin catalogue never holds them;
// a test checks that). The CLI's flags are tested with builtin methods at
// the end: a hook that let the shipped binary load crashing methods would
// be a foot-gun, and run_methods is exactly what `run` calls.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

#include "core/error.hpp"
#include "harness/executor.hpp"
#include "harness/journal.hpp"
#include "harness/progress.hpp"
#include "harness/results_file.hpp"
#include "harness/run.hpp"
#include "harness/summary.hpp"
#include "harness/unit_json.hpp"
#include "harness/worker_pool.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

using namespace tb;
using tb::test::TempDir;

namespace {

// Leaves "s0".."s{n-1}", in memory, with a truth.
Dataset leaves(int n) {
  std::vector<Sample> samples;
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.id = "s" + std::to_string(i);
    s.level = Level::Leaf;
    s.truth[Trait::LeafLength] = 0.1;
    for (int k = 0; k < 20 + i; ++k) s.cloud.points.emplace_back(0.001 * k, 0.0, 0.0);
    samples.push_back(std::move(s));
  }
  return dataset_from_samples("test-leaves", std::move(samples));
}

// A leaf method that measures the point count (and its seed, so a wrong
// seed shows), and on sample `victim` does `what`.
enum class Misbehaviour { None, Segfault, Hang, Allocate, Exit, Sleep };
Method test_method(const std::string& id, Misbehaviour what, const std::string& victim = "s1") {
  Method m;
  m.id = id;
  m.traits = {Trait::LeafLength, Trait::LeafWidth};
  m.citation = {"test", "none"};
  m.measure = [what, victim](const Sample& s, const MethodCall& call) {
    if (s.id == victim || what == Misbehaviour::Sleep) {
      switch (what) {
        case Misbehaviour::Segfault: std::raise(SIGSEGV); break;
        case Misbehaviour::Hang: std::this_thread::sleep_for(std::chrono::hours(1)); break;
        case Misbehaviour::Allocate: {
          std::vector<char> big(std::size_t{4} << 30);  // 4 GiB, past any limit below
          big[12345] = 1;
          if (big[12345] != 1) throw Error(Error::Kind::Input, "unreachable");
          break;
        }
        case Misbehaviour::Exit: std::_Exit(3);
        case Misbehaviour::Sleep: std::this_thread::sleep_for(std::chrono::milliseconds(40)); break;
        case Misbehaviour::None: break;
      }
    }
    Measurement out;
    out.values[Trait::LeafLength] = static_cast<double>(s.cloud.size()) * 1e-3;
    out.values[Trait::LeafWidth] = static_cast<double>(call.seed % 997) * 1e-4;
    out.details["points"] = static_cast<double>(s.cloud.size());
    return out;
  };
  return m;
}

// results.csv with the seconds column blanked (timing is not a result).
std::string without_seconds(const RunResult& run) {
  RunResult r = run;
  for (auto& row : r.rows) row.seconds = 0.0;
  return results_csv(r);
}

const ResultRow& row_of(const RunResult& run, const std::string& sample, const std::string& method, Trait trait) {
  for (const auto& r : run.rows)
    if (r.sample_id == sample && r.method == method && r.trait == trait) return r;
  throw std::runtime_error("no row " + sample + " " + method);
}

RunOptions isolated(int jobs) {
  RunOptions o;
  o.jobs = jobs;
  o.execution.isolate = true;
  return o;
}

}  // namespace

TEST(Isolation, TheTestOnlyMethodsAreNotInTheBuiltinCatalogue) {
  for (const char* id : {"lw.test_segfault", "lw.test_hang", "lw.test_allocate", "lw.test_exit", "lw.test_sleep"})
    EXPECT_EQ(builtin_methods().find(id), nullptr) << id;
}

TEST(Isolation, ACrashingUnitBecomesACrashedRowAndTheRunGoesOn) {
  const Dataset ds = leaves(4);
  const Method good = test_method("lw.test_good", Misbehaviour::None);
  const Method bad = test_method("lw.test_segfault", Misbehaviour::Segfault);
  for (int jobs : {1, 2}) {
    const auto run = run_methods(ds, {&good, &bad}, isolated(jobs));
    ASSERT_EQ(run.rows.size(), 4u * 2u * 2u);
    EXPECT_EQ(run.units_missing, 0u);
    for (const auto& r : run.rows) {
      const bool victim = r.sample_id == "s1" && r.method == "lw.test_segfault";
      EXPECT_EQ(r.ok, !victim) << r.sample_id << " " << r.method << ": " << r.error;
      if (victim) {
        EXPECT_EQ(r.failure, Failure::Crashed);
        EXPECT_EQ(r.error, "lw.test_segfault: killed by signal 11 (SIGSEGV)");
      }
    }
    // The unit after the crash in the same sample's batch (none here: the
    // crashing method is last) and every other sample ran: the same rows as
    // a run without the crashing method, less its own.
    const auto alone = run_methods(ds, {&good}, isolated(jobs));
    for (const auto& r : alone.rows) {
      const auto& same = row_of(run, r.sample_id, r.method, r.trait);
      EXPECT_EQ(same.estimate, r.estimate);
    }
    const std::string csv = results_csv(run);
    EXPECT_NE(csv.find(",crashed,lw.test_segfault: killed by signal 11 (SIGSEGV),"), std::string::npos) << csv;
  }
}

TEST(Isolation, TheRestOfACrashedBatchRunsInAFreshWorker) {
  // The crashing method comes first: the good method's unit of the same
  // sample is the rest of the batch, and must still run.
  const Dataset ds = leaves(3);
  const Method bad = test_method("lw.test_exit", Misbehaviour::Exit);
  const Method good = test_method("lw.test_good", Misbehaviour::None);
  const auto run = run_methods(ds, {&bad, &good}, isolated(1));
  const auto& crashed = row_of(run, "s1", "lw.test_exit", Trait::LeafLength);
  EXPECT_EQ(crashed.failure, Failure::Crashed);
  EXPECT_EQ(crashed.error, "lw.test_exit: exited with status 3");
  const auto& after = row_of(run, "s1", "lw.test_good", Trait::LeafLength);
  EXPECT_TRUE(after.ok) << after.error;
  EXPECT_DOUBLE_EQ(*after.estimate, 21e-3);
}

TEST(Isolation, AHangingUnitTimesOutAlone) {
  const Dataset ds = leaves(3);
  const Method good = test_method("lw.test_good", Misbehaviour::None);
  const Method hang = test_method("lw.test_hang", Misbehaviour::Hang);
  RunOptions o = isolated(2);
  o.execution.timeout_seconds = 0.5;
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = run_methods(ds, {&hang, &good}, o);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 30.0);
  const auto& r = row_of(run, "s1", "lw.test_hang", Trait::LeafWidth);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::Timeout);
  EXPECT_EQ(r.error, "lw.test_hang: timed out after 0.5 s");
  std::size_t ok = 0;
  for (const auto& row : run.rows) ok += row.ok;
  EXPECT_EQ(ok, run.rows.size() - 2);
  EXPECT_NE(results_csv(run).find(",timeout,lw.test_hang: timed out after 0.5 s,"), std::string::npos);
}

TEST(Isolation, AnAllocationPastTheMemoryLimitIsAMemoryRow) {
  const Dataset ds = leaves(2);
  const Method hungry = test_method("lw.test_allocate", Misbehaviour::Allocate);
  RunOptions o = isolated(1);
  o.execution.memory_limit_bytes = std::uint64_t{1} << 30;  // 1 GiB; the method asks for 4
  const auto run = run_methods(ds, {&hungry}, o);
  const auto& r = row_of(run, "s1", "lw.test_allocate", Trait::LeafLength);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failure, Failure::Memory);
  EXPECT_EQ(r.error, "lw.test_allocate: out of memory (std::bad_alloc)");
  EXPECT_TRUE(row_of(run, "s0", "lw.test_allocate", Trait::LeafLength).ok);
  // Summaries count them apart from plain errors.
  const auto summary = summarize(run, {.resamples = 0, .seed = 1});
  ASSERT_FALSE(summary.empty());
  EXPECT_EQ(summary[0].n_failed, 1u);
  EXPECT_EQ(summary[0].failed_by_status.at("memory"), 1u);
}

TEST(Isolation, WorkerProcessesGiveTheSameBytesAsThreadsWhateverTheJobs) {
  const Dataset ds = leaves(7);
  const Method a = test_method("lw.test_good", Misbehaviour::None);
  const Method* pca = &builtin_methods().get("lw.pca_box");
  RunOptions threads;
  threads.execution.isolate = false;
  threads.jobs = 1;
  const std::string reference = without_seconds(run_methods(ds, {&a, pca}, threads));
  for (int jobs : {1, 2, 5}) EXPECT_EQ(without_seconds(run_methods(ds, {&a, pca}, isolated(jobs))), reference) << jobs;
}

TEST(Isolation, StatusesReadBackFromResultsCsvAndAnUnknownOneIsRefused) {
  const std::string text =
      "sample_id,method,trait,truth,estimate,status,error,seconds,details\n"
      "a,lw.x,leaf_length,0.1,,crashed,lw.x: killed by signal 9 (SIGKILL),0.5,\n"
      "a,lw.y,leaf_length,0.1,,timeout,lw.y: timed out after 2 s,2,\n"
      "a,lw.z,leaf_length,0.1,,memory,lw.z: out of memory (std::bad_alloc),0.1,\n"
      "a,lw.w,leaf_length,0.1,,error,lw.w: declined,0.1,\n";
  const auto rows = parse_results_csv(text, "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].failure, Failure::Crashed);
  EXPECT_EQ(rows[1].failure, Failure::Timeout);
  EXPECT_EQ(rows[2].failure, Failure::Memory);
  EXPECT_EQ(rows[3].failure, Failure::Error);
  RunResult run;
  run.rows = rows;
  EXPECT_EQ(results_csv(run), text);
  try {
    (void)parse_results_csv("sample_id,method,trait,truth,estimate,status,error,seconds\na,lw.x,leaf_length,,,lost,,0\n",
                            "old.csv");
    FAIL() << "an unknown status was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("old.csv: line 2: status 'lost' is not one of ok, error, crashed, timeout, memory"),
              std::string::npos)
        << e.what();
  }
}

TEST(Isolation, ParsesMemorySizes) {
  EXPECT_EQ(parse_memory_size("8G", "--memory-limit"), std::uint64_t{8} << 30);
  EXPECT_EQ(parse_memory_size("512m", "--memory-limit"), std::uint64_t{512} << 20);
  EXPECT_EQ(parse_memory_size("1.5GB", "--memory-limit"), std::uint64_t{3} << 29);
  EXPECT_EQ(parse_memory_size("20000000", "--memory-limit"), 20000000u);
  for (const char* bad : {"", "G", "8X", "-1G", "1M", "nanG"}) {
    try {
      (void)parse_memory_size(bad, "--memory-limit");
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Usage);
      EXPECT_NE(std::string(e.what()).find("--memory-limit expects a size such as 8G"), std::string::npos);
    }
  }
}

TEST(Isolation, SigintStopsAnIsolatedRunWithoutRecordingTheUnitsInFlight) {
  // In a child process of the test, so that the signal reaches only it.
  TempDir dir;
  const auto file = dir.path() / "journal.jsonl";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const Dataset ds = leaves(3);
    const Method hang = test_method("lw.test_hang", Misbehaviour::Hang, "s0");
    RunOptions o = isolated(1);
    Journal journal = Journal::start(file, nlohmann::json{{"test", 1}});
    o.journal = &journal;
    const auto run = run_methods(ds, {&hang}, o);
    // s0 hung and was stopped: not in the rows, not in the journal.
    std::_Exit(run.units_missing == 3 && run.rows.empty() && journal.size() == 0 ? 42 : 1);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << describe_wait_status(status);
  EXPECT_EQ(WEXITSTATUS(status), 42);
  const auto fp = journal_fingerprint(file);
  ASSERT_TRUE(fp.has_value());
  EXPECT_EQ(*fp, (nlohmann::json{{"test", 1}}));
}

TEST(Resume, ARunKilledAtARandomPointResumesToTheSameResults) {
  const Dataset ds = leaves(12);
  const Method slow = test_method("lw.test_sleep", Misbehaviour::Sleep);
  const Method* pca = &builtin_methods().get("lw.pca_box");
  const std::vector<const Method*> methods{&slow, pca};
  RunOptions o = isolated(2);
  o.seed = 5;
  const std::string uninterrupted = without_seconds(run_methods(ds, methods, o));
  RunResult planned;
  planned.dataset = ds.name;
  planned.seed = o.seed;
  for (const auto* m : methods) planned.methods.push_back(m->id);
  const auto fingerprint = run_fingerprint(planned, {});

  std::mt19937 rng(20261221);  // the kill point: seeded
  for (int trial = 0; trial < 2; ++trial) {
    TempDir dir;
    const auto file = dir.path() / "journal.jsonl";
    const std::size_t kill_after = std::uniform_int_distribution<std::size_t>(2, 16)(rng);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      Journal journal = Journal::start(file, fingerprint);
      RunOptions oc = o;
      oc.journal = &journal;
      (void)run_methods(ds, methods, oc);
      std::_Exit(0);
    }
    // SIGKILL once the journal holds kill_after units (header aside).
    for (int waited = 0; waited < 3000; ++waited) {
      std::ifstream in(file);
      std::size_t lines = 0;
      std::string line;
      while (std::getline(in, line)) ++lines;
      if (lines >= kill_after + 1) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed: " << describe_wait_status(status);

    Journal journal = Journal::resume(file, fingerprint);
    const std::size_t before = journal.size();
    EXPECT_GE(before, kill_after);
    EXPECT_LT(before, 24u);
    RunOptions resumed = o;
    resumed.journal = &journal;
    const auto run = run_methods(ds, methods, resumed);
    EXPECT_EQ(journal.size(), 24u);
    EXPECT_EQ(without_seconds(run), uninterrupted) << "killed after " << kill_after << " units";
  }
}

TEST(Resume, AJournalOfAnotherRunIsRefusedAndATornLastLineDropped) {
  TempDir dir;
  const auto file = dir.path() / "journal.jsonl";
  const nlohmann::json a{{"seed", 1}, {"dataset", "d"}}, b{{"seed", 2}, {"dataset", "d"}};
  {
    Journal j = Journal::start(file, a);
    j.append(nlohmann::json{{"u", 1}}, nlohmann::json{{"rows", 1}});
  }
  {
    std::ofstream torn(file, std::ios::app | std::ios::binary);
    torn << R"({"unit":{"u":2},"out)";
  }
  try {
    (void)Journal::resume(file, b);
    FAIL() << "resumed another run's journal";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
    EXPECT_NE(std::string(e.what()).find("is the journal of a different run (seed (journal 1, this run 2) differ)"),
              std::string::npos)
        << e.what();
  }
  {
    Journal j = Journal::resume(file, a);
    EXPECT_EQ(j.size(), 1u);
    ASSERT_NE(j.find(nlohmann::json{{"u", 1}}), nullptr);
    EXPECT_EQ(j.find(nlohmann::json{{"u", 2}}), nullptr);
    j.append(nlohmann::json{{"u", 2}}, nlohmann::json{{"rows", 2}});
  }
  Journal j = Journal::resume(file, a);
  EXPECT_EQ(j.size(), 2u);
  try {
    (void)Journal::resume(dir.path() / "absent.jsonl", a);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.jsonl does not exist"), std::string::npos) << e.what();
  }
}

TEST(Resume, AnOutFolderOfAnotherRunIsRefusedUnlessForced) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const nlohmann::json a{{"seed", 1}}, b{{"seed", 2}};
  prepare_out_folder(out, a, false, false);  // absent: fine
  std::filesystem::create_directories(out / "plots");
  { Journal j = Journal::start(out / "journal.jsonl", a); j.append({{"u", 1}}, {{"o", 1}}); }
  dir.write("out/results.csv", "x\n");
  dir.write("out/plots/old.png", "x");
  dir.write("out/notes.txt", "the user's own file");
  prepare_out_folder(out, a, false, false);  // the same run again: its old files go
  EXPECT_FALSE(std::filesystem::exists(out / "results.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "plots"));
  EXPECT_TRUE(std::filesystem::exists(out / "notes.txt"));
  { Journal j = Journal::start(out / "journal.jsonl", a); j.append({{"u", 1}}, {{"o", 1}}); }
  dir.write("out/results.csv", "x\n");
  try {
    prepare_out_folder(out, b, false, false);
    FAIL() << "mixed two runs";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
    EXPECT_NE(std::string(e.what()).find("holds the outputs of a different run (journal.jsonl, results.csv)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(std::filesystem::exists(out / "results.csv"));
  prepare_out_folder(out, b, false, true);  // --force
  EXPECT_FALSE(std::filesystem::exists(out / "results.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "journal.jsonl"));
  EXPECT_TRUE(std::filesystem::exists(out / "notes.txt"));
  // Outputs without a journal: an unknown run.
  dir.write("out/report.md", "# old\n");
  try {
    prepare_out_folder(out, b, false, false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("an unknown run (report.md)"), std::string::npos) << e.what();
  }
}

TEST(Progress, TheLineCountsUnitsFailuresAndTheSlowest) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("run", ProgressMode::On, f);
    EXPECT_TRUE(p.shown());
    p.start(10, 2);
    p.unit_done(false, "lw.pca_box", 0.25);
    p.unit_done(true, "lw.geodesic_dijkstra", 3.21);
    p.unit_done(false, "lw.chord", 0.5);
    const std::string line = p.line();
    EXPECT_EQ(line.rfind("run: 5/10 units, 1 failed, 0:00 elapsed, ~0:00 left, slowest lw.geodesic_dijkstra 3.2 s", 0),
              0u)
        << line;
  }
  std::rewind(f);
  char buf[4096] = {};
  const auto n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const std::string text(buf, n);
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(text.back(), '\n');
  Progress off("run", ProgressMode::Off);
  EXPECT_FALSE(off.shown());
  EXPECT_EQ(clock_text(3723.4), "1:02:03");
  EXPECT_EQ(clock_text(59.6), "1:00");
}

// The CLI: the folder rule, --resume, --force, statuses' flags.
TEST(ResumeCli, ARunResumesFromItsJournalAndRefusesAnotherRunsFolder) {
  TempDir dir;
  const std::string out = (dir.path() / "out").string();
  const std::string base = "run --methods 'lw.pca_box,lw.chord' --bootstrap 0 --jobs 2 --out '" + out + "'";
  auto r = test::run_cli(base);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "a progress line on a pipe";
  const std::string full = test::read_file(dir.path() / "out" / "results.csv");
  const auto rows = read_results_csv(dir.path() / "out" / "results.csv");

  // Keep the header and three units, as a run killed there leaves it.
  const auto journal = dir.path() / "out" / "journal.jsonl";
  std::string kept;
  {
    std::ifstream in(journal);
    std::string line;
    for (int i = 0; i < 4 && std::getline(in, line); ++i) kept += line + "\n";
  }
  dir.write("out/journal.jsonl", kept);
  std::filesystem::remove(dir.path() / "out" / "results.csv");
  r = test::run_cli(base + " --resume --progress");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("run: "), std::string::npos) << r.err;
  const auto resumed = read_results_csv(dir.path() / "out" / "results.csv");
  ASSERT_EQ(resumed.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(resumed[i].sample_id, rows[i].sample_id);
    EXPECT_EQ(resumed[i].method, rows[i].method);
    EXPECT_EQ(resumed[i].estimate, rows[i].estimate);
    EXPECT_EQ(resumed[i].ok, rows[i].ok);
  }

  // Another seed into the same folder: refused, then forced.
  r = test::run_cli(base + " --seed 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out " + out + " holds the outputs of a different run"), std::string::npos) << r.err;
  r = test::run_cli(base + " --seed 2 --resume");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is the journal of a different run (seed (journal 1, this run 2)"), std::string::npos) << r.err;
  r = test::run_cli(base + " --seed 2 --force");
  EXPECT_EQ(r.code, 0) << r.err;
  // The same command twice: a rerun of the same run is allowed.
  r = test::run_cli(base + " --seed 2");
  EXPECT_EQ(r.code, 0) << r.err;
  (void)full;

  r = test::run_cli(base + " --memory-limit 3X");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--memory-limit expects a size such as 8G"), std::string::npos) << r.err;
  r = test::run_cli(base + " --in-process --timeout 5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--timeout and --memory-limit need worker processes"), std::string::npos) << r.err;
  r = test::run_cli(base + " --timeout 60 --memory-limit 4G --quiet --force");
  EXPECT_EQ(r.code, 0) << r.err;

  // --resume where nothing was started (a requeued job's first try) starts.
  const std::string fresh = (dir.path() / "fresh").string();
  r = test::run_cli("run --methods lw.pca_box --bootstrap 0 --resume --out '" + fresh + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("note: --resume: no " + fresh + "/journal.jsonl: starting the run"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "fresh" / "results.csv"));
}
