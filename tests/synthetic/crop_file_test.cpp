// Crop files (synthetic/crop_file.hpp): the six presets write the recorded
// datasets byte for byte (those of the C++ tables they replaced, apart from
// the one recorded change the hash file's header names); every file loads and
// `crop show` re-parses to the same preset; bad files are refused naming
// file, line, key and valid range; an edited copy changes what is drawn;
// the CLI's exit codes.
#include "synthetic/crop_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "datasets/manifest.hpp"
#include "harness/synth.hpp"
#include "support/cli.hpp"
#include "support/errors.hpp"
#include "support/paths.hpp"
#include "support/temp_dir.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

const EmbeddedFile& builtin(const std::string& name) {
  for (const auto& f : embedded_crop_files())
    if (fs::path(f.path).stem() == name) return f;
  throw std::runtime_error("no built-in crop file " + name);
}

// `text` with the first occurrence of `from` replaced by `to` (which must exist).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The 1-based line of the first line starting with `prefix`.
int line_of(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(prefix, 0) == 0) return n;
  return -1;
}

// The recorded hashes (tests/synthetic/crop_file_hashes.sha256, its header
// says how and from which commit they were taken): path -> sha256.
std::map<std::string, std::string> recorded_hashes() {
  std::map<std::string, std::string> out;
  std::ifstream in(fs::path(test::source_dir()) / "tests/synthetic/crop_file_hashes.sha256");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    out[line.substr(66)] = line.substr(0, 64);
  }
  return out;
}

// Hashes of every file under `dir`/`name`, the way the recorded ones were
// taken (find | sort | xargs sha256sum from `dir`).
std::map<std::string, std::string> hashes_of(const fs::path& dir, const std::string& name) {
  const fs::path list = dir / (name + ".sha256");
  const std::string cmd = "cd '" + dir.string() + "' && find ./" + name + " -type f | sort | xargs sha256sum > '" +
                          list.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::map<std::string, std::string> out;
  std::ifstream in(list);
  std::string line;
  while (std::getline(in, line)) out[line.substr(66)] = line.substr(0, 64);
  return out;
}

TEST(CropFile, PresetsWriteTheirRecordedDatasets) {
  const auto recorded = recorded_hashes();
  ASSERT_EQ(recorded.size(), 497u);
  test::TempDir dir;
  struct Run {
    std::string preset, folder, flags;
  };
  std::vector<Run> runs;
  for (const auto& p : all_presets()) runs.push_back({p.name, p.name, ""});
  for (const char* p : {"eggplant-kinect", "corn-tof-v3", "lettuce-kinect", "corn-kinect"})
    runs.push_back({p, std::string(p) + "-all", " --write-views --write-meshes"});
  std::size_t compared = 0;
  for (const auto& r : runs) {
    const auto cli = test::run_cli("synth --preset " + r.preset + " --count 2 --seed 7 --jobs 2 --out " + r.folder +
                                       r.flags,
                                   dir.path());
    ASSERT_EQ(cli.code, 0) << cli.err;
    const auto now = hashes_of(dir.path(), r.folder);
    std::set<std::string> expected_paths;
    for (const auto& [path, hash] : recorded)
      if (path.rfind("./" + r.folder + "/", 0) == 0) expected_paths.insert(path);
    EXPECT_EQ(now.size(), expected_paths.size()) << r.folder;
    for (const auto& path : expected_paths) {
      const auto it = now.find(path);
      if (it == now.end()) {
        ADD_FAILURE() << path << " was not written";
        continue;
      }
      EXPECT_EQ(it->second, recorded.at(path)) << path << " differs from the recorded output";
      ++compared;
    }
  }
  EXPECT_EQ(compared, recorded.size());
}

TEST(CropFile, EveryPresetFileIsWhatCropShowPrintsAndParsesBack) {
  ASSERT_EQ(all_presets().size(), 6u);
  for (const auto& f : embedded_crop_files()) {
    SCOPED_TRACE(std::string(f.path));
    const Preset p = parse_crop_text(f.text, std::string(f.path));
    EXPECT_EQ(fs::path(f.path).stem().string(), p.name);
    // The committed file is exactly what crop show prints: comments cannot drift from the table.
    const std::string shown = crop_file_text(p);
    EXPECT_EQ(shown, std::string(f.text));
    EXPECT_EQ(crop_file_text(parse_crop_text(shown, "shown.yaml")), shown);
    const auto cli = test::run_cli("crop show " + p.name);
    EXPECT_EQ(cli.code, 0) << cli.err;
    EXPECT_EQ(cli.out, shown);
    // The source tree's file is the one the binary embeds.
    EXPECT_EQ(slurp(fs::path(test::source_dir()) / f.path), std::string(f.text));
  }
}

