// The malformed-input suite (issue 10, point 3), through the sixdof
// executable: for each input kind the damage a user meets gives one clear
// message naming the file and the problem, a non-zero exit, and keeps what
// was already computed. docs/reliability.md lists every class and what it
// gives; classes already covered elsewhere (tests/cli, tests/batch,
// tests/daveml, tests/reference) are referenced there, not repeated here.
#include <hdf5.h>

#include "batch/batch_store.hpp"
#include "tests/reliability/reliability_support.hpp"

using namespace sixdof;
using namespace sixdof::reliability;

namespace {

const std::string kDataOpt = "--data " + kData.string();

// A small finished batch store (case 1, one variant): 0.4 s of sim time.
fs::path small_store(const fs::path& dir) {
  write_text(dir / "s.toml", "cases = [\"atmos-01\"]\n[grid]\nstep_s = [0.01]\n");
  const Outcome o = run_cli("sweep " + (dir / "s.toml").string() + " -q -o " + (dir / "s.h5").string() + " " + kDataOpt);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  return dir / "s.h5";
}

// Replaces (or with value empty, deletes) a root attribute of an HDF5 file.
void set_root_attribute(const fs::path& file, const char* name, const std::string& value) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Adelete(f, name);
  if (!value.empty()) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    const hid_t sp = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
    const char* c = value.c_str();
    H5Awrite(a, t, &c);
    H5Aclose(a);
    H5Sclose(sp);
    H5Tclose(t);
  }
  H5Fclose(f);
}

void truncate_to_half(const fs::path& file) { fs::resize_file(file, fs::file_size(file) / 2); }

}  // namespace

// --- DAVE-ML model files (daveml-check, and through a case that uses them) ---

TEST(ReliabilityDaveml, DamagedModelFilesAreOneClearError) {
  const fs::path d = scratch("daveml");
  const std::string good = read_text(kFixtures / "reliability" / "fault_table_aero.dml");
  struct Damage {
    const char* name;
    std::string text;
    std::string needle;
  };
  const Damage damages[] = {
      {"truncated", good.substr(0, good.size() / 2), "not a well-formed XML document"},
      {"nan_value", replaced(good, "initialValue=\"0.1963495\"", "initialValue=\"nan\""), "initialValue 'nan'"},
      {"inf_breakpoint", replaced(good, "<bpVals>1.25, 2.0</bpVals>", "<bpVals>1.25, inf</bpVals>"), "'inf', not a number"},
      {"missing_data_point", replaced(good, "<dataTable>0.1, 0.1</dataTable>", "<dataTable>0.1</dataTable>"),
       "dataTable has 1"},
      {"duplicate_id", replaced(good, "varID=\"CL\"", "varID=\"CY\""), "duplicate varID 'CY'"},
      {"empty", "", "not a well-formed XML document"},
  };
  for (const Damage& dmg : damages) {
    SCOPED_TRACE(dmg.name);
    const fs::path f = d / (std::string(dmg.name) + ".dml");
    write_text(f, dmg.text);
    expect_one_clear_error(run_cli("daveml-check " + f.string()), 2, {f.string(), dmg.needle});
  }
  fs::remove_all(d);
}

