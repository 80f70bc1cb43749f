// Experiment files: strict parsing, and a small experiment end to end (its
// dataset, run, paper comparison and sweep all written).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>

#include "core/csv.hpp"

#include "core/error.hpp"
#include "harness/experiment.hpp"
#include "support/errors.hpp"
#include "support/paths.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace tb;
using tb::test::message_of;

namespace {
fs::path write(const tb::test::TempDir& d, const std::string& name, const std::string& text) { return d.write(name, text); }

// The context of an experiment whose paper tables are in `tables`.
ExperimentContext with_tables(const fs::path& tables) {
  ExperimentContext ctx;
  ctx.paper_tables = tables;
  return ctx;
}
}  // namespace

TEST(Experiment, FilesAreReadStrictly) {
  tb::test::TempDir d;
  EXPECT_NE(message_of([&] { (void)read_experiment(write(d, "a.yaml", "name: x\npreset: eggplant-kinect\ncolour: red\n")); })
                .find("colour: unknown key"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_experiment(write(d, "b.yaml", "name: x\n")); }).find("preset: required"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_experiment(write(d, "c.yaml", "name: x\npreset: tomato\n")); }).find("unknown preset"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "d.yaml",
                                          "name: x\npreset: eggplant-kinect\nsweeps:\n  - name: s\n    parameter: wind\n    values: [1]\n"));
            }).find("'wind' (known: noise_mm"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_experiment(write(d, "e.yaml", "name: x\npreset: eggplant-kinect\ncount: many\n")); })
                .find("count: cannot read"),
            std::string::npos);
  EXPECT_THROW((void)read_experiment(write(d, "f.yaml", "[unclosed")), Error);
  const auto sweep_error = [&](const std::string& name, const std::string& sweep) {
    return message_of([&] {
      (void)read_experiment(write(d, name, "name: x\npreset: eggplant-kinect\nsweeps:\n  - " + sweep + "\n"));
    });
  };
  EXPECT_NE(sweep_error("g.yaml", "{name: s, parameter: option, values: [1]}").find("needs method and option"),
            std::string::npos);
  EXPECT_NE(sweep_error("h.yaml", "{name: s, parameter: option, method: lw.boundary_polygon, option: colour, values: [1]}")
                .find("method lw.boundary_polygon has no option 'colour'"),
            std::string::npos);
  EXPECT_NE(sweep_error("i.yaml", "{name: s, parameter: option, method: lw.boundary_polygon, option: strip_width, values: [5]}")
                .find("strip_width"),
            std::string::npos);
  EXPECT_NE(sweep_error("j.yaml", "{name: s, parameter: option, method: lw.boundary_polygon, option: strip_width, "
                                  "values: [0.002], sensor: ideal}")
                .find("runs on the main data"),
            std::string::npos);
  EXPECT_NE(sweep_error("k.yaml", "{name: s, parameter: noise_mm, option: strip_width, values: [1]}")
                .find("belong to parameter: option"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "l.yaml", "name: x\npreset: eggplant-kinect\nsettings: {lw.nothing: {a: 1}}\n"));
            }).find("settings.lw.nothing: unknown method id"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "m.yaml", "name: x\npreset: eggplant-kinect\nplant_cloud: pot\n"));
            }).find("plant_cloud: 'pot'"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "n.yaml", "name: x\npreset: eggplant-kinect\n"
                                                       "fits: {file: f.csv, map: {x: lw.pca_box/colour}}\n"));
            }).find("fits.map.x"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "o.yaml", "name: x\npreset: eggplant-kinect\n"
                                                       "published: {file: f.csv, per_item: true}\n"));
            }).find("needs published.group"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "p.yaml", "name: x\npreset: eggplant-kinect\n"
                                                       "published: {file: f.csv, metric: r2, group: g, per_item: true}\n"));
            }).find("laa and mape only, not r2"),
            std::string::npos);
  EXPECT_THROW((void)read_experiment(d.path() / "missing.yaml"), Error);
}

// Every reading error names the file, the line and the key (the line of the
// value, or of the mapping that lacks a required key).
TEST(Experiment, ErrorsNameFileLineAndKey) {
  tb::test::TempDir d;
  const auto at = [&](const std::string& name, const std::string& text) {
    const auto file = write(d, name, text);
    return std::make_pair(file.string(), message_of([&] { (void)read_experiment(file); }));
  };
  {
    const auto [file, message] = at("a.yaml", "name: x\npreset: eggplant-kinect\ncount: many\n");
    EXPECT_EQ(message, "experiment: " + file + ":3: count: cannot read 'many' as an integer");
  }
  {
    const auto [file, message] = at("b.yaml", "name: x\npreset: eggplant-kinect\nsweeps:\n  - name: s\n"
                                              "    parameter: noise_mm\n    values: [1]\n    colour: red\n");
    EXPECT_EQ(message, "experiment: " + file + ":7: sweeps.colour: unknown key");
  }
  {
    const auto [file, message] = at("c.yaml", "name: x\npreset: eggplant-kinect\nsweeps:\n  - name: s\n"
                                              "    parameter: wind\n    values: [1]\n");
    EXPECT_EQ(message, "experiment: " + file + ":5: sweeps.s.parameter: 'wind' (known: noise_mm, density_per_mm2, "
                                               "keep_fraction, option, reference_scale)");
  }
  {
    const auto [file, message] = at("d.yaml", "name: x\n\npreset: tomato\n");
    EXPECT_EQ(message.rfind("experiment: " + file + ":3: preset: unknown preset 'tomato'", 0), 0u) << message;
  }
  {
    const auto [file, message] = at("e.yaml", "name: x\npreset: eggplant-kinect\nrows:\n  - file: t.csv\n"
                                              "    methods: {leaf_length: lw.pca_box}\n    unit: furlong\n");
    EXPECT_EQ(message.rfind("experiment: " + file + ":6: rows.unit: unknown unit 'furlong' (known: m, cm, mm", 0), 0u)
        << message;
  }
}