// The crop files committed beside results/ (the maize twin that
// scripts/maize_sim_to_real.sh reads, the ablations' step files) still load:
// a key added to the format must be added to them too, or
// scripts/reproduce_all.sh stops at their step.
TEST(CropFile, EveryCropFileCommittedUnderResultsLoads) {
  const fs::path results = fs::path(test::source_dir()) / "results";
  std::size_t loaded = 0;
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    const fs::path rel = fs::relative(e.path(), results);
    if (*rel.begin() == "experiments") continue;  // experiment files, not crop files
    const std::string text = slurp(e.path());
    if (text.find("\nlevel: ") == std::string::npos || text.find("\nleaf:") == std::string::npos) continue;
    SCOPED_TRACE(rel.string());
    EXPECT_NO_THROW((void)load_crop_file(e.path()));
    ++loaded;
  }
  EXPECT_GE(loaded, 1u) << "results/maize-sim-to-real/maize-polycam-twin.yaml at least";
}

TEST(CropFile, EveryKeyLineCarriesItsComment) {
  for (const auto& f : embedded_crop_files()) {
    std::istringstream in{std::string(f.text)};
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      EXPECT_THAT(line, HasSubstr("  # ")) << f.path;
      const bool section = line[0] != ' ' && line.find(":  # ") == line.find(':');
      if (!section) {
        EXPECT_THAT(line, HasSubstr("; source: ")) << f.path;
      }
    }
  }
  for (const auto& k : crop_keys()) {
    SCOPED_TRACE(k.key);
    EXPECT_FALSE(k.meaning.empty());
    EXPECT_FALSE(k.source.empty());
    EXPECT_FALSE(k.type.empty());
  }
}

TEST(CropFile, ParsedPresetHoldsTheFilesNumbersExactly) {
  const Preset& egg = find_preset("eggplant-kinect");
  EXPECT_FALSE(egg.plants);
  EXPECT_EQ(egg.count, 20);
  EXPECT_EQ(egg.sensor, SensorKind::KinectV2);
  EXPECT_EQ(egg.leaf.length.lo, 0.10);
  EXPECT_EQ(egg.leaf.length.hi, 0.22);
  EXPECT_EQ(egg.leaf.thickness.lo, 0.25e-3);
  EXPECT_EQ(egg.rig.distance, 0.9);
  const Preset& maranta = find_preset("maranta-mvs");
  EXPECT_EQ(maranta.leaf_counts, (std::vector<int>{23, 21}));
  EXPECT_EQ(maranta.architecture, PlantKind::Maranta);
  const Preset& lettuce = find_preset("lettuce-kinect");
  EXPECT_EQ(lettuce.days, (std::vector<int>{28, 35, 42, 49, 56, 63, 70}));
  EXPECT_EQ(lettuce.rig.capture.frames_averaged, 50);
  EXPECT_EQ(find_preset("corn-tof-v3").rig.camera.name, "sr4000");
  EXPECT_EQ(find_preset("corn-kinect").crop_radius, 0.95);
}

TEST(CropFile, TextAndNumbersRoundTripExactly) {
  Preset p = find_preset("corn-kinect");
  p.description = "two \"quoted\" words: a colon, # a hash\nand a second line";
  p.leaf.length = {0.1 + 0.2, 1.0 / 3.0};  // no short decimal form
  p.rig.distance = 1e-3 * 1234.5678;
  const Preset back = parse_crop_text(crop_file_text(p), "edited.yaml");
  EXPECT_EQ(back.description, p.description);
  EXPECT_EQ(back.leaf.length.lo, p.leaf.length.lo);
  EXPECT_EQ(back.leaf.length.hi, p.leaf.length.hi);
  EXPECT_EQ(back.rig.distance, p.rig.distance);
  EXPECT_EQ(crop_file_text(back), crop_file_text(p));
}

TEST(CropFile, ResolvesANameOrAPath) {
  EXPECT_EQ(resolve_crop("corn-kinect").name, "corn-kinect");
  test::TempDir dir;
  const fs::path file = dir.path() / "soy.yaml";
  spit(file, edited(std::string(builtin("eggplant-kinect").text), "name: \"eggplant-kinect\"", "name: \"soy\""));
  EXPECT_EQ(resolve_crop(file.string()).name, "soy");
  EXPECT_EQ(load_crop_file(file).name, "soy");
  EXPECT_THAT(test::message_of([] { (void)resolve_crop("soybean"); }),
              HasSubstr("crop 'soybean': neither a preset (eggplant-kinect, maranta-mvs"));
  EXPECT_THAT(test::message_of([&] { (void)load_crop_file(dir.path() / "none.yaml"); }),
              HasSubstr("none.yaml: cannot be read"));
}

