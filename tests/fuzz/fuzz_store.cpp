// The batch store reader (`--resume`, `export`, the summaries). Raw HDF5
// bytes would mostly exercise libhdf5's own parser (third-party, not ours to
// fix), so this target is structure-aware: the input is an edit script
// applied with the HDF5 API to a small valid store made at start-up (in
// progress or finished), giving files that HDF5 opens but whose content is
// damaged the ways a foreign, older or hand-edited store can be (missing or
// resized datasets, wrong types, odd attributes, out-of-range indices,
// truncation). An unfinished store comes with its journal, cut short and
// with one byte changed where the input says (a torn or damaged journal).
// Then every reader runs on the result, it is merged as an MPI rank's shard
// into an empty store of the same batch (absorb), and resumed and finished.
#include <hdf5.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {
using namespace sixdof;
namespace fs = std::filesystem;

const char* kSpec = "name = \"fuzz\"\ncases = [\"c1\", \"c2\"]\n";

// Two cases, five variants (one dispersion). Open: case c1's chunk
// (variants 0-2) stored, in the journal; finished: the same, finalized;
// fresh: nothing stored (the store a shard is absorbed into).
enum class Stage { Fresh, Open, Finished };
struct Template {
  std::vector<unsigned char> store, journal;
};
std::vector<unsigned char> slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
Template make_template(Stage stage) {
  const fs::path file = fuzz::scratch("template-" + std::to_string(static_cast<int>(stage)) + ".h5");
  batch::StoreHeader h{"0", "fuzz", "fuzz", kSpec, 1, {"aero.CD"}, ""};
  std::vector<batch::VariantRow> rows;
  for (int i = 0; i < 5; ++i) {
    batch::VariantRow r;
    r.index = static_cast<std::size_t>(i);
    r.case_id = i < 3 ? "c1" : "c2";
    r.grid[sweeps::GridAxisId::Step] = "0.01";
    r.sample = i;
    r.deltas = {0.1 * i};
    r.nominals = {1.0};
    rows.push_back(std::move(r));
  }
  std::vector<batch::CaseLayout> cases{{"c1", {"altitudeMsl_ft", "mach"}, {"ft", "nd"}, {0.0, 1.0, 2.0}},
                                       {"c2", {"altitudeMsl_ft"}, {"ft"}, {0.0, 0.5}}};
  {
    batch::BatchStore s = batch::BatchStore::create(file, h, rows, cases);
    TimeHistory th;
    th.names = {"altitudeMsl_ft", "mach"};
    th.units = {"ft", "nd"};
    th.time_s = {0.0, 1.0};
    th.columns = {{1.0, 2.0}, {0.1, 0.2}};
    if (stage != Stage::Fresh)
      s.store_chunk(0, {{&th, batch::VariantStatus::Ok, "m"}, {&th, batch::VariantStatus::Failed, "m"},
                        {&th, batch::VariantStatus::Ok, "m"}});
    if (stage == Stage::Finished) s.finalize(batch::RunAttributes{});
  }
  return {slurp(file), stage == Stage::Finished ? std::vector<unsigned char>{} : slurp(batch::journal_path(file))};
}

// The store as `file`, with that journal (none when empty).
void write_store(const fs::path& file, const std::vector<unsigned char>& store, const std::vector<unsigned char>& journal) {
  fuzz::write_file(file, store.data(), store.size());
  fs::remove(batch::journal_path(file));
  if (!journal.empty()) fuzz::write_file(batch::journal_path(file), journal.data(), journal.size());
}

// Every object path of a file (groups and datasets), visit order.
std::vector<std::string> object_paths(hid_t fid) {
  std::vector<std::string> paths;
  auto cb = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  H5Lvisit(fid, H5_INDEX_NAME, H5_ITER_INC, cb, &paths);
  return paths;
}