TEST(Experiment, SmallExperimentEndToEnd) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  std::ofstream(tables / "paper.csv") << "method,trait,published_r2,n\npca_box,leaf_length,0.95,3\nnot_ours,leaf_width,0.9,3\n";
  const auto file = write(d, "x.yaml",
                          "name: tiny\npreset: eggplant-kinect\ncount: 3\nseed: 2\nmethods: lw.pca_box\nbootstrap: 50\n"
                          "published: {file: paper.csv, metric: r2, method_prefix: 'lw.'}\n"
                          "sweeps:\n  - {name: noise, parameter: noise_mm, values: [0, 1], sensor: ideal, count: 2}\n");
  const auto ctx = with_tables(tables);
  const auto out = d.path() / "out";
  const std::string md = run_experiment(read_experiment(file), out, ctx);
  EXPECT_NE(md.find("| `lw.pca_box` | leaf_length | 0.95 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `lw.not_ours` | leaf_width | 0.9 | no rows (not run, or no leaf matched) |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("## Sweep: mape against noise_mm"), std::string::npos);
  // No selection key: the report says none is stated.
  EXPECT_NE(md.find("- selection: not stated (every sample the preset draws is scored"), std::string::npos) << md;
  for (const char* f : {"report.md", "run/summary.csv", "data/manifest.csv", "sweeps/noise/sweep.csv",
                        "sweeps/noise/leaf_length.png", "sweeps/noise/runs/noise_mm_1/run/results.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

// Issue 17: the paper's sample selection, as the experiment file states it,
// under the data.
TEST(Experiment, TheSelectionIsPrintedUnderTheData) {
  tb::test::TempDir d;
  const auto file = write(d, "s.yaml",
                          "name: sel\npreset: eggplant-kinect\ncount: 2\nmethods: lw.pca_box\nbootstrap: 20\n"
                          "selection: \"unoccluded leaves only (eggplant-lw 2.1); ours all unoccluded\"\n");
  const auto e = read_experiment(file);
  EXPECT_EQ(e.selection, "unoccluded leaves only (eggplant-lw 2.1); ours all unoccluded");
  const std::string md = run_experiment(e, d.path() / "out", {});
  const auto data = md.find("- data: preset `eggplant-kinect`");
  const auto sel = md.find("- selection: unoccluded leaves only (eggplant-lw 2.1); ours all unoccluded\n");
  ASSERT_NE(data, std::string::npos) << md;
  ASSERT_NE(sel, std::string::npos) << md;
  EXPECT_LT(data, sel);
  EXPECT_EQ(md.find("- selection: not stated"), std::string::npos);
}

// Issue 17: both sides' n beside a paper's figure; the paper's n from its
// `n` column or counted in a per-item table (n_from); a figure of ours on
// fewer than half the paper's n, or under 5, is not printed beside it.
namespace {

// A paper's group average (avg.csv: laa 97.5 for group "leaf") and the six
// per-leaf rows that give its n (items.csv).
void write_group_tables(const fs::path& tables) {
  std::ofstream(tables / "avg.csv") << "method,g,published_mean_laa_pct\nboundary_polygon,leaf,97.5\n";
  std::ofstream(tables / "items.csv") << "method,g,item,published_laa_pct\n";
  for (int i = 1; i <= 6; ++i) std::ofstream(tables / "items.csv", std::ios::app) << "boundary_polygon,leaf," << i << ",97\n";
}

}  // namespace

TEST(Experiment, PaperFiguresShowBothSidesNAndRefuseTooFewItems) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  write_group_tables(tables);
  std::ofstream(tables / "items.csv", std::ios::app) << "boundary_polygon,other,1,90\n";  // another group: not counted
  std::ofstream(tables / "many.csv") << "method,trait,published_r2,n\nboundary_polygon,leaf_length,0.95,12\n";
  const auto file = write(d, "x.yaml",
                          "name: tiny\npreset: eggplant-kinect\ncount: 5\nseed: 2\nmethods: lw.boundary_polygon\nbootstrap: 20\n"
                          "published:\n  - {file: avg.csv, metric: laa, column: published_mean_laa_pct, n_from: items.csv,\n"
                          "     trait: leaf_area, group: '{g}', method_prefix: 'lw.'}\n"
                          "  - {file: many.csv, metric: r2, method_prefix: 'lw.'}\n");
  const std::string md = run_experiment(read_experiment(file), d.path() / "out", with_tables(tables));
  // 6 of the paper's leaves, 5 of ours: comparable, figures printed.
  const auto avg = md.find("| `lw.boundary_polygon` | leaf_area | leaf | 97.5 | ");
  ASSERT_NE(avg, std::string::npos) << md;
  const std::string avg_line = md.substr(avg, md.find('\n', avg) - avg);
  EXPECT_EQ(avg_line.find("not comparable"), std::string::npos) << avg_line;
  EXPECT_NE(avg_line.find("| 6 / 5 |"), std::string::npos) << avg_line;
  // 12 of the paper's, 5 of ours: under half, not printed.
  EXPECT_NE(md.find("| `lw.boundary_polygon` | leaf_length | 0.95 | **not comparable** (scored on 5) | | | | | 12 / 5 |"),
            std::string::npos)
      << md;
}

// The paper's own selection (select_largest): ours again on each group's
// paper-n items with the largest true value, here the 6 largest of 8 leaves.
TEST(Experiment, PaperFiguresAlsoOnThePapersSelection) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  write_group_tables(tables);
  const auto file = write(d, "x.yaml",
                          "name: tiny\npreset: eggplant-kinect\ncount: 8\nseed: 2\nmethods: lw.boundary_polygon\nbootstrap: 20\n"
                          "published:\n  - {file: avg.csv, metric: laa, column: published_mean_laa_pct, n_from: items.csv,\n"
                          "     trait: leaf_area, group: '{g}', method_prefix: 'lw.', select_largest: leaf_area}\n");
  const auto out = d.path() / "out";
  const std::string md = run_experiment(read_experiment(file), out, with_tables(tables));
  const auto all = md.find("| `lw.boundary_polygon` | leaf_area | leaf | 97.5 | ");
  ASSERT_NE(all, std::string::npos) << md;
  EXPECT_NE(md.substr(all, md.find('\n', all) - all).find("| 6 / 8 |"), std::string::npos) << md;
  const auto sel = md.find("## Against the paper (avg.csv, `laa`), on the paper's selection: per group, its n delivered "
                           "items with the largest true leaf_area (leaf 6)");
  ASSERT_NE(sel, std::string::npos) << md;
  const auto row = md.find("| `lw.boundary_polygon` | leaf_area | leaf | 97.5 | ", sel);
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(line.find("| 6 / 6 |"), std::string::npos) << line;
  // Its laa is the mean over the 6 leaves of largest true area, from results.csv.
  const CsvTable results = read_csv(out / "run/results.csv");
  const auto col = [&](const char* name) { return static_cast<std::size_t>(results.column(name)); };
  std::vector<std::pair<double, double>> leaves;  // truth, estimate
  for (const auto& r : results.rows)
    if (r[col("trait")] == "leaf_area") leaves.emplace_back(std::stod(r[col("truth")]), std::stod(r[col("estimate")]));
  ASSERT_EQ(leaves.size(), 8u);
  std::sort(leaves.rbegin(), leaves.rend());
  double laa = 0.0;
  for (std::size_t i = 0; i < 6; ++i) laa += 100.0 * (1.0 - std::abs(leaves[i].second - leaves[i].first) / leaves[i].first);
  EXPECT_NE(line.find(fmt::format("| 97.5 | {:.4g} [", laa / 6.0)), std::string::npos) << line << " " << laa / 6.0;
}

// Per-item tables (corn-tof Tables 1-2): the paper's rows as printed, a
// missing error computed from truth and estimate, per-method columns, ours
// beside them in the paper's unit with the error recomputed from our
// results, and the means at the foot.
TEST(Experiment, RowTablesSetThePapersRowsBesideOurs) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  std::ofstream(tables / "t1.csv") << "plant,trait,unit,truth,estimate,published_error_pct\n"
                                       "1,leaf_length,cm,10.0,11.0,10.00\n2,leaf_length,cm,20.0,19.0,\n"
                                       "3,leaf_length,cm,30.0,30.0,0.00\n"
                                       "1,leaf_size,cm,1,1,0\n";
  std::ofstream(tables / "t2.csv") << "plant,leaf,unit,truth,a,a_err,b\n1,1,cm,10.0,12.0,20.00,9.0\n";
  std::ofstream(tables / "t3.csv") << "species,leaf,unit,estimate,truth,published_difference\n"
                                       "eggplant,1,mm,105,100,\nmaranta_arundinacea,1,mm,1,2,1\n";
  const auto file = write(d, "r.yaml",
                          "name: rows\npreset: eggplant-kinect\ncount: 2\nseed: 2\nmethods: 'lw.pca_box,lw.chord'\n"
                          "bootstrap: 20\nrows:\n"
                          "  - {file: t1.csv, title: T1, item: [plant], unit_column: unit, error: published_error_pct,\n"
                          "     methods: {leaf_length: lw.pca_box}}\n"
                          "  - {file: t2.csv, title: T2, item: [plant, leaf], trait: leaf_length, unit: cm,\n"
                          "     columns: {lw.pca_box: [a, a_err], lw.chord: [b]}}\n"
                          "  - {file: t3.csv, title: T3, item: [leaf], unit_column: unit, error: published_difference, trait: leaf_length,\n"
                          "     error_kind: absolute, methods: {leaf_length: lw.pca_box}}\n");
  const auto ctx = with_tables(tables);
  const auto out = d.path() / "out";
  const std::string md = run_experiment(read_experiment(file), out, ctx);
  EXPECT_NE(md.find("## T1 (t1.csv): the paper's rows beside ours"), std::string::npos) << md;
  EXPECT_NE(md.find("### `lw.pca_box` leaf_length (cm)"), std::string::npos) << md;
  EXPECT_EQ(md.find("leaf_size"), std::string::npos) << md;  // a trait without a method is not shown
  // Our first row: the first lw.pca_box leaf_length result, in cm.
  const CsvTable results = read_csv(out / "run/results.csv");
  std::vector<std::string> first;
  for (const auto& r : results.rows)
    if (r[1] == "lw.pca_box" && r[2] == "leaf_length") {
      first = r;
      break;
    }
  ASSERT_FALSE(first.empty());
  const double t = std::stod(first[3]), v = std::stod(first[4]);
  const std::string ours = fmt::format("| {} | {:.4g} | {:.4g} | {:.2f} |", first[0], t * 100, v * 100,
                                       100 * std::abs(v - t) / t);
  EXPECT_NE(md.find("| 1 | 10.0 | 11.0 | 10.00 " + ours), std::string::npos) << ours << "\n" << md;
  EXPECT_NE(md.find("| 2 | 20.0 | 19.0 | 5.00 |"), std::string::npos) << md;  // computed: |19 - 20| / 20
  EXPECT_NE(md.find("| 3 | 30.0 | 30.0 | 0.00 | | | | |\n"), std::string::npos) << md;  // more paper rows than ours
  EXPECT_NE(md.find("| **mean** | | | **5.00** | **2 rows** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 / 1 | 10.0 | 12.0 | 20.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("### `lw.chord` leaf_length (cm)"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 / 1 | 10.0 | 9.0 | 10.00 |"), std::string::npos) << md;
  // Absolute differences in the table's unit; other species' rows dropped.
  const auto t3 = md.find("## T3");
  ASSERT_NE(t3, std::string::npos) << md;
  const std::string ours_mm = fmt::format("| {} | {:.4g} | {:.4g} | {:.2f} |", first[0], t * 1000, v * 1000,
                                          1000 * std::abs(v - t));
  EXPECT_NE(md.find("| 1 | 100 | 105 | 5.00 " + ours_mm, t3), std::string::npos) << ours_mm << "\n" << md.substr(t3);
  EXPECT_NE(md.find("difference mm", t3), std::string::npos);
  EXPECT_EQ(md.find("| 1 | 2 | 1 |", t3), std::string::npos);
  // Errors name the file and the column.
  std::ofstream(tables / "bad.csv") << "plant,trait,unit,truth\n1,leaf_length,cm,1\n";
  const auto bad = write(d, "b.yaml",
                         "name: b\npreset: eggplant-kinect\ncount: 2\nmethods: lw.pca_box\nrows:\n"
                         "  - {file: bad.csv, item: [plant], unit_column: unit, methods: {leaf_length: lw.pca_box}}\n");
  EXPECT_EQ(message_of([&] { (void)run_experiment(read_experiment(bad), d.path() / "b", ctx); }),
            "experiment b: bad.csv has no column 'estimate'");
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "c.yaml", "name: c\npreset: eggplant-kinect\nrows:\n"
                                                       "  - {file: t1.csv, methods: {leaf_length: lw.pca_box}}\n"));
            }).find("rows.unit"),
            std::string::npos);
}