// Each refusal names the file, the line, the key and the valid range.
TEST(CropFile, BadFilesAreRefusedNamingFileLineKeyAndRange) {
  const std::string egg(builtin("eggplant-kinect").text);
  const std::string lettuce(builtin("lettuce-kinect").text);
  const auto refusal = [](const std::string& text) {
    return test::message_of([&] { (void)parse_crop_text(text, "soy.yaml"); });
  };

  // Unknown key.
  const std::string unknown = edited(egg, "  aspect: ", "  aspekt: ");
  EXPECT_THAT(refusal(unknown), HasSubstr(fmt::format("soy.yaml:{}: leaf.aspekt: unknown key (known in leaf: ",
                                                      line_of(unknown, "  aspekt:"))));
  EXPECT_THAT(refusal(edited(egg, "count: 20", "cuont: 20")), HasSubstr("cuont: unknown key (known: name,"));

  // Wrong type.
  const std::string wrong = edited(egg, "  length_m: [0.1, 0.22]", "  length_m: big");
  EXPECT_EQ(refusal(wrong), fmt::format("soy.yaml:{}: leaf.length_m: expected [min, max], got 'big'; valid: [min, max] "
                                        "with min <= max, both in (0, 2] m",
                                        line_of(wrong, "  length_m:")));
  EXPECT_THAT(refusal(edited(egg, "count: 20", "count: 2.5")), HasSubstr("count: value is not an integer: '2.5'"));
  EXPECT_THAT(refusal(edited(egg, "sensor: kinect_v2", "sensor: kinect")),
              HasSubstr("sensor: 'kinect' is not a known value; valid: one of kinect_v2 | sr4000 | mvs | ideal"));
  EXPECT_THAT(refusal(egg + "plant: 3\n"), HasSubstr("plant: expected a section of keys (architecture, "));

  // Out of range, and an empty range.
  const std::string far = edited(egg, "  distance_m: 0.9", "  distance_m: 12");
  EXPECT_EQ(refusal(far), fmt::format("soy.yaml:{}: rig.distance_m: value 12 is outside (0, 10]; valid: number in "
                                      "(0, 10] m",
                                      line_of(far, "  distance_m:")));
  EXPECT_THAT(refusal(edited(egg, "count: 20", "count: 0")),
              HasSubstr(":8: count: value 0 is outside [1, 100000]; valid: integer in [1, 100000] samples"));
  EXPECT_THAT(refusal(edited(egg, "  length_m: [0.1, 0.22]", "  length_m: [0.3, 0.2]")),
              HasSubstr("leaf.length_m: min 0.3 is above max 0.2"));
  EXPECT_THAT(refusal(edited(egg, "  length_m: [0.1, 0.22]", "  length_m: [0.1, 3]")),
              HasSubstr("leaf.length_m: max 3 is outside (0, 2]"));

  // Missing key: the line of its section.
  const std::string missing = edited(egg, "  aspect: [1.2, 1.7]", "  # aspect removed");
  EXPECT_THAT(refusal(missing), HasSubstr(fmt::format("soy.yaml:{}: leaf.aspect: missing key; valid: [min, max] with "
                                                      "min <= max, both in [0.1, 100]",
                                                      line_of(missing, "leaf:"))));
  EXPECT_THAT(refusal(edited(egg, "count: 20", "")), HasSubstr("soy.yaml:1: count: missing key"));

  // A key the crop does not use: lettuce rosettes set elevation by leaf age.
  const std::string unused = edited(lettuce, "  roll_deg:", "  elevation_deg: [0, 10]\n  roll_deg:");
  EXPECT_THAT(refusal(unused), HasSubstr(fmt::format("soy.yaml:{}: leaf.elevation_deg: not used here: only for level leaf "
                                                     "or a plant.architecture other than lettuce",
                                                     line_of(unused, "  elevation_deg:"))));

  // Not YAML, not a map.
  EXPECT_THAT(refusal("name: [1, 2"), HasSubstr("soy.yaml:"));
  EXPECT_THAT(refusal("- 1\n- 2\n"), HasSubstr("soy.yaml:1: a crop file is a map of keys"));
}

double truth_of(const SampleSource& s, Trait t) { return s.meta.truth.at(t); }