TEST(ReliabilityDaveml, WrongUnitsOrMissingOutputFailTheCaseNamingFileAndVariable) {
  // A model whose reference area is in an unknown unit, and one without the
  // drag coefficient: the case fails (exit 1) with the reason as its status,
  // the other case of the same run is written.
  const fs::path root = scratch("daveml_units");
  const fs::path data = data_dir_with_fixtures(root);
  const std::string good = read_text(kFixtures / "reliability" / "fault_table_aero.dml");
  const fs::path models = root / "models_extra";
  write_text(models / "furlong_aero.dml", replaced(good, "units=\"ft2\"", "units=\"furlong2\""));
  write_text(models / "no_cd_aero.dml",
             replaced(good, "<variableDef name=\"totalCoefficientOfDrag\" varID=\"CD\" units=\"nd\"><isOutput/></variableDef>",
                      "<variableDef name=\"otherCoefficient\" varID=\"CD\" units=\"nd\"><isOutput/></variableDef>"));
  fs::create_symlink(models, data / "models" / "extra");
  const fs::path catalog = root / "cases";
  derived_case(catalog, "atmos-01", "atmos-01");
  derived_case(catalog, "atmos-09", "units-bad", "extra/furlong_aero.dml");
  derived_case(catalog, "atmos-09", "missing-cd", "extra/no_cd_aero.dml");
  const fs::path out = root / "out";
  const Outcome o = run_cli("run atmos-01 units-bad missing-cd -q -o " + out.string() + " --data " + data.string() +
                            " --cases " + catalog.string());
  EXPECT_EQ(o.exit_code, 1) << o.output;
  EXPECT_NE(o.output.find("case units-bad failed: "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("furlong_aero.dml"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("furlong_aero.dml: variable SWING: unknown units string 'furlong2'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("case missing-cd failed: "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("no_cd_aero.dml: no variable with varID or name 'totalCoefficientOfDrag'"), std::string::npos)
      << o.output;
  EXPECT_TRUE(fs::exists(out / "atmos-01.csv"));
  EXPECT_TRUE(fs::exists(out / "units-bad.h5")) << "the failure is stored with the case";
  fs::remove_all(root);
}

// --- NESC CSVs (compare --results, and the reference data of check) ---

TEST(ReliabilityNescCsv, DamagedResultFilesAreReportedAndTheOthersCompared) {
  const fs::path root = scratch("csv");
  const fs::path good_dir = root / "good";
  ASSERT_EQ(run_cli("run atmos-01 -q -o " + good_dir.string() + " " + kDataOpt).exit_code, 0);
  const std::string good = read_text(good_dir / "atmos-01.csv");
  const std::string header = good.substr(0, good.find('\n') + 1);
  const std::string row1 = good.substr(header.size(), good.find('\n', header.size()) + 1 - header.size());
  struct Damage {
    const char* name;
    std::string text;
    std::string needle;
  };
  std::string nan_cell = good, inf_cell = good;
  nan_cell.replace(nan_cell.find(',', header.size()) + 1, 1, "nan,");
  inf_cell.replace(inf_cell.find(',', header.size()) + 1, 1, "inf,");
  const Damage damages[] = {
      {"truncated", good.substr(0, good.size() / 2), ":151: ragged row"},
      {"nan", nan_cell, ":2: non-finite value"},
      {"inf", inf_cell, ":2: non-finite value"},
      {"missing_time", replaced(good, "time,", "tim,"), "missing 'time' column"},
      {"duplicate_row", header + row1 + row1, ":3: time"},
      {"empty", "", ":"},
  };
  for (const Damage& dmg : damages) {
    SCOPED_TRACE(dmg.name);
    const fs::path results = root / dmg.name;
    fs::create_directories(results);
    fs::copy_file(good_dir / "atmos-01.csv", results / "atmos-01.csv");
    write_text(results / "atmos-02.csv", dmg.text);
    const Outcome o = run_cli("compare atmos-01 atmos-02 --results " + results.string() + " -o " +
                              (results / "report").string() + " " + kDataOpt);
    expect_one_clear_error(o, 2, {(results / "atmos-02.csv").string(), dmg.needle});
    // atmos-01 is still compared and the summary written.
    const std::string summary = read_text(results / "report" / "summary.csv");
    EXPECT_NE(summary.find("atmos-01"), std::string::npos) << summary;
  }
  fs::remove_all(root);
}

TEST(ReliabilityNescCsv, DamagedReferenceFileKeepsEverythingCheckComputed) {
  // The data directory's SIM 1 file of case 1 is truncated: check reports it
  // (exit 2), and still writes the case's results and the summary.
  const fs::path root = scratch("reference");
  const fs::path data = root / "data";
  fs::create_directories(data / "atmospheric");
  fs::create_symlink(kData / "models", data / "models");
  const std::string folder = "case_01_DroppedSphere";  // reference/cases/atmos-01.toml
  ASSERT_NE(read_text(kCases / "atmos-01.toml").find(folder), std::string::npos);
  fs::create_directories(data / "atmospheric" / folder);
  fs::path damaged;
  for (const auto& e : fs::directory_iterator(kData / "atmospheric" / folder)) {
    const fs::path to = data / "atmospheric" / folder / e.path().filename();
    if (damaged.empty() && e.path().filename().string().find("sim_01") != std::string::npos) {
      damaged = to;
      const std::string text = read_text(e.path());
      write_text(to, text.substr(0, text.size() / 2));
    } else {
      fs::create_symlink(e.path(), to);
    }
  }
  ASSERT_FALSE(damaged.empty());
  const fs::path catalog = root / "cases";
  fs::create_directories(catalog);
  fs::copy_file(kCases / "atmos-01.toml", catalog / "atmos-01.toml");
  const fs::path out = root / "out";
  const Outcome o = run_cli("check --all -q -o " + out.string() + " --data " + data.string() + " --cases " + catalog.string());
  expect_one_clear_error(o, 2, {damaged.string(), "ragged row"});
  EXPECT_TRUE(fs::exists(out / "atmos-01.csv"));
  EXPECT_TRUE(fs::exists(out / "check.h5"));
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
  fs::remove_all(root);
}

// --- Scenario (case) TOML files ---

TEST(ReliabilityScenario, DamagedCaseFilesAreOneClearError) {
  const fs::path root = scratch("scenario");
  const std::string good = read_text(kCases / "atmos-09.toml");
  struct Damage {
    const char* name;
    std::string text;
    std::string needle;
  };
  const Damage damages[] = {
      {"truncated", good.substr(0, good.find("[vehicle]")), "missing table [vehicle]"},
      {"nan", replaced(good, "altitude_msl_ft = 0.0", "altitude_msl_ft = nan"), "'initial.altitude_msl_ft' must be a finite number"},
      {"inf", replaced(good, "velocity_ned_ft_s = [0.0, 1000.0, -1000.0]", "velocity_ned_ft_s = [0.0, inf, -1000.0]"),
       "element 1 must be a finite number"},
      {"missing_key", replaced(good, "latitude_deg = 0.0\n", ""), "missing key 'initial.latitude_deg'"},
      {"duplicate_key", replaced(good, "latitude_deg = 0.0\n", "latitude_deg = 0.0\nlatitude_deg = 1.0\n"), "not valid TOML"},
      {"wrong_unit_key", replaced(good, "altitude_msl_ft", "altitude_msl_m"), "unknown key 'altitude_msl_m' in [initial]"},
      {"wrong_type", replaced(good, "duration_s = 30.0", "duration_s = \"30 s\""), "'duration_s' must be a number"},
  };
  for (const Damage& dmg : damages) {
    SCOPED_TRACE(dmg.name);
    const fs::path catalog = root / dmg.name;
    write_text(catalog / "atmos-09.toml", dmg.text);
    expect_one_clear_error(run_cli("cases -q --cases " + catalog.string()), 2,
                           {(catalog / "atmos-09.toml").string() + ":", dmg.needle});
  }
  fs::remove_all(root);
}

// --- Variant specs (sweep / mc) ---

TEST(ReliabilitySpec, DamagedSpecsAreOneClearError) {
  const fs::path d = scratch("spec");
  const std::string good = read_text(fs::path(SIXDOF_TEST_CASES_DIR).parent_path().parent_path() / "sweeps" /
                                     "examples" / "atmos-09-mc.toml");
  ASSERT_FALSE(good.empty());
  struct Damage {
    const char* name;
    std::string text;
    std::string needle;
  };
  const Damage damages[] = {
      {"truncated", good.substr(0, good.find("[[monte_carlo.dispersion]]") + 10), "not valid TOML"},
      {"nan_step", "cases = [\"atmos-09\"]\n[grid]\nstep_s = [nan]\n", "'grid.step_s' must contain finite numbers"},
      {"inf_sigma", replaced(good, "sigma = ", "sigma = inf #"), "must be a finite number"},
      {"missing_cases", "[grid]\nstep_s = [0.01]\n", "missing key 'cases'"},
      {"duplicate_key", "cases = [\"atmos-09\"]\ncases = [\"atmos-01\"]\n", "not valid TOML"},
      {"unknown_case", "cases = [\"atmos-99\"]\n", "unknown case id 'atmos-99'"},
      {"section_not_table", "cases = [\"atmos-09\"]\nerror_control = 5\n", "'error_control' must be a table"},
      {"huge_samples", replaced(good, "samples = 1000", "samples = 1e300"), "monte_carlo.samples must be a whole number"},
      {"negative_seed", "cases = [\"atmos-09\"]\n[monte_carlo]\nsamples = 2\nseed = -1\n", "monte_carlo.seed must be a whole number"},
      {"bad_tolerance", "cases = [\"atmos-09\"]\n[error_control]\nrtol = -1.0\n", "error_control values must be positive"},
  };
  for (const Damage& dmg : damages) {
    SCOPED_TRACE(dmg.name);
    const fs::path f = d / (std::string(dmg.name) + ".toml");
    write_text(f, dmg.text);
    expect_one_clear_error(run_cli("mc " + f.string() + " -q -o " + (d / "x.h5").string() + " " + kDataOpt), 2,
                           {f.string(), dmg.needle});
    EXPECT_FALSE(fs::exists(d / "x.h5")) << "nothing is created for a spec that does not read";
  }
  fs::remove_all(d);
}

// --- Batch stores (export, --resume) ---

TEST(ReliabilityStore, DamagedOrForeignStoresAreOneClearError) {
  const fs::path d = scratch("store");
  const fs::path good = small_store(d);
  auto damaged = [&](const char* name, auto damage) {
    const fs::path f = d / (std::string(name) + ".h5");
    fs::copy_file(good, f);
    damage(f);
    return f;
  };
  struct Case {
    fs::path file;
    std::string needle;
  };
  const Case cases[] = {
      {damaged("truncated", truncate_to_half), "opening the store"},
      {damaged("older", [](const fs::path& f) { set_root_attribute(f, "format", ""); }),
       "no 'format' attribute: not a sixdof batch store"},
      {damaged("other_version", [](const fs::path& f) { set_root_attribute(f, "format", "sixdof-batch-0"); }),
       "store format 'sixdof-batch-0', this sixdof reads 'sixdof-batch-2'"},
      {damaged("not_hdf5", [](const fs::path& f) { write_text(f, "time,altitudeMsl_ft\n0,1\n"); }), "opening the store"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file.string());
    expect_one_clear_error(run_cli("export " + c.file.string() + " --variant 0 -o " + (d / "x.csv").string()), 2,
                           {c.file.string(), c.needle});
    EXPECT_FALSE(fs::exists(d / "x.csv"));
  }
  // A per-case result file (sixdof run) is HDF5 but not a batch store.
  ASSERT_EQ(run_cli("run atmos-01 -q -o " + (d / "run").string() + " " + kDataOpt).exit_code, 0);
  expect_one_clear_error(run_cli("export " + (d / "run" / "atmos-01.h5").string() + " --variant 0 -o " + (d / "x.csv").string()),
                         2, {"atmos-01.h5", "not a sixdof batch store"});
  // No such variant.
  expect_one_clear_error(run_cli("export " + good.string() + " --variant 7 -o " + (d / "x.csv").string()), 2,
                         {good.string(), "no variant 7 (the store has 1)"});
  // --resume of a store of an older version refuses it and leaves it as it was.
  const fs::path older = d / "older.h5";
  const auto size_before = fs::file_size(older);
  write_text(d / "older.toml", read_text(d / "s.toml"));
  expect_one_clear_error(run_cli("sweep " + (d / "s.toml").string() + " --resume -q -o " + older.string() + " " + kDataOpt),
                         2, {older.string(), "no 'format' attribute"});
  EXPECT_EQ(fs::file_size(older), size_before);
  fs::remove_all(d);
}

// --- Data directory ---

TEST(ReliabilityDataDir, AFileOrAnEmptyDirectoryAsDataIsNamed) {
  const fs::path d = scratch("datadir");
  write_text(d / "not_a_dir", "x");
  // A regular file where the directory should be: refused before anything runs.
  const Outcome file = run_cli("run atmos-01 -q -o " + (d / "out").string() + " --data " + (d / "not_a_dir").string());
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_NE(file.output.find((d / "not_a_dir").string()), std::string::npos) << file.output;
  // An empty directory: refused, naming what it lacks.
  fs::create_directories(d / "empty");
  expect_one_clear_error(run_cli("run atmos-01 -q -o " + (d / "out").string() + " --data " + (d / "empty").string()), 2,
                         {(d / "empty").string(), "has no atmospheric/ subdirectory"});
  // One without the models: each case fails naming the model file it lacks.
  fs::create_directories(d / "nomodels" / "atmospheric");
  const Outcome nomodels = run_cli("run atmos-01 -q -o " + (d / "out").string() + " --data " + (d / "nomodels").string());
  EXPECT_EQ(nomodels.exit_code, 1) << nomodels.output;
  EXPECT_NE(nomodels.output.find((d / "nomodels" / "models").string()), std::string::npos) << nomodels.output;
  fs::remove_all(d);
}

// --- Output paths ---

TEST(ReliabilityOutput, UnwritableOutputIsOneClearError) {
  const fs::path d = scratch("unwritable");
  write_text(d / "file", "x");
  expect_one_clear_error(run_cli("run atmos-01 -q -o " + (d / "file").string() + " " + kDataOpt), 2,
                         {(d / "file").string(), "cannot create output directory"});
  expect_one_clear_error(run_cli("sweep --case atmos-01 -q -o " + (d / "file" / "s.h5").string() + " " + kDataOpt), 2,
                         {(d / "file" / "s.h5").string()});
  fs::remove_all(d);
}

namespace {

// A directory on a full disk: a 64 KiB tmpfs when this process may mount
// (root, as on the CI machine), else the same sixdof process under a 64 KiB
// file-size limit (ulimit -f; writes then fail with EFBIG instead of ENOSPC).
struct FullDisk {
  fs::path dir;
  bool mounted = false;
  std::string prefix;  // shell prefix for the sixdof command
  FullDisk(const fs::path& d, int kib) : dir(d) {
    fs::create_directories(dir);
    mounted = std::system(("mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs " + dir.string() + " 2>/dev/null").c_str()) == 0;
    if (!mounted) prefix = "trap '' XFSZ; ulimit -f " + std::to_string(kib) + ";";
  }
  ~FullDisk() {
    if (mounted) std::system(("umount " + dir.string()).c_str());
  }
  std::string reason() const { return mounted ? "No space left on device" : "File too large"; }
};

}  // namespace

TEST(ReliabilityOutput, DiskFullIsOneClearErrorAndLeavesNoPartialFile) {
  const fs::path d = scratch("diskfull");
  {
  FullDisk full(d / "full", 64);
  const Outcome o = run_cli("run atmos-09 -q -o " + (full.dir / "out").string() + " " + kDataOpt, full.prefix);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find((full.dir / "out" / "atmos-09.csv").string()), std::string::npos) << o.output;
  EXPECT_NE(o.output.find(full.reason()), std::string::npos) << o.output;
  // Atomic writes: no half-written result under its final name, no temporary left.
  EXPECT_FALSE(fs::exists(full.dir / "out" / "atmos-09.csv"));
  for (const auto& e : fs::directory_iterator(full.dir / "out"))
    EXPECT_NE(e.path().extension(), ".tmp") << "temporary left behind: " << e.path();
  }
  fs::remove_all(d);
}

TEST(ReliabilityOutput, DiskFullDuringABatchKeepsAResumableStore) {
  // 128 KiB: the disk fills while variants are stored; 256 KiB: only the
  // final compressed copy does not fit. Either way the batch fails naming
  // the store, and the in-progress store it leaves keeps every variant
  // marked done: moved to a disk with room, --resume completes it.
  const fs::path d = scratch("diskfull_batch");
  write_text(d / "s.toml", "cases = [\"atmos-01\"]\n[grid]\nstep_s = [0.01, 0.02]\n");
  for (int kib : {128, 256}) {
    SCOPED_TRACE(kib);
    const fs::path moved = d / ("s" + std::to_string(kib) + ".h5");
    {
      FullDisk full(d / "full", kib);
      if (!full.mounted) GTEST_SKIP() << "needs a tmpfs mount (root): a file-size limit cannot fill the disk mid-batch";
      const fs::path store = full.dir / "s.h5";
      const Outcome o = run_cli("sweep " + (d / "s.toml").string() + " -q -o " + store.string() + " " + kDataOpt);
      expect_one_clear_error(o, 2, {store.string()});
      ASSERT_TRUE(fs::exists(store));
      fs::copy_file(store, moved);
    }
    const Outcome r = run_cli("sweep " + (d / "s.toml").string() + " --resume -q -o " + moved.string() + " " + kDataOpt);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(batch::BatchStore::is_complete(moved));
    const auto after = batch::read_variants(moved);
    ASSERT_EQ(after.size(), 2u);
    for (const auto& v : after) EXPECT_EQ(v.status, batch::VariantStatus::Ok) << v.message;
  }
  fs::remove_all(d);
}