struct Input {
  const std::uint8_t* p;
  std::size_t n;
  std::uint8_t byte() {
    if (!n) return 0;
    --n;
    return *p++;
  }
  std::string bytes(std::size_t k) {
    std::string s;
    while (k-- && n) s.push_back(static_cast<char>(byte()));
    return s;
  }
};

void set_string_attribute(hid_t obj, const char* name, const std::string& value) {
  H5Adelete(obj, name);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  const char* c = value.c_str();
  if (a >= 0) H5Awrite(a, t, &c), H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}

// Applies the edit script; returns the length to truncate the file to (0: none).
std::size_t edit(const fs::path& file, Input& in) {
  hid_t fid = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (fid < 0) return 0;
  const std::vector<std::string> paths = object_paths(fid);
  std::size_t truncate_to = 0;
  static const char* kAttrs[] = {"format", "complete", "spec_toml", "master_seed", "units", "sixdof_version"};
  for (int ops = 0; ops < 8 && in.n; ++ops) {
    const std::uint8_t op = in.byte() % 7;
    const std::string& path = paths[in.byte() % paths.size()];
    switch (op) {
      case 0: H5Ldelete(fid, path.c_str(), H5P_DEFAULT); break;
      case 1: {  // replace by a 1-D dataset of another length and type
        const hsize_t len = in.byte() % 9;
        static const hid_t* kTypes[] = {&H5T_NATIVE_DOUBLE_g, &H5T_NATIVE_INT32_g, &H5T_NATIVE_INT64_g,
                                        &H5T_NATIVE_UCHAR_g};
        const hid_t type = *kTypes[in.byte() % 4];
        H5Ldelete(fid, path.c_str(), H5P_DEFAULT);
        hid_t sp = H5Screate_simple(1, &len, nullptr);
        hid_t d = H5Dcreate2(fid, path.c_str(), type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (d >= 0) {
          std::string buf = in.bytes(static_cast<std::size_t>(len) * H5Tget_size(type));
          buf.resize(static_cast<std::size_t>(len) * H5Tget_size(type), '\0');
          if (len) H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
          H5Dclose(d);
        }
        H5Sclose(sp);
        break;
      }
      case 2: {  // a string attribute with arbitrary text
        hid_t o = H5Oopen(fid, (in.byte() & 1) ? "/" : path.c_str(), H5P_DEFAULT);
        const char* name = kAttrs[in.byte() % 6];
        const std::string value = in.bytes(in.byte() % 32);
        if (o >= 0) set_string_attribute(o, name, value), H5Oclose(o);
        break;
      }
      case 3: {  // delete an attribute
        hid_t o = H5Oopen(fid, (in.byte() & 1) ? "/" : path.c_str(), H5P_DEFAULT);
        if (o >= 0) H5Adelete(o, kAttrs[in.byte() % 6]), H5Oclose(o);
        break;
      }
      case 4: {  // overwrite one element of a dataset with raw bytes
        hid_t d = H5Dopen2(fid, path.c_str(), H5P_DEFAULT);
        if (d < 0) break;
        hid_t t = H5Dget_type(d);
        hid_t sp = H5Dget_space(d);
        const hssize_t npts = H5Sget_simple_extent_npoints(sp);
        if (npts > 0 && H5Sget_simple_extent_ndims(sp) == 1 && H5Tget_class(t) != H5T_STRING) {
          const hsize_t at = in.byte() % static_cast<hsize_t>(npts), one = 1;
          H5Sselect_hyperslab(sp, H5S_SELECT_SET, &at, nullptr, &one, nullptr);
          hid_t ms = H5Screate_simple(1, &one, nullptr);
          std::string buf = in.bytes(H5Tget_size(t));
          buf.resize(H5Tget_size(t), '\0');
          H5Dwrite(d, t, ms, sp, H5P_DEFAULT, buf.data());
          H5Sclose(ms);
        }
        H5Sclose(sp);
        H5Tclose(t);
        H5Dclose(d);
        break;
      }
      case 5: truncate_to = 1 + in.byte() * 64u; break;
      case 6: {  // a 2-D dataset of another shape
        const hsize_t dims[2] = {static_cast<hsize_t>(in.byte() % 7), static_cast<hsize_t>(in.byte() % 7)};
        H5Ldelete(fid, path.c_str(), H5P_DEFAULT);
        hid_t sp = H5Screate_simple(2, dims, nullptr);
        hid_t d = H5Dcreate2(fid, path.c_str(), H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (d >= 0) H5Dclose(d);
        H5Sclose(sp);
        break;
      }
    }
  }
  H5Fclose(fid);
  return truncate_to;
}

template <class F>
void reader(F&& f) {
  fuzz::expect_typed<batch::StoreError>(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // HDF5 callocs about 1 MB for each file it opens (the metadata cache) and,
  // past its free-list limits, frees it; under ASan's quarantine every open
  // then faults in fresh pages, most of an input's time. Unlimited free lists
  // reuse the blocks (HDF5's own memory, not the reader's).
  static const bool unlimited = H5set_free_list_limits(-1, -1, -1, -1, -1, -1) >= 0;
  (void)unlimited;
  static const Template templates[2] = {make_template(Stage::Open), make_template(Stage::Finished)};
  static const Template fresh = make_template(Stage::Fresh);
  static const fs::path file = fuzz::scratch("store.h5");
  static const fs::path host = fuzz::scratch("host.h5");
  Input in{data, size};
  const Template& t = templates[in.byte() & 1];
  std::vector<unsigned char> j = t.journal;
  if (!j.empty()) {
    const std::size_t cut = j.size() - (in.byte() % 2 ? in.byte() * 7 % j.size() : 0);
    j.resize(cut);
    if (!j.empty() && in.byte() % 2) j[(in.byte() * 131u + in.byte()) % j.size()] ^= static_cast<unsigned char>(in.byte() | 1);
  }
  write_store(file, t.store, j);
  if (const std::size_t cut = edit(file, in); cut && cut < t.store.size()) fs::resize_file(file, cut);

  // Every read through one StoreReader (what each one-call form such as
  // read_variants constructs, so the same reader code): each open of a store
  // costs more than all the reads of this small one.
  reader([&] { batch::BatchStore::is_complete(file); });
  reader([&] {
    const batch::StoreReader r(file);
    r.complete();
    r.spec_toml();
    r.dispersion_parameters();
    const std::size_t variants = r.variants().size();
    for (std::size_t v = 0; v <= std::min<std::size_t>(variants, 8); ++v) reader([&] { r.history(v); });
    for (const std::string& id : r.case_ids())
      reader([&] {
        const batch::CaseRows rows = r.case_rows(id);
        for (const std::string& s : rows.layout.signals) r.signal(id, s);
        r.column(id, rows.layout.signals, rows.layout.time_s.size() / 2);
      });
    reader([&] { batch::monte_carlo_statistics_csv(r, nullptr); });
  });
  // The store as an MPI rank's shard, merged into an empty store of the same batch.
  reader([&] {
    write_store(host, fresh.store, fresh.journal);
    batch::BatchStore::open_for_resume(host, kSpec).absorb(file);
  });
  reader([&] {
    batch::BatchStore s = batch::BatchStore::open_for_resume(file, kSpec);
    TimeHistory th;
    th.names = {"altitudeMsl_ft"};
    th.units = {"ft"};
    th.time_s = {0.0};
    th.columns = {{3.0}};
    for (std::size_t c : s.pending_chunks())
      s.store_chunk(c, std::vector<batch::VariantOutcome>(s.chunks()[c].variants.size(),
                                                          {&th, batch::VariantStatus::Ok, "fuzz"}));
    s.finalize(batch::RunAttributes{});
  });
  // Every reader closes what it opens, on success and on error: a leaked
  // identifier keeps the file open (and its memory) for the process's life.
  if (const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); open != 0) {
    std::fprintf(stderr, "%zd HDF5 identifiers left open\n", open);
    std::abort();
  }
  return 0;
}