// An edited copy: bigger leaves and the camera farther away. The leaves'
// true lengths follow the new range, the camera stands at the new distance,
// and it sees fewer points of the same leaf.
TEST(CropFile, AnEditedCopyChangesWhatIsDrawn) {
  const std::string egg(builtin("eggplant-kinect").text);
  std::string soy = edited(egg, "name: \"eggplant-kinect\"", "name: \"soy\"");
  soy = edited(soy, "  length_m: [0.1, 0.22]", "  length_m: [0.3, 0.36]");
  test::TempDir dir;
  spit(dir.path() / "soy.yaml", soy);
  const auto synth = test::run_cli("synth --crop soy.yaml --count 4 --seed 3 --out soy", dir.path());
  ASSERT_EQ(synth.code, 0) << synth.err;
  EXPECT_THAT(synth.out, HasSubstr("soy.yaml: 4 samples"));
  const Dataset ds = read_dataset(dir.path() / "soy");
  ASSERT_EQ(ds.samples.size(), 4u);
  for (const auto& s : ds.samples) {
    EXPECT_EQ(s.meta.id.rfind("soy_", 0), 0u) << s.meta.id;
    EXPECT_GE(truth_of(s, Trait::LeafLength), 0.3);
    EXPECT_LE(truth_of(s, Trait::LeafLength), 0.36);
  }

  // The camera distance: the same leaf (same name, same seed), seen from 1.05 m instead of 0.9 m.
  const Preset near = parse_crop_text(egg, "eggplant-kinect.yaml");
  const Preset far = parse_crop_text(edited(egg, "  distance_m: 0.9", "  distance_m: 1.05"), "far.yaml");
  SampleOptions o;
  o.keep_views = true;
  const auto a = make_sample(near, 0, 3, o), b = make_sample(far, 0, 3, o);
  EXPECT_EQ(a.model.leaves[0].truth, b.model.leaves[0].truth);  // the leaf is the same
  ASSERT_EQ(b.views.size(), 1u);
  const Vec3 aim(0, 0, far.rig.aim_height);
  EXPECT_NEAR((a.views[0].true_pose.translation() - aim).norm(), 0.9, 1e-12);
  EXPECT_NEAR((b.views[0].true_pose.translation() - aim).norm(), 1.05, 1e-12);
  EXPECT_LT(b.scan.size(), a.scan.size());
}

TEST(CropFile, CommandLine) {
  test::TempDir dir;
  // list presets: name, level, sensor, count, one line.
  const auto list = test::run_cli("list presets");
  ASSERT_EQ(list.code, 0);
  EXPECT_THAT(list.out, HasSubstr("eggplant-kinect\tleaf\tkinect_v2\t20\tsingle eggplant leaves"));
  EXPECT_THAT(list.out, HasSubstr("corn-tof-v3\tplant\tsr4000\t5\t"));
  EXPECT_THAT(list.out, HasSubstr("maranta-mvs\tplant\tmvs\t2\t"));

  const auto unknown = test::run_cli("crop show soybean");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("crop 'soybean': neither a preset"));
  EXPECT_EQ(test::run_cli("crop").code, 2);

  const auto neither = test::run_cli("synth --out x", dir.path());
  EXPECT_EQ(neither.code, 2);
  EXPECT_THAT(neither.err, HasSubstr("give exactly one of --preset NAME"));
  const auto both = test::run_cli("synth --preset eggplant-kinect --crop x.yaml --out x", dir.path());
  EXPECT_EQ(both.code, 2);
  EXPECT_FALSE(fs::exists(dir.path() / "x"));

  // A bad file: exit 2 before any work (no output folder).
  spit(dir.path() / "bad.yaml", edited(std::string(builtin("eggplant-kinect").text), "  views: 1", "  views: 0"));
  const auto bad = test::run_cli("synth --crop bad.yaml --out bad", dir.path());
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("bad.yaml:"));
  EXPECT_THAT(bad.err, HasSubstr("rig.views: value 0 is outside [1, 3600]"));
  EXPECT_FALSE(fs::exists(dir.path() / "bad"));
  EXPECT_EQ(test::run_cli("synth --crop missing.yaml --out m", dir.path()).code, 2);

  // crop show of a user's file prints it checked and commented.
  const auto shown = test::run_cli("crop show bad.yaml", dir.path());
  EXPECT_EQ(shown.code, 2);
  spit(dir.path() / "ok.yaml", "# mine\n" + std::string(builtin("corn-kinect").text));
  const auto ok = test::run_cli("crop show ok.yaml", dir.path());
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.out, std::string(builtin("corn-kinect").text));
}

}  // namespace
}  // namespace tb