// Issue 17: with the paper's protocol a per-item table scores each of our
// rows against the reference truth too (the value of reference_truth.csv),
// two columns beside the exact-truth error, and both means at the foot.
TEST(Experiment, RowTablesAlsoScoreOursAgainstTheReferenceTruth) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  std::ofstream(tables / "t1.csv") << "plant,trait,unit,truth,estimate,published_error_pct\n"
                                       "1,leaf_length,cm,10.0,11.0,10.00\n";
  const auto file = write(d, "r.yaml",
                          "name: rows\npreset: eggplant-kinect\ncount: 3\nseed: 2\nmethods: lw.pca_box\nbootstrap: 0\n"
                          "reference_truth:\n  leaf_length: {instrument: tape, unit: mm, resolution: 5, sd: 4, source: ours}\n"
                          "rows:\n  - {file: t1.csv, title: T1, item: [plant], unit_column: unit, error: published_error_pct,\n"
                          "     methods: {leaf_length: lw.pca_box}}\n");
  const auto out = d.path() / "out";
  const std::string md = run_experiment(read_experiment(file), out, with_tables(tables));
  EXPECT_NE(md.find("| ours: sample | truth | estimate | error % vs exact | reference | error % vs reference |"),
            std::string::npos)
      << md;
  const CsvTable results = read_csv(out / "run/results.csv");
  const CsvTable reference = read_csv(out / "reference_truth.csv");
  std::map<std::string, double> ref_of;
  for (const auto& r : reference.rows) ref_of[r[0]] = std::stod(r[3]);
  const auto col = [&](const char* name) { return static_cast<std::size_t>(results.column(name)); };
  std::vector<std::vector<std::string>> ours;
  for (const auto& r : results.rows)
    if (r[col("trait")] == "leaf_length" && r[col("status")] == "ok") ours.push_back(r);
  std::sort(ours.begin(), ours.end(), [&](const auto& a, const auto& b) { return a[col("sample_id")] < b[col("sample_id")]; });
  ASSERT_EQ(ours.size(), 3u);
  double exact_sum = 0.0, ref_sum = 0.0;
  bool moved = false;
  for (std::size_t k = 0; k < ours.size(); ++k) {
    const auto& r = ours[k];
    const double t = std::stod(r[col("truth")]), v = std::stod(r[col("estimate")]);
    const double ref = ref_of.at(r[col("sample_id")]);
    moved = moved || std::abs(ref - t) > 1e-9;
    exact_sum += 100 * std::abs(v - t) / t;
    ref_sum += 100 * std::abs(v - ref) / ref;
    const std::string line = fmt::format("| {} | {:.4g} | {:.4g} | {:.2f} | {:.4g} | {:.2f} |", r[col("sample_id")], t * 100,
                                         v * 100, 100 * std::abs(v - t) / t, ref * 100, 100 * std::abs(v - ref) / ref);
    EXPECT_NE(md.find((k == 0 ? "| 1 | 10.0 | 11.0 | 10.00 " : "| | | | ") + line), std::string::npos) << line << "\n" << md;
  }
  EXPECT_TRUE(moved) << "the 5 mm graduation and 4 mm sd moved no reference";
  EXPECT_NE(md.find(fmt::format("| **mean** | | | **10.00** | **3 rows** | | | **{:.2f}** | | **{:.2f}** |", exact_sum / 3,
                                ref_sum / 3)),
            std::string::npos)
      << md;
}

// Option sweeps run one method at each value on the main data; published
// figures per group; per-sample values; fitted models in the paper's units.
TEST(Experiment, OptionSweepGroupsAndFits) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  std::ofstream(tables / "groups.csv") << "method,g,published_mean_laa_pct\nboundary_polygon,leaf,97.5\n";
  std::ofstream(tables / "fits.csv")
      << "relation,x,y,model,published_formula,published_r2,published_rmse,rmse_unit,n\n"
         "ref,measured_area,reference_area,linear,y = x,0.99,1.0,cm2,9\n"
         "ref,measured_mass,reference_mass,power,y = x^2,0.9,1.0,g,9\n"
         "ref,measured_area,reference_area,power_offset,y = 44.17x^0.4321 - 2688,0.95,72.43,cm2,9\n";
  const auto file = write(d, "x.yaml",
                          "name: tiny\npreset: eggplant-kinect\ncount: 4\nseed: 3\nmethods: 'lw.boundary_polygon,lw.cross_section'\n"
                          "bootstrap: 20\nsettings: {lw.boundary_polygon: {strip_width: 0.003}, lw.cross_section: {bin_width: 0}}\n"
                          "published:\n  - {file: groups.csv, metric: laa, column: published_mean_laa_pct,\n"
                          "     trait: leaf_area, group: '{g}', per_item: true, method_prefix: 'lw.'}\n"
                          "fits: {file: fits.csv, relation: ref, map: {measured_area: lw.boundary_polygon/leaf_area}}\n"
                          "sweeps:\n  - {name: strips, parameter: option, method: lw.boundary_polygon, option: strip_width,\n"
                          "     values: [0.001, 0.02], metric: mape}\n"
                          "  - {name: strips_fine, parameter: option, method: lw.boundary_polygon, option: min_strip_spacings,\n"
                          "     values: [0, 2], settings: {lw.boundary_polygon: {strip_width: 0.001}}}\n");
  const auto ctx = with_tables(tables);
  const auto out = d.path() / "out";
  const std::string md = run_experiment(read_experiment(file), out, ctx);
  EXPECT_NE(md.find("- setting: `lw.boundary_polygon` strip_width = 0.003"), std::string::npos) << md;
  EXPECT_NE(md.find("| `lw.boundary_polygon` | leaf_area | leaf | 97.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("### leaf: laa per sample (%)"), std::string::npos) << md;
  EXPECT_NE(md.find("| eggplant-kinect_0004 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| measured_area | reference_area | linear | y = x | 0.99 | 1.0 cm2 | `lw.boundary_polygon` | y = "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| measured_mass | reference_mass | power | y = x^2 | 0.9 | 1.0 g | not mapped |"), std::string::npos)
      << md;
  // The published formula at our x (issue 17): y = x gives an RMSE; lettuce-kinect Table 3's printed total-area
  // formula is negative for leaves of a few hundred cm2 and is flagged.
  EXPECT_NE(md.find("| 9 / 4 | RMSE "), std::string::npos) << md;
  EXPECT_NE(md.find("| **flagged**: gives y <= 0 for 4 of our 4 x"), std::string::npos) << md;
  EXPECT_NE(md.find("## Sweep: mape against option `strip_width` of `lw.boundary_polygon`"), std::string::npos) << md;
  // The sweep ran the method at both values, and the values matter.
  const CsvTable sweep = read_csv(out / "sweeps/strips/sweep.csv");
  ASSERT_EQ(sweep.header.front(), "strip_width");
  std::map<std::string, std::vector<std::string>> by_trait;
  for (const auto& r : sweep.rows) by_trait[r[2]].push_back(r[4]);
  ASSERT_EQ(by_trait["leaf_area"].size(), 2u);
  EXPECT_NE(by_trait["leaf_area"][0], by_trait["leaf_area"][1]);
  EXPECT_TRUE(fs::exists(out / "sweeps/strips/leaf_area.png"));
  // The signed error beside the MAPE (issue 17): a column of sweep.csv, a table and a plot.
  EXPECT_EQ(sweep.header.back(), "mpe");
  EXPECT_TRUE(fs::exists(out / "sweeps/strips/leaf_area_signed.png"));
  EXPECT_NE(md.find("Signed error beside it: `mpe`"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(out / "sweeps/strips/runs"));  // no new data for an option sweep
  EXPECT_NE(md.find("as in the main run, `lw.boundary_polygon` strip_width = 0.001"), std::string::npos) << md;
}

// A pipeline experiment from raw views (write_views) with the rig's poses
// perturbed: the report states the perturbation and shows the registration
// residual against the true poses, which for reg.turntable alone is the
// perturbation itself (exactly 0.5 deg and 2 mm per view).
TEST(Experiment, RawViewExperimentReportsTheRegistrationResidual) {
  tb::test::TempDir d;
  const auto file = write(d, "v.yaml",
                          "name: views\npreset: lettuce-kinect\ncount: 1\nseed: 1\npipeline: lettuce-kinect\nbootstrap: 20\n"
                          "write_views: true\npose_rotation_error_deg: 0.5\npose_translation_error: 0.002\n"
                          "sweeps:\n  - {name: crop, parameter: option, method: reg.turntable, option: crop_radius, "
                          "values: [0]}\n");
  const std::string md = run_experiment(read_experiment(file), d.path() / "out", {});
  EXPECT_NE(md.find("- raw views synthesised; the rig's reported view poses err by 0.5 ° and 2 mm per view"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Registration residual against the true poses"), std::string::npos) << md;
  EXPECT_NE(md.find("| lettuce-kinect_0001 | 1 reg.turntable | 18 | 0.500 | 0.500 | 2.00 | 2.00 |"), std::string::npos)
      << md;
  // A sweep of the pipeline shows the registration's point RMS per value:
  // the same as the main run's (crop_radius 0 is the default).
  const auto row = md.find("| lettuce-kinect_0001 | 1 reg.turntable | 18 |");
  ASSERT_NE(row, std::string::npos);
  const auto line = md.substr(row, md.find('\n', row) - row);
  // Its cells: plant, step, views, rotation RMS / max, translation RMS / max,
  // point RMS, the plant points' RMS.
  std::vector<std::string> cells;
  for (std::size_t b = 1, e; (e = line.find(" |", b)) != std::string::npos; b = e + 2) cells.push_back(line.substr(b + 1, e - b - 1));
  ASSERT_EQ(cells.size(), 9u) << line;
  const std::string main_rms = cells[7];
  // The lettuce scene labels the plant's points: their own RMS is there too.
  EXPECT_NE(cells[8], "–") << line;
  EXPECT_NE(md.find("registration point RMS mm"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0 | 0/0 | 0 | 0 | " + main_rms.substr(0, main_rms.find(' '))), std::string::npos)
      << main_rms << "\n" << md;
}

// A pipeline experiment: stage settings, a published table without a method
// column (trait -> method), a dimensional metric in the table's unit, and an
// option sweep of one of the pipeline's stages.
TEST(Experiment, PipelineExperimentWithStageSweep) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  std::ofstream(tables / "t.csv") << "trait,published_mape_pct,published_mae,mae_unit\nleaf_length,5.0,0.4,cm\n"
                                      "leaf_size,9.0,1.0,cm\n";
  const auto file = write(d, "p.yaml",
                          "name: tinypipe\npreset: eggplant-kinect\ncount: 3\nseed: 2\npipeline: eggplant-lw\nbootstrap: 20\n"
                          "settings: {filter.radius_outlier: {radius: 0.012}}\n"
                          "published:\n  - {file: t.csv, metric: mape, column: published_mape_pct, methods: {leaf_length: lw.chord}}\n"
                          "  - {file: t.csv, metric: mae, column: published_mae, unit_column: mae_unit,\n"
                          "     methods: {leaf_length: lw.chord}}\n"
                          "sweeps:\n  - {name: mls, parameter: option, method: smooth.mls, option: radius, values: [0.006, 0.012]}\n");
  const ExperimentSpec spec = read_experiment(file);
  EXPECT_EQ(spec.pipeline, "eggplant-lw");
  const auto out = d.path() / "out";
  const std::string md = run_experiment(spec, out, with_tables(tables));
  EXPECT_NE(md.find("- pipeline: `eggplant-lw`"), std::string::npos) << md;
  EXPECT_NE(md.find("- setting: `filter.radius_outlier` radius = 0.012"), std::string::npos) << md;
  EXPECT_NE(md.find("| `lw.chord` | leaf_length | 5.0 |"), std::string::npos) << md;
  // MAE shown in cm; 3 leaves are too few to set beside a paper's figure (issue 17: under 5).
  EXPECT_NE(md.find("| `lw.chord` | leaf_length | 0.4 cm | **not comparable** (scored on 3) |"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("leaf_size"), std::string::npos) << md;  // a trait without a method is not shown
  EXPECT_NE(md.find("## Sweep: mape against option `radius` of `smooth.mls`"), std::string::npos) << md;
  EXPECT_EQ(md.find("## Segmentation per plant"), std::string::npos);  // a leaf pipeline segments nothing
  EXPECT_EQ(md.find("## Registration residual"), std::string::npos);   // nor registers views
  for (const char* f : {"run/stages.csv", "run/segmentation.csv", "sweeps/mls/sweep.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // Settings and sweeps must name a stage or method of the pipeline.
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "q.yaml",
                                          "name: q\npreset: eggplant-kinect\npipeline: eggplant-lw\nsweeps:\n"
                                          "  - {name: s, parameter: option, method: seg.pot_cone, option: shrink, values: [0.5]}\n"));
            }).find("neither a stage nor a method of pipeline eggplant-lw"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_experiment(write(d, "r.yaml", "name: r\npreset: eggplant-kinect\npipeline: eggplant-lw\nmethods: 'lw.*'\n"));
            }).find("a pipeline names its own methods"),
            std::string::npos);
}

// Issue 17, point 3: with the paper's protocol (reference_truth) the published
// table scores ours against the reference truth (the values of
// reference_truth.csv) and shows the exact-truth figure beside; the
// reference_scale sweep scores the same estimates, and at 0 it is the exact
// figure.
TEST(Experiment, PaperFiguresAgainstTheReferenceTruth) {
  tb::test::TempDir d;
  const auto tables = d.folder("tables");
  std::ofstream(tables / "paper.csv") << "method,trait,published_mape_pct,n\npca_box,leaf_length,5.0,6\n";
  const auto file = write(d, "x.yaml",
                          "name: tiny\npreset: eggplant-kinect\ncount: 6\nseed: 2\nmethods: lw.pca_box\nbootstrap: 20\n"
                          "published: {file: paper.csv, metric: mape, column: published_mape_pct, method_prefix: 'lw.'}\n"
                          "reference_truth:\n  leaf_length: {instrument: tape, unit: mm, resolution: 5, sd: 4, source: 'mean |e| ours'}\n"
                          "sweeps:\n  - {name: ref, parameter: reference_scale, values: [0, 1, 3], metric: mape}\n");
  const auto out = d.path() / "out";
  const std::string md = run_experiment(read_experiment(file), out, with_tables(tables));
  // Our MAPE against either truth, from results.csv and reference_truth.csv.
  const CsvTable results = read_csv(out / "run/results.csv");
  const CsvTable reference = read_csv(out / "reference_truth.csv");
  ASSERT_EQ(reference.header, (std::vector<std::string>{"sample", "trait", "exact", "reference", "instrument"}));
  std::map<std::string, std::pair<double, double>> truth;  // sample -> exact, reference
  for (const auto& r : reference.rows) {
    EXPECT_EQ(r[1], "leaf_length");
    EXPECT_EQ(r[4], "tape");
    const double ref = std::stod(r[3]);
    EXPECT_NEAR(ref * 200.0, std::round(ref * 200.0), 1e-9) << "a multiple of the 5 mm graduation: " << ref;
    truth[r[0]] = {std::stod(r[2]), ref};
  }
  ASSERT_EQ(truth.size(), 6u);
  const auto col = [&](const char* name) { return static_cast<std::size_t>(results.column(name)); };
  double exact_sum = 0.0, ref_sum = 0.0;
  std::size_t n = 0;
  for (const auto& r : results.rows) {
    if (r[col("trait")] != "leaf_length" || r[col("status")] != "ok") continue;
    const auto& [t, ref] = truth.at(r[col("sample_id")]);
    EXPECT_DOUBLE_EQ(std::stod(r[col("truth")]), t);
    const double e = std::stod(r[col("estimate")]);
    exact_sum += 100.0 * std::abs(e - t) / t;
    ref_sum += 100.0 * std::abs(e - ref) / ref;
    ++n;
  }
  ASSERT_EQ(n, 6u);
  const double exact_mape = exact_sum / 6.0, ref_mape = ref_sum / 6.0;
  EXPECT_GT(std::abs(ref_mape - exact_mape), 1e-3) << "the reference moved nothing";
  EXPECT_NE(md.find("## Reference truth (the papers' instruments)"), std::string::npos) << md;
  EXPECT_NE(md.find("| leaf_length | tape | 5 mm | 4 mm |"), std::string::npos) << md;
  EXPECT_NE(md.find("| mean \\|e\\| ours | 6 |"), std::string::npos) << "a '|' of the source escaped: " << md;
  EXPECT_NE(md.find("against the reference truth (the exact truth beside)"), std::string::npos) << md;
  EXPECT_NE(md.find("| published mape | ours mape vs reference [95 % CI] | ours mape vs exact |"), std::string::npos) << md;
  const auto row = md.find("| `lw.pca_box` | leaf_length | 5.0 | ");
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(line.find(fmt::format("| 5.0 | {:.4g} [", ref_mape)), std::string::npos) << line << " " << ref_mape;
  EXPECT_NE(line.find(fmt::format("] | {:.4g} |", exact_mape)), std::string::npos) << line << " " << exact_mape;
  // The sweep: the same estimates, 0 is the exact truth, 1 the protocol; only the protocol's traits.
  const CsvTable sweep = read_csv(out / "sweeps/ref/sweep.csv");
  std::map<std::string, double> at;
  for (const auto& r : sweep.rows) {
    EXPECT_EQ(r[2], "leaf_length");
    at[r[0]] = std::stod(r[4]);
  }
  ASSERT_EQ(at.size(), 3u);
  EXPECT_NEAR(at.at("0"), exact_mape, 1e-9 * exact_mape);
  EXPECT_NEAR(at.at("1"), ref_mape, 1e-9 * ref_mape);
  EXPECT_NE(md.find("## Sweep: mape against the reference error (reference_scale)"), std::string::npos) << md;
  // No sweep run folder: nothing ran again.
  EXPECT_FALSE(fs::exists(out / "sweeps/ref/runs"));
}

TEST(Experiment, ReferenceTruthIsReadStrictly) {
  tb::test::TempDir d;
  const auto error = [&](const std::string& name, const std::string& text) {
    return message_of([&] { (void)read_experiment(write(d, name, "name: x\npreset: eggplant-kinect\n" + text)); });
  };
  EXPECT_NE(error("a.yaml", "sweeps:\n  - {name: s, parameter: reference_scale, values: [0, 1]}\n")
                .find("reference_scale needs the experiment's reference_truth"),
            std::string::npos);
  EXPECT_NE(error("b.yaml", "reference_truth:\n  leaf_length: {instrument: tape, unit: cm2, sd: 1, source: s}\n")
                .find("unit 'cm2' is not a unit of leaf_length"),
            std::string::npos);
  EXPECT_NE(error("c.yaml", "reference_truth:\n  leaf_length: {instrument: tape, sd: 0.001}\n").find("source: required"),
            std::string::npos);
  EXPECT_NE(error("d.yaml", "reference_truth:\n  leaf_girth: {instrument: tape, sd: 0.001, source: s}\n")
                .find("unknown trait 'leaf_girth'"),
            std::string::npos);
  EXPECT_NE(error("e.yaml", "reference_truth:\n  leaf_length: {instrument: tape, sd: -1, source: s}\n").find("sd: -1"),
            std::string::npos);
  const ExperimentSpec e = read_experiment(
      write(d, "f.yaml", "name: x\npreset: eggplant-kinect\nreference_truth:\n  leaf_length: {instrument: tape, unit: mm, "
                         "resolution: 1, sd: 0.5, relative_sd: 0.01, source: s}\n  leaf_inclination: {instrument: "
                         "inclinometer, resolution: 0.1, sd: 3, source: s}\n"));
  ASSERT_EQ(e.reference_truth.size(), 2u);
  EXPECT_DOUBLE_EQ(e.reference_truth.at(Trait::LeafLength).resolution, 0.001);
  EXPECT_DOUBLE_EQ(e.reference_truth.at(Trait::LeafLength).sd, 0.0005);
  EXPECT_DOUBLE_EQ(e.reference_truth.at(Trait::LeafLength).relative_sd, 0.01);
  EXPECT_DOUBLE_EQ(e.reference_truth.at(Trait::LeafInclination).sd, 3.0);  // degrees
}

// Every committed experiment file is read, and each reference_truth model
// (issue 17, point 3) names its instrument and source and has some error.
TEST(Experiment, CommittedExperimentFilesReadAndTheirProtocolsHaveSources) {
  const fs::path dir = fs::path(tb::test::source_dir()) / "results/experiments";
  std::size_t files = 0, protocols = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const ExperimentSpec e = read_experiment(entry.path());
    protocols += !e.reference_truth.empty();
    for (const auto& [trait, m] : e.reference_truth) {
      EXPECT_FALSE(m.instrument.empty()) << entry.path() << " " << trait_id(trait);
      EXPECT_FALSE(m.source.empty()) << entry.path() << " " << trait_id(trait);
      EXPECT_GT(m.resolution + m.sd + m.relative_sd, 0.0) << entry.path() << " " << trait_id(trait);
    }
  }
  EXPECT_GE(files, 11u);
  EXPECT_EQ(protocols, files) << "every paper's experiment sets its reference protocol";
}
