#include "batch/batch_store.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <random>

#include "batch/chunk_codec.hpp"
#include "batch/chunk_journal.hpp"
#include "batch/fault_points.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_handles.hpp"

namespace sixdof::batch {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFormat = "sixdof-batch-2";
// Rows per chunk: at most 8 (the widest lane pack: one pack fills a chunk),
// fewer when 8 rows of all record times would exceed HDF5's default 1 MiB
// chunk cache (a chunk larger than the cache is decompressed again for each
// partial read). Small chunks keep the memory of the chunks in flight and
// the work a killed batch redoes small (at most one chunk per thread); the
// deflate window is 32 KiB, so larger chunks would not compress better.
constexpr std::size_t kChunkBytes = 1024 * 1024;
constexpr std::size_t kMaxRowsPerChunk = 8;

using Id = io::h5::Handle;

// Error reporting: every failure names the file, the operation and the reason.
struct Api {
  std::string file;
  explicit Api(std::string f) : file(std::move(f)) { io::h5::quiet_errors(); }
  [[noreturn]] void fail(const std::string& what) const { throw StoreError(file + ": " + what); }
  [[noreturn]] void fail_hdf5(const std::string& what) const { fail(what + " failed: " + io::h5::error_reason()); }
  hid_t id(hid_t v, const std::string& what) const {
    if (v < 0) fail_hdf5(what);
    return v;
  }
  void ok(herr_t v, const std::string& what) const {
    if (v < 0) fail_hdf5(what);
  }
  Id group(hid_t parent, const std::string& name) const {
    return {id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "creating group " + name),
            H5Gclose};
  }
  Id open_group(hid_t parent, const std::string& name) const {
    if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) fail("no group " + name);
    return {id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "opening group " + name), H5Gclose};
  }
  Id open_dataset(hid_t parent, const std::string& name) const {
    if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) fail("no dataset " + name);
    return {id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "opening dataset " + name), H5Dclose};
  }
  Id space(hid_t obj, const std::string& what) const { return {id(H5Dget_space(obj), "dataspace of " + what), H5Sclose}; }
};

Id utf8_string_type(const Api& api) {
  Id t(api.id(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  api.ok(H5Tset_size(t.get(), H5T_VARIABLE), "string type");
  api.ok(H5Tset_cset(t.get(), H5T_CSET_UTF8), "string type");
  return t;
}

Id status_type(const Api& api) {
  Id t(api.id(H5Tenum_create(H5T_NATIVE_INT8), "status type"), H5Tclose);
  for (VariantStatus s : {VariantStatus::Pending, VariantStatus::Ok, VariantStatus::Failed}) {
    const auto v = static_cast<std::int8_t>(s);
    api.ok(H5Tenum_insert(t.get(), to_string(s), &v), "status type");
  }
  return t;
}

Id scalar_space(const Api& api) { return {api.id(H5Screate(H5S_SCALAR), "attribute space"), H5Sclose}; }

void write_string_attribute(const Api& api, hid_t obj, const std::string& name, const std::string& value) {
  Id type = utf8_string_type(api);
  Id space = scalar_space(api);
  Id attr(api.id(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 "creating attribute " + name),
          H5Aclose);
  const char* p = value.c_str();
  api.ok(H5Awrite(attr.get(), type.get(), &p), "writing attribute " + name);
}

template <class T>
void write_number_attribute(const Api& api, hid_t obj, const std::string& name, hid_t type, T value) {
  Id space = scalar_space(api);
  Id attr(api.id(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), "creating attribute " + name),
          H5Aclose);
  api.ok(H5Awrite(attr.get(), type, &value), "writing attribute " + name);
}

Id open_attribute(const Api& api, hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) api.fail("missing attribute " + name);
  return {api.id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "opening attribute " + name), H5Aclose};
}

std::string read_string_attribute(const Api& api, hid_t obj, const std::string& name) {
  Id attr = open_attribute(api, obj, name);
  Id type(api.id(H5Aget_type(attr.get()), "attribute type"), H5Tclose);
  if (H5Tis_variable_str(type.get()) <= 0) api.fail("attribute " + name + " is not a variable-length string");
  Id mem = utf8_string_type(api);
  api.ok(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), "attribute type");
  char* p = nullptr;
  api.ok(H5Aread(attr.get(), mem.get(), &p), "reading attribute " + name);
  std::string v = p ? p : "";
  H5free_memory(p);
  return v;
}

template <class T>
T read_number_attribute(const Api& api, hid_t obj, const std::string& name, hid_t mem_type) {
  Id attr = open_attribute(api, obj, name);
  Id type(api.id(H5Aget_type(attr.get()), "attribute type"), H5Tclose);
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != H5T_INTEGER && c != H5T_FLOAT) api.fail("attribute " + name + " is not a number");
  T v{};
  api.ok(H5Aread(attr.get(), mem_type, &v), "reading attribute " + name);
  return v;
}

Id create_dataset(const Api& api, hid_t parent, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                  hid_t dcpl = H5P_DEFAULT) {
  Id space(api.id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "dataspace " + name), H5Sclose);
  return {api.id(H5Dcreate2(parent, name.c_str(), type, space.get(), H5P_DEFAULT, dcpl, H5P_DEFAULT),
                 "creating dataset " + name),
          H5Dclose};
}

template <class T>
void write_numbers(const Api& api, hid_t parent, const std::string& name, hid_t type, const std::vector<T>& v,
                   const char* units = nullptr) {
  Id d = create_dataset(api, parent, name, type, {v.size()});
  if (!v.empty()) api.ok(H5Dwrite(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "writing " + name);
  if (units) write_string_attribute(api, d.get(), "units", units);
}

void write_strings(const Api& api, hid_t parent, const std::string& name, const std::vector<std::string>& v) {
  Id t = utf8_string_type(api);
  Id d = create_dataset(api, parent, name, t.get(), {v.size()});
  std::vector<const char*> p;
  for (const std::string& s : v) p.push_back(s.c_str());
  if (!p.empty()) api.ok(H5Dwrite(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), "writing " + name);
}

std::size_t element_count(const Api& api, hid_t dset, const std::string& name) {
  Id space = api.space(dset, name);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) api.fail("dataset " + name + ": no extent");
  return static_cast<std::size_t>(n);
}

// Fixed-length or variable-length strings (stores of both kinds are read).
std::vector<std::string> read_strings(const Api& api, hid_t parent, const std::string& name) {
  Id d = api.open_dataset(parent, name);
  Id type(api.id(H5Dget_type(d.get()), "type"), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) api.fail("dataset " + name + " is not of strings");
  const std::size_t count = element_count(api, d.get(), name);
  std::vector<std::string> out(count);
  if (count == 0) return out;
  if (H5Tis_variable_str(type.get()) > 0) {
    Id mem = utf8_string_type(api);
    api.ok(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), "string type");
    std::vector<char*> p(count, nullptr);
    api.ok(H5Dread(d.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), "reading " + name);
    for (std::size_t i = 0; i < count; ++i) out[i] = p[i] ? p[i] : "";
    Id space = api.space(d.get(), name);
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, p.data());
    return out;
  }
  const std::size_t n = H5Tget_size(type.get());
  std::vector<char> buf(count * n);
  api.ok(H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "reading " + name);
  for (std::size_t i = 0; i < count; ++i) out[i].assign(buf.data() + i * n, strnlen(buf.data() + i * n, n));
  return out;
}

template <class T>
std::vector<T> read_numbers(const Api& api, hid_t parent, const std::string& name, hid_t mem_type) {
  Id d = api.open_dataset(parent, name);
  {
    Id type(api.id(H5Dget_type(d.get()), "type"), H5Tclose);
    const H5T_class_t c = H5Tget_class(type.get());
    if (c != H5T_INTEGER && c != H5T_FLOAT) api.fail("dataset " + name + " is not numeric");
  }
  std::vector<T> out(element_count(api, d.get(), name));
  if (!out.empty()) api.ok(H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "reading " + name);
  return out;
}

// Statuses as stored: the enum, checked value by value (an enum dataset
// holds whatever bytes were written to it).
std::vector<VariantStatus> read_statuses(const Api& api, hid_t parent) {
  Id d = api.open_dataset(parent, "status");
  Id type(api.id(H5Dget_type(d.get()), "type"), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_ENUM || H5Tget_size(type.get()) != 1)
    api.fail("results/variants/status is not the status enum");
  std::vector<std::int8_t> raw(element_count(api, d.get(), "status"));
  if (!raw.empty()) api.ok(H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "reading status");
  std::vector<VariantStatus> out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] < 0 || raw[i] > 2)
      api.fail("variant " + std::to_string(i) + ": status " + std::to_string(raw[i]) + " (expected 0, 1 or 2)");
    out.push_back(static_cast<VariantStatus>(raw[i]));
  }
  return out;
}

// Every link name of a group, in name order.
std::vector<std::string> link_names(const Api& api, hid_t group) {
  std::vector<std::string> names;
  auto cb = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  api.ok(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, cb, &names), "listing a group");
  return names;
}

bool is_group(hid_t parent, const std::string& name) {
  H5O_info_t info;
  if (H5Oget_info_by_name2(parent, name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return false;
  return info.type == H5O_TYPE_GROUP;
}

// Opens a store and checks that it is one in this format: a store of
// another format (an older sixdof, another tool) is refused by name rather
// than read by guesswork.
Id open_store(const Api& api, const fs::path& file, unsigned flags) {
  if (!fs::exists(file)) api.fail("no such store");
  Id fid(api.id(H5Fopen(file.c_str(), flags, H5P_DEFAULT), "opening the store (not an HDF5 file, or damaged)"),
         H5Fclose);
  if (H5Aexists(fid.get(), "format") <= 0)
    api.fail("no 'format' attribute: not a sixdof batch store");
  const std::string format = read_string_attribute(api, fid.get(), "format");
  if (format != kFormat)
    api.fail("store format '" + format + "', this sixdof reads '" + kFormat + "' (re-run the batch with this version)");
  return fid;
}

// Everything a store says about its batch, read once (the writer and the readers share it).
struct View {
  StoreHeader header;
  std::uint64_t store_id = 0;
  bool complete = false;
  std::vector<VariantRow> rows;
  std::vector<VariantStatus> status;
  std::vector<std::string> message;
  std::vector<CaseLayout> layouts;
  std::vector<std::vector<std::int64_t>> variant_of_row;  // per block
  std::vector<std::size_t> rows_per_chunk;                // per block
  std::vector<std::size_t> block_of_variant, row_of_variant;
  std::vector<StoreChunk> chunks;
  std::vector<std::vector<std::size_t>> chunk_position;   // per block, per chunk index

  void index_chunks() {
    chunks.clear();
    chunk_position.assign(layouts.size(), {});
    for (std::size_t b = 0; b < layouts.size(); ++b) {
      const std::size_t n = variant_of_row[b].size(), v = rows_per_chunk[b];
      for (std::size_t first = 0; first < n; first += v) {
        StoreChunk c{b, first / v, {}};
        for (std::size_t r = first; r < std::min(n, first + v); ++r)
          c.variants.push_back(static_cast<std::size_t>(variant_of_row[b][r]));
        chunk_position[b].push_back(chunks.size());
        chunks.push_back(std::move(c));
      }
    }
  }
  std::size_t block_of(const std::string& case_id) const {
    for (std::size_t b = 0; b < layouts.size(); ++b)
      if (layouts[b].case_id == case_id) return b;
    return layouts.size();
  }
};

View view_of(const StoreHeader& h, const std::vector<VariantRow>& variants, std::vector<CaseLayout> cases) {
  // Cases and signals in name order: the order HDF5 lists them in, so that
  // the journal's block and signal numbers mean the same to every reader.
  std::sort(cases.begin(), cases.end(), [](const CaseLayout& a, const CaseLayout& b) { return a.case_id < b.case_id; });
  for (CaseLayout& c : cases) {
    if (c.units.size() != c.signals.size()) throw StoreError("case " + c.case_id + ": units and signals differ in number");
    std::vector<std::size_t> order(c.signals.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.signals[a] < c.signals[b]; });
    CaseLayout sorted{c.case_id, {}, {}, std::move(c.time_s), c.record_stride};
    if (sorted.record_stride == 0) throw StoreError("case " + c.case_id + ": record stride 0");
    for (std::size_t k : order) {
      if (!sorted.signals.empty() && sorted.signals.back() == c.signals[k])
        throw StoreError("case " + c.case_id + ": signal " + c.signals[k] + " twice");
      sorted.signals.push_back(c.signals[k]);
      sorted.units.push_back(c.units[k]);
    }
    c = std::move(sorted);
  }
  for (std::size_t b = 1; b < cases.size(); ++b)
    if (cases[b].case_id == cases[b - 1].case_id) throw StoreError("case " + cases[b].case_id + " laid out twice");
  View v;
  v.header = h;
  v.rows = variants;
  v.status.assign(variants.size(), VariantStatus::Pending);
  v.message.assign(variants.size(), "");
  v.layouts = std::move(cases);
  const std::vector<CaseLayout>& layouts = v.layouts;
  v.variant_of_row.assign(layouts.size(), {});
  std::map<std::string, std::size_t> block;
  for (std::size_t b = 0; b < layouts.size(); ++b) block[layouts[b].case_id] = b;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const auto it = block.find(variants[i].case_id);
    if (it == block.end()) throw StoreError("variant " + std::to_string(i) + " names case " + variants[i].case_id + " without a layout");
    v.block_of_variant.push_back(it->second);
    v.row_of_variant.push_back(v.variant_of_row[it->second].size());
    v.variant_of_row[it->second].push_back(static_cast<std::int64_t>(i));
  }
  for (std::size_t b = 0; b < layouts.size(); ++b)
    v.rows_per_chunk.push_back(rows_per_chunk(layouts[b].time_s.size(), v.variant_of_row[b].size()));
  v.index_chunks();
  return v;
}

// The layout: everything but the signal data (create() and finalize()).
void write_layout(const Api& api, hid_t fid, const View& v, bool complete) {
  write_string_attribute(api, fid, "format", kFormat);
  write_string_attribute(api, fid, "sixdof_version", v.header.sixdof_version);
  write_string_attribute(api, fid, "git_revision", v.header.git_revision);
  write_string_attribute(api, fid, "spec_name", v.header.spec_name);
  write_string_attribute(api, fid, "spec_toml", v.header.spec_toml);
  if (!v.header.kind.empty()) write_string_attribute(api, fid, "kind", v.header.kind);
  write_number_attribute(api, fid, "master_seed", H5T_NATIVE_UINT64, v.header.master_seed);
  write_number_attribute(api, fid, "store_id", H5T_NATIVE_UINT64, v.store_id);
  write_number_attribute(api, fid, "complete", H5T_NATIVE_UINT8, static_cast<std::uint8_t>(complete));
  Id results = api.group(fid, "results");
  Id vg = api.group(results.get(), "variants");
  const std::size_t n = v.rows.size();
  auto strings = [&](const char* name, auto get) {
    std::vector<std::string> s(n);
    for (std::size_t i = 0; i < n; ++i) s[i] = get(v.rows[i]);
    write_strings(api, vg.get(), name, s);
  };
  strings("case", [](const VariantRow& r) { return r.case_id; });
  // The grid axes, one column each (sweeps/grid_axes.hpp), typed as the table says.
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
    const std::size_t k = static_cast<std::size_t>(axis.id);
    switch (axis.column) {
      case sweeps::GridColumn::Text:
        strings(axis.key, [k](const VariantRow& r) { return r.grid[k]; });
        break;
      case sweeps::GridColumn::Float64: {
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = sweeps::grid_number(v.rows[i].grid[k]);
        write_numbers(api, vg.get(), axis.key, H5T_NATIVE_DOUBLE, x, *axis.units ? axis.units : nullptr);
        break;
      }
      case sweeps::GridColumn::Int32: {
        std::vector<std::int32_t> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<std::int32_t>(std::stol(v.rows[i].grid[k]));
        write_numbers(api, vg.get(), axis.key, H5T_NATIVE_INT32, x, *axis.units ? axis.units : nullptr);
        break;
      }
    }
  }
  std::vector<std::int64_t> sample(n), row(n);
  std::vector<std::int8_t> status(n);
  for (std::size_t i = 0; i < n; ++i) {
    sample[i] = v.rows[i].sample;
    row[i] = static_cast<std::int64_t>(v.row_of_variant[i]);
    status[i] = static_cast<std::int8_t>(v.status[i]);
  }
  write_numbers(api, vg.get(), "sample", H5T_NATIVE_INT64, sample);
  write_numbers(api, vg.get(), "row", H5T_NATIVE_INT64, row);
  {
    Id t = status_type(api);
    Id d = create_dataset(api, vg.get(), "status", t.get(), {n});
    if (n) api.ok(H5Dwrite(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, status.data()), "writing status");
  }
  write_strings(api, vg.get(), "message", v.message);
  Id disp = api.group(vg.get(), "dispersed"), nominal = api.group(vg.get(), "nominal");
  for (std::size_t j = 0; j < v.header.dispersion_parameters.size(); ++j) {
    std::vector<double> delta(n), value(n);
    for (std::size_t i = 0; i < n; ++i) {
      delta[i] = v.rows[i].deltas.at(j);
      value[i] = j < v.rows[i].nominals.size() ? v.rows[i].nominals[j] : std::nan("");
    }
    write_numbers(api, disp.get(), v.header.dispersion_parameters[j], H5T_NATIVE_DOUBLE, delta);
    write_numbers(api, nominal.get(), v.header.dispersion_parameters[j], H5T_NATIVE_DOUBLE, value);
  }

  Id cg = api.group(results.get(), "cases");
  for (std::size_t b = 0; b < v.layouts.size(); ++b) {
    const CaseLayout& c = v.layouts[b];
    Id g = api.group(cg.get(), c.case_id);
    Id time = create_dataset(api, g.get(), "time", H5T_NATIVE_DOUBLE, {c.time_s.size()});
    if (!c.time_s.empty())
      api.ok(H5Dwrite(time.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.time_s.data()), "writing time");
    write_string_attribute(api, time.get(), "units", "s");
    api.ok(H5DSset_scale(time.get(), "time"), "making time a dimension scale");
    Id variant = create_dataset(api, g.get(), "variant", H5T_NATIVE_INT64, {v.variant_of_row[b].size()});
    if (!v.variant_of_row[b].empty())
      api.ok(H5Dwrite(variant.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.variant_of_row[b].data()),
             "writing variant");
    api.ok(H5DSset_scale(variant.get(), "variant"), "making variant a dimension scale");
    write_number_attribute(api, g.get(), "rows_per_chunk", H5T_NATIVE_UINT64,
                           static_cast<std::uint64_t>(v.rows_per_chunk[b]));
    write_number_attribute(api, g.get(), "record_stride", H5T_NATIVE_UINT64, static_cast<std::uint64_t>(c.record_stride));
    Id sg = api.group(g.get(), "signals");
    const hsize_t rows = v.variant_of_row[b].size(), times = c.time_s.size();
    const hsize_t chunk[2] = {static_cast<hsize_t>(v.rows_per_chunk[b]), std::max<hsize_t>(times, 1)};
    Id dcpl(api.id(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
    api.ok(H5Pset_chunk(dcpl.get(), 2, chunk), "chunking");
    api.ok(H5Pset_shuffle(dcpl.get()), "shuffle filter");
    api.ok(H5Pset_deflate(dcpl.get(), codec::kDeflateLevel), "deflate filter");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    api.ok(H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan), "fill value");
    for (std::size_t k = 0; k < c.signals.size(); ++k) {
      Id d = create_dataset(api, sg.get(), c.signals[k], H5T_NATIVE_DOUBLE, {rows, times}, dcpl.get());
      write_string_attribute(api, d.get(), "units", c.units[k]);
      // NESC / S-119 names put the frame in the name (ei = Earth-centred inertial, ge = ECEF, fe = NED).
      write_string_attribute(api, d.get(), "frame_convention", "NESC S-119 signal name");
      api.ok(H5DSattach_scale(d.get(), variant.get(), 0), "attaching the variant scale");
      api.ok(H5DSattach_scale(d.get(), time.get(), 1), "attaching the time scale");
    }
  }
}

View read_view(const Api& api, hid_t fid) {
  View v;
  v.header.sixdof_version = read_string_attribute(api, fid, "sixdof_version");
  v.header.git_revision = read_string_attribute(api, fid, "git_revision");
  v.header.spec_name = read_string_attribute(api, fid, "spec_name");
  v.header.spec_toml = read_string_attribute(api, fid, "spec_toml");
  if (H5Aexists(fid, "kind") > 0) v.header.kind = read_string_attribute(api, fid, "kind");
  v.header.master_seed = read_number_attribute<std::uint64_t>(api, fid, "master_seed", H5T_NATIVE_UINT64);
  v.store_id = read_number_attribute<std::uint64_t>(api, fid, "store_id", H5T_NATIVE_UINT64);
  v.complete = read_number_attribute<std::uint8_t>(api, fid, "complete", H5T_NATIVE_UINT8) == 1;
  Id vg = api.open_group(fid, "results/variants");
  const auto cases = read_strings(api, vg.get(), "case");
  v.message = read_strings(api, vg.get(), "message");
  // One column per grid axis; a column the store lacks (a store made before
  // the axis existed, when it was fixed at its default) reads as the default.
  std::array<std::vector<std::string>, sweeps::kGridAxisCount> grid;
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) {
    std::vector<std::string>& column = grid[static_cast<std::size_t>(axis.id)];
    if (H5Lexists(vg.get(), axis.key, H5P_DEFAULT) <= 0) {
      column.assign(cases.size(), axis.default_value);
      continue;
    }
    switch (axis.column) {
      case sweeps::GridColumn::Text: column = read_strings(api, vg.get(), axis.key); break;
      case sweeps::GridColumn::Float64:
        for (double x : read_numbers<double>(api, vg.get(), axis.key, H5T_NATIVE_DOUBLE))
          column.push_back(sweeps::grid_number_text(x));
        break;
      case sweeps::GridColumn::Int32:
        for (std::int32_t x : read_numbers<std::int32_t>(api, vg.get(), axis.key, H5T_NATIVE_INT32))
          column.push_back(std::to_string(x));
        break;
    }
  }
  const auto sample = read_numbers<std::int64_t>(api, vg.get(), "sample", H5T_NATIVE_INT64);
  const auto row = read_numbers<std::int64_t>(api, vg.get(), "row", H5T_NATIVE_INT64);
  v.status = read_statuses(api, vg.get());
  Id dg = api.open_group(vg.get(), "dispersed");
  v.header.dispersion_parameters = link_names(api, dg.get());
  std::vector<std::vector<double>> deltas, nominals;
  Id ng = api.open_group(vg.get(), "nominal");
  for (const std::string& p : v.header.dispersion_parameters) {
    deltas.push_back(read_numbers<double>(api, dg.get(), p, H5T_NATIVE_DOUBLE));
    nominals.push_back(read_numbers<double>(api, ng.get(), p, H5T_NATIVE_DOUBLE));
  }
  const std::size_t n = cases.size();
  bool same = v.message.size() == n && sample.size() == n && row.size() == n && v.status.size() == n;
  for (const auto& column : grid) same = same && column.size() == n;
  for (const auto& d : deltas) same = same && d.size() == n;
  for (const auto& d : nominals) same = same && d.size() == n;
  if (!same) api.fail("results/variants: the per-variant datasets differ in length");
  for (std::size_t i = 0; i < n; ++i) {
    VariantRow r;
    r.index = i;
    r.case_id = cases[i];
    // Rows of one grid point share one set of values (GridPoint), as the expanded spec's do.
    const bool as_before = i > 0 && [&] {
      for (std::size_t k = 0; k < sweeps::kGridAxisCount; ++k)
        if (grid[k][i] != grid[k][i - 1]) return false;
      return true;
    }();
    if (as_before) {
      r.grid = v.rows.back().grid;
    } else {
      for (std::size_t k = 0; k < sweeps::kGridAxisCount; ++k) r.grid[k] = grid[k][i];
    }
    r.sample = sample[i];
    v.rows.push_back(std::move(r));
    for (const auto& d : deltas) v.rows.back().deltas.push_back(d[i]);
    for (const auto& d : nominals) v.rows.back().nominals.push_back(d[i]);
  }

  Id cg = api.open_group(fid, "results/cases");
  for (const std::string& c : link_names(api, cg.get())) {
    Id g = api.open_group(cg.get(), c);
    CaseLayout layout{c, {}, {}, read_numbers<double>(api, g.get(), "time", H5T_NATIVE_DOUBLE),
                      static_cast<std::size_t>(
                          read_number_attribute<std::uint64_t>(api, g.get(), "record_stride", H5T_NATIVE_UINT64))};
    if (layout.record_stride == 0) api.fail("case " + c + ": record_stride 0");
    std::vector<std::int64_t> members = read_numbers<std::int64_t>(api, g.get(), "variant", H5T_NATIVE_INT64);
    for (std::int64_t m : members)
      if (m < 0 || static_cast<std::size_t>(m) >= n)
        api.fail("case " + c + ": row names variant " + std::to_string(m) + ", the store has " + std::to_string(n));
    Id sg = api.open_group(g.get(), "signals");
    const auto chunk_rows =
        static_cast<std::size_t>(read_number_attribute<std::uint64_t>(api, g.get(), "rows_per_chunk", H5T_NATIVE_UINT64));
    if (chunk_rows == 0 || (chunk_rows > members.size() && !members.empty()))
      api.fail("case " + c + ": rows_per_chunk " + std::to_string(chunk_rows) + " for " +
               std::to_string(members.size()) + " rows");
    for (const std::string& s : link_names(api, sg.get())) {
      Id d = api.open_dataset(sg.get(), s);
      layout.signals.push_back(s);
      layout.units.push_back(read_string_attribute(api, d.get(), "units"));
      Id space = api.space(d.get(), s);
      hsize_t dims[2] = {0, 0};
      if (H5Sget_simple_extent_ndims(space.get()) != 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
          dims[0] != members.size() || dims[1] != layout.time_s.size())
        api.fail("signal " + s + " of case " + c + " is not [" + std::to_string(members.size()) + " rows x " +
                 std::to_string(layout.time_s.size()) + " times]");
      Id dcpl(api.id(H5Dget_create_plist(d.get()), "dataset properties"), H5Pclose);
      hsize_t chunk[2] = {0, 0};
      if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED || H5Pget_chunk(dcpl.get(), 2, chunk) != 2 ||
          chunk[0] != chunk_rows || chunk[1] != std::max<hsize_t>(dims[1], 1))
        api.fail("signal " + s + " of case " + c + " is not chunked by " + std::to_string(chunk_rows) +
                 " rows of all record times");
    }
    v.layouts.push_back(std::move(layout));
    v.variant_of_row.push_back(std::move(members));
    v.rows_per_chunk.push_back(chunk_rows);
  }
  v.block_of_variant.assign(n, v.layouts.size());
  v.row_of_variant.assign(n, 0);
  std::vector<std::size_t> rows_held(n, 0);
  for (std::size_t b = 0; b < v.layouts.size(); ++b)
    for (std::size_t r = 0; r < v.variant_of_row[b].size(); ++r) {
      const auto i = static_cast<std::size_t>(v.variant_of_row[b][r]);
      if (v.rows[i].case_id != v.layouts[b].case_id) continue;
      ++rows_held[i];
      v.block_of_variant[i] = b;
      v.row_of_variant[i] = r;
    }
  for (std::size_t i = 0; i < n; ++i)
    if (rows_held[i] == 0) api.fail("variant " + std::to_string(i) + " has no row in case " + v.rows[i].case_id);
  for (std::size_t i = 0; i < n; ++i) {
    if (rows_held[i] > 1)
      api.fail("variant " + std::to_string(i) + " has " + std::to_string(rows_held[i]) + " rows in case " +
               v.rows[i].case_id);
    if (row[i] != static_cast<std::int64_t>(v.row_of_variant[i]))
      api.fail("variant " + std::to_string(i) + ": row " + std::to_string(row[i]) + " outside its case's data");
  }
  v.index_chunks();
  return v;
}

// Which journal record holds each chunk (-1: none). Checks each record
// against the store, so a journal cannot put rows where they do not belong.
std::vector<long> apply_journal(const Journal& j, View& v) {
  std::vector<long> record_of_chunk(v.chunks.size(), -1);
  for (std::size_t r = 0; r < j.records().size(); ++r) {
    const RecordRef& ref = j.records()[r];
    if (ref.block >= v.layouts.size() || ref.chunk >= v.chunk_position[ref.block].size())
      throw StoreError(j.file().string() + ": a record of a chunk the store does not have");
    const std::size_t pos = v.chunk_position[ref.block][ref.chunk];
    const StoreChunk& c = v.chunks[pos];
    bool same = ref.variants.size() == c.variants.size();
    for (std::size_t k = 0; same && k < c.variants.size(); ++k) same = ref.variants[k].index == c.variants[k];
    if (!same) throw StoreError(j.file().string() + ": a record's variants are not those of its chunk");
    record_of_chunk[pos] = static_cast<long>(r);  // a later record of a chunk supersedes an earlier one
    for (const JournalVariant& jv : ref.variants) {
      v.status[jv.index] = jv.status;
      v.message[jv.index] = jv.message;
    }
  }
  return record_of_chunk;
}

void fsync_path(const fs::path& p, const std::string& what) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw StoreError(p.string() + ": cannot open " + what + " to sync it: " + io::errno_text(errno));
  const int r = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (r != 0 && err != EINVAL && err != EROFS) throw StoreError(p.string() + ": cannot sync " + what + ": " + io::errno_text(err));
}

// Renames `from` over `to` and makes the rename durable.
void rename_into_place(const fs::path& from, const fs::path& to) {
  fsync_path(from, "the new store");
  if (::rename(from.c_str(), to.c_str()) != 0) {
    const int err = errno;
    ::unlink(from.c_str());
    throw StoreError(to.string() + ": cannot rename " + from.string() + " into place: " + io::errno_text(err));
  }
  io::fsync_directory_best_effort(to);
}

// Refuses early, with the numbers, when the file system cannot hold `bytes`
// more: HDF5 meeting a full disk inside H5Fclose leaves the library in a
// state it cannot shut down from (1.10.8), so the store's own writes never
// start without room.
void check_room(const fs::path& file, std::uint64_t bytes) {
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  struct statvfs s {};
  if (::statvfs(dir.c_str(), &s) != 0) return;
  const std::uint64_t avail = static_cast<std::uint64_t>(s.f_bavail) * s.f_frsize;
  if (avail < bytes)
    throw StoreError(file.string() + ": No space left on device (needs " + std::to_string(bytes / 1000000 + 1) +
                     " MB, " + std::to_string(avail / 1000000) + " MB free); nothing was lost: free space and run "
                     "again with --resume");
}

// Builds an HDF5 file under `tmp` with `body`, then renames it over `file`.
template <class Body>
void build_and_rename(const Api& api, const fs::path& tmp, const fs::path& file, Body&& body) {
  ::unlink(tmp.c_str());
  {
    Id fid(api.id(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "creating " + tmp.string()),
           H5Fclose);
    try {
      body(fid.get());
    } catch (...) {
      fid.reset();
      ::unlink(tmp.c_str());
      throw;
    }
    if (fid.close() < 0) {
      const std::string why = io::h5::error_reason();
      ::unlink(tmp.c_str());
      api.fail("writing " + tmp.string() + " failed: " + why);
    }
  }
  rename_into_place(tmp, file);
}

std::uint64_t new_store_id() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ static_cast<std::uint64_t>(::getpid());
}

}  // namespace

std::size_t rows_per_chunk(std::size_t record_times, std::size_t rows) {
  const std::size_t fit = kChunkBytes / (sizeof(double) * std::max<std::size_t>(record_times, 1));
  return std::clamp<std::size_t>(std::min({fit, kMaxRowsPerChunk, rows}), 1, kMaxRowsPerChunk);
}

fs::path journal_path(const fs::path& store_file) { return store_file.string() + ".journal"; }

struct BatchStore::Impl {
  fs::path file;
  Api api{""};
  View view;
  std::optional<Journal> journal;
  std::vector<long> record_of_chunk;
};

BatchStore::BatchStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BatchStore::BatchStore(BatchStore&&) noexcept = default;
BatchStore& BatchStore::operator=(BatchStore&&) noexcept = default;
BatchStore::~BatchStore() = default;

BatchStore BatchStore::create(const fs::path& file, const StoreHeader& h, const std::vector<VariantRow>& variants,
                              const std::vector<CaseLayout>& cases) {
  auto impl = std::make_unique<Impl>();
  impl->file = file;
  impl->api = Api(file.string());
  for (std::size_t i = 0; i < variants.size(); ++i)
    if (variants[i].deltas.size() != h.dispersion_parameters.size())
      impl->api.fail("variant " + std::to_string(i) + " has " + std::to_string(variants[i].deltas.size()) +
                     " deltas for " + std::to_string(h.dispersion_parameters.size()) + " dispersion parameters");
  try {
    impl->view = view_of(h, variants, cases);
  } catch (const StoreError& e) {
    impl->api.fail(e.what());
  }
  impl->view.store_id = new_store_id();
  // The journal first: a store that has its name always has its journal.
  impl->journal.emplace(Journal::create(journal_path(file), impl->view.store_id));
  fault_point("journal-created");
  build_and_rename(impl->api, file.string() + ".creating", file,
                   [&](hid_t fid) { write_layout(impl->api, fid, impl->view, false); });
  impl->record_of_chunk.assign(impl->view.chunks.size(), -1);
  return BatchStore(std::move(impl));
}

bool BatchStore::is_complete(const fs::path& file) {
  const Api api(file.string());
  Id fid = open_store(api, file, H5F_ACC_RDONLY);
  return read_number_attribute<std::uint8_t>(api, fid.get(), "complete", H5T_NATIVE_UINT8) == 1;
}

BatchStore BatchStore::open_for_resume(const fs::path& file, const std::string& spec_toml) {
  auto impl = std::make_unique<Impl>();
  impl->file = file;
  impl->api = Api(file.string());
  {
    Id fid = open_store(impl->api, file, H5F_ACC_RDONLY);
    impl->view = read_view(impl->api, fid.get());
  }
  if (impl->view.complete) impl->api.fail("the store is already complete; nothing to resume");
  if (impl->view.header.spec_toml != spec_toml)
    impl->api.fail("the store was made from a different spec; --resume needs the same spec file");
  // A store whose journal is gone has nothing stored: every variant runs again.
  impl->journal.emplace(fs::exists(journal_path(file)) ? Journal::open(journal_path(file), impl->view.store_id, true)
                                                       : Journal::create(journal_path(file), impl->view.store_id));
  impl->record_of_chunk = apply_journal(*impl->journal, impl->view);
  ::unlink((file.string() + ".assembling").c_str());  // a finalize() that a kill interrupted
  return BatchStore(std::move(impl));
}

const fs::path& BatchStore::file() const { return impl_->file; }
std::vector<VariantStatus> BatchStore::statuses() const { return impl_->view.status; }
const std::vector<StoreChunk>& BatchStore::chunks() const { return impl_->view.chunks; }

std::vector<std::size_t> BatchStore::pending_chunks() const {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < impl_->view.chunks.size(); ++c)
    if (impl_->record_of_chunk[c] < 0) out.push_back(c);
  return out;
}

std::vector<unsigned char> BatchStore::encode_chunk(std::size_t chunk, const std::vector<VariantOutcome>& outcomes) const {
  const View& v = impl_->view;
  if (chunk >= v.chunks.size()) impl_->api.fail("chunk " + std::to_string(chunk) + " out of range");
  const StoreChunk& c = v.chunks[chunk];
  if (outcomes.size() != c.variants.size())
    impl_->api.fail("chunk " + std::to_string(chunk) + ": " + std::to_string(outcomes.size()) + " outcomes for " +
                    std::to_string(c.variants.size()) + " variants");
  const CaseLayout& layout = v.layouts[c.block];
  const std::size_t T = layout.time_s.size(), V = v.rows_per_chunk[c.block];
  ChunkRecord rec;
  rec.block = static_cast<std::uint32_t>(c.block);
  rec.chunk = c.index;
  for (std::size_t j = 0; j < outcomes.size(); ++j) {
    if (outcomes[j].status == VariantStatus::Pending) impl_->api.fail("a pending outcome cannot be stored");
    rec.variants.push_back({c.variants[j], outcomes[j].status, outcomes[j].message});
  }
  // A full chunk, padding rows included: HDF5 stores edge chunks whole.
  std::vector<double> values(V * T);
  for (std::size_t k = 0; k < layout.signals.size(); ++k) {
    std::fill(values.begin(), values.end(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j = 0; j < outcomes.size(); ++j) {
      const TimeHistory* h = outcomes[j].history;
      const long col = h ? h->find(layout.signals[k]) : -1;
      if (col < 0) continue;
      const auto& x = h->columns[static_cast<std::size_t>(col)];
      const std::size_t stride = layout.record_stride;
      for (std::size_t t = 0; t < T && t * stride < x.size(); ++t) values[j * T + t] = x[t * stride];
    }
    rec.signal_chunks.push_back(codec::shuffle_deflate(values.data(), values.size()));
  }
  return encode_record(rec);
}

void BatchStore::commit_chunk(std::size_t chunk, const std::vector<unsigned char>& encoded) {
  Impl& m = *impl_;
  if (chunk >= m.view.chunks.size()) m.api.fail("chunk " + std::to_string(chunk) + " out of range");
  m.journal->append(encoded);
  const RecordRef& ref = m.journal->records().back();
  if (ref.block != m.view.chunks[chunk].block || ref.chunk != m.view.chunks[chunk].index)
    m.api.fail("an encoded chunk committed as another chunk");
  m.record_of_chunk[chunk] = static_cast<long>(m.journal->records().size() - 1);
  for (const JournalVariant& jv : ref.variants) {
    m.view.status[jv.index] = jv.status;
    m.view.message[jv.index] = jv.message;
  }
}

void BatchStore::finalize(const std::function<RunAttributes()>& run,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  Impl& m = *impl_;
  std::uint64_t bytes = 1 << 20;
  for (const RecordRef& r : m.journal->records()) bytes += r.size;
  for (const std::string& s : m.view.message) bytes += s.size() + 64;
  check_room(m.file, bytes + bytes / 8);
  const fs::path assembling = m.file.string() + ".assembling";
  build_and_rename(m.api, assembling, m.file, [&](hid_t fid) {
    write_layout(m.api, fid, m.view, true);
    std::size_t written = 0;
    for (std::size_t b = 0; b < m.view.layouts.size(); ++b) {
      const CaseLayout& c = m.view.layouts[b];
      Id sg = m.api.open_group(fid, "results/cases/" + c.case_id + "/signals");
      std::vector<Id> ds;
      for (const std::string& s : c.signals) ds.push_back(m.api.open_dataset(sg.get(), s));
      for (std::size_t pos : m.view.chunk_position[b]) {
        if (progress) progress(written, m.view.chunks.size());
        if (written++ == m.view.chunks.size() / 2) fault_point("assembling");
        const long rec = m.record_of_chunk[pos];
        if (rec < 0) continue;  // not run (a stopped batch): the fill value, NaN
        const ChunkRecord r = m.journal->read(m.journal->records()[static_cast<std::size_t>(rec)]);
        if (r.signal_chunks.size() != ds.size()) m.api.fail("a journal record of case " + c.case_id + " lacks signals");
        const hsize_t offset[2] = {m.view.chunks[pos].index * m.view.rows_per_chunk[b], 0};
        for (std::size_t k = 0; k < ds.size(); ++k)
          m.api.ok(H5Dwrite_chunk(ds[k].get(), H5P_DEFAULT, 0, offset, r.signal_chunks[k].size(),
                                  r.signal_chunks[k].data()),
                   "writing " + c.signals[k]);
      }
    }
    if (progress) progress(m.view.chunks.size(), m.view.chunks.size());
    // The bulk of the data to disk now, while the caller may still be busy:
    // what is left for the end is the metadata.
    m.api.ok(H5Fflush(fid, H5F_SCOPE_GLOBAL), "flushing " + assembling.string());
    fsync_path(assembling, "the new store");
    const RunAttributes r = run();
    Id run_group = m.api.group(fid, "run");
    write_number_attribute(m.api, run_group.get(), "threads", H5T_NATIVE_INT32, static_cast<std::int32_t>(r.threads));
    write_number_attribute(m.api, run_group.get(), "wall_time_s", H5T_NATIVE_DOUBLE, r.wall_time_s);
    write_string_attribute(m.api, run_group.get(), "host", r.host);
    write_number_attribute(m.api, run_group.get(), "variants_run_this_time", H5T_NATIVE_UINT64, r.variants_run_this_time);
  });
  // The finished store is in place: the journal is now a stale copy.
  fault_point("renamed");
  const fs::path journal = m.journal->file();
  m.journal.reset();
  ::unlink(journal.c_str());
}

BatchStore BatchStore::create_shard(const fs::path& shard) const {
  const View& v = impl_->view;
  return create(shard, v.header, v.rows, v.layouts);
}

std::size_t BatchStore::absorb(const fs::path& shard) {
  Impl& m = *impl_;
  const Api sa(shard.string());
  View sv;
  {
    Id sf(sa.id(H5Fopen(shard.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "opening the shard (delete it to rerun its variants)"),
          H5Fclose);
    if (H5Aexists(sf.get(), "format") <= 0 || read_string_attribute(sa, sf.get(), "format") != kFormat)
      sa.fail("not a sixdof batch store");
    sv = read_view(sa, sf.get());
  }
  if (sv.header.spec_toml != m.view.header.spec_toml)
    sa.fail("a shard of another batch: its spec differs from " + m.file.string() + "'s");
  bool same = sv.rows.size() == m.view.rows.size() && sv.layouts.size() == m.view.layouts.size() &&
              sv.rows_per_chunk == m.view.rows_per_chunk;
  for (std::size_t b = 0; same && b < sv.layouts.size(); ++b)
    same = sv.layouts[b].case_id == m.view.layouts[b].case_id && sv.layouts[b].signals == m.view.layouts[b].signals &&
           sv.layouts[b].time_s.size() == m.view.layouts[b].time_s.size();
  if (!same) sa.fail("has another shape (variants, cases, signals or chunks) than " + m.file.string());
  if (!fs::exists(journal_path(shard))) return 0;
  const Journal sj = Journal::open(journal_path(shard), sv.store_id, false);
  apply_journal(sj, sv);  // checks every record against the shard's layout, which is this store's
  std::size_t taken = 0;
  for (const RecordRef& ref : sj.records()) {
    const std::size_t pos = m.view.chunk_position[ref.block][ref.chunk];
    if (m.record_of_chunk[pos] >= 0) continue;
    commit_chunk(pos, sj.read_raw(ref));  // the record as the rank wrote it: no decompression
    taken += ref.variants.size();
  }
  // Durable before the caller removes the shard (a power loss then loses nothing).
  m.journal->sync();
  return taken;
}

// ------------------------------------------------------------------ reading

struct StoreReader::Impl {
  explicit Impl(const fs::path& file) : api(file.string()) {}
  Api api;
  Id fid;
  View view;
  std::optional<Journal> journal;
  std::vector<long> record_of_chunk;
  // Finished stores: whether the chunks are exactly shuffle + deflate, so
  // that they are read raw (H5Dread_chunk) and decoded here, in parallel.
  std::vector<bool> raw_chunks_of_block;
  std::vector<std::vector<Id>> signal_ds;  // per block, opened once
  mutable std::mutex hdf5;  // the HDF5 library is not thread-safe here

  std::size_t block_or_fail(const std::string& case_id) const {
    const std::size_t b = view.block_of(case_id);
    if (b == view.layouts.size()) api.fail("no case " + case_id + " in the store");
    return b;
  }
  std::size_t signal_or_fail(std::size_t b, const std::string& signal) const {
    const auto& s = view.layouts[b].signals;
    const auto it = std::find(s.begin(), s.end(), signal);
    if (it == s.end()) api.fail("case " + view.layouts[b].case_id + " has no signal " + signal);
    return static_cast<std::size_t>(it - s.begin());
  }

  // Chunk ci of signal k of block b, decoded: V x T values (NaN if not stored).
  void chunk_values(std::size_t b, std::size_t k, std::size_t ci, std::vector<double>& out) const {
    const std::size_t V = view.rows_per_chunk[b], T = view.layouts[b].time_s.size();
    out.assign(V * T, std::numeric_limits<double>::quiet_NaN());
    std::vector<unsigned char> bytes;
    const std::string& name = view.layouts[b].signals[k];
    if (!view.complete) {
      const long rec = record_of_chunk[view.chunk_position[b][ci]];
      if (rec < 0) return;
      bytes = journal->read_signal(journal->records()[static_cast<std::size_t>(rec)], k);
    } else if (raw_chunks_of_block[b]) {
      std::lock_guard lock(hdf5);
      const hsize_t offset[2] = {ci * V, 0};
      hsize_t size = 0;
      // An unallocated chunk (nothing was stored there) reads as the fill value.
      if (H5Dget_chunk_storage_size(signal_ds[b][k].get(), offset, &size) < 0 || size == 0) {
        H5Eclear2(H5E_DEFAULT);
        return;
      }
      bytes.resize(size);
      std::uint32_t mask = 0;
      api.ok(H5Dread_chunk(signal_ds[b][k].get(), H5P_DEFAULT, offset, &mask, bytes.data()), "reading " + name);
      if (mask != 0) api.fail(name + ": a chunk stored with filters skipped");
    } else {
      std::lock_guard lock(hdf5);
      const std::size_t rows = view.variant_of_row[b].size(), first = ci * V, n = std::min(V, rows - first);
      Id fs = api.space(signal_ds[b][k].get(), name);
      const hsize_t start[2] = {first, 0}, count[2] = {n, T};
      api.ok(H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "selection");
      Id ms(api.id(H5Screate_simple(2, count, nullptr), "dataspace"), H5Sclose);
      api.ok(H5Dread(signal_ds[b][k].get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, out.data()),
             "reading " + name);
      return;
    }
    try {
      codec::inflate_unshuffle(bytes.data(), bytes.size(), out.data(), out.size());
    } catch (const std::exception& e) {
      api.fail(name + " of case " + view.layouts[b].case_id + ": " + e.what());
    }
  }

  // Rows [first, first + count) x all T of one signal, row-major.
  void rows(std::size_t b, std::size_t k, std::size_t first, std::size_t count, double* out) const {
    const std::size_t V = view.rows_per_chunk[b], T = view.layouts[b].time_s.size();
    std::vector<double> chunk;
    for (std::size_t ci = first / V; ci * V < first + count; ++ci) {
      chunk_values(b, k, ci, chunk);
      for (std::size_t row = std::max(first, ci * V); row < std::min(first + count, (ci + 1) * V); ++row)
        std::copy_n(chunk.data() + (row - ci * V) * T, T, out + (row - first) * T);
    }
  }
};

StoreReader::StoreReader(const fs::path& file) : impl_(std::make_unique<Impl>(file)) {
  Impl& m = *impl_;
  m.fid = open_store(m.api, file, H5F_ACC_RDONLY);
  m.view = read_view(m.api, m.fid.get());
  // An unfinished store always has its journal (create() makes it first),
  // but for the instant of finalize() between the finished file's rename
  // over this one and the journal's removal: a reader that opened the
  // store before the rename and looks for the journal after it would see
  // nothing stored. It reads the finished store instead.
  if (!m.view.complete && !fs::exists(journal_path(file))) {
    m.fid = open_store(m.api, file, H5F_ACC_RDONLY);
    m.view = read_view(m.api, m.fid.get());
  }
  m.record_of_chunk.assign(m.view.chunks.size(), -1);
  if (!m.view.complete && fs::exists(journal_path(file))) {
    m.journal.emplace(Journal::open(journal_path(file), m.view.store_id, false));
    m.record_of_chunk = apply_journal(*m.journal, m.view);
  }
  for (const CaseLayout& c : m.view.layouts) {
    Id sg = m.api.open_group(m.fid.get(), "results/cases/" + c.case_id + "/signals");
    std::vector<Id> ds;
    bool raw = true;
    for (const std::string& s : c.signals) {
      ds.push_back(m.api.open_dataset(sg.get(), s));
      Id dcpl(m.api.id(H5Dget_create_plist(ds.back().get()), "dataset properties"), H5Pclose);
      unsigned flags = 0, level = 0;
      std::size_t n = 1;
      char name[32];
      raw = raw && H5Pget_nfilters(dcpl.get()) == 2 &&
            H5Pget_filter2(dcpl.get(), 0, &flags, &n, &level, sizeof name, name, nullptr) == H5Z_FILTER_SHUFFLE;
      n = 1;
      raw = raw && H5Pget_filter2(dcpl.get(), 1, &flags, &n, &level, sizeof name, name, nullptr) == H5Z_FILTER_DEFLATE;
    }
    m.signal_ds.push_back(std::move(ds));
    m.raw_chunks_of_block.push_back(raw);
  }
}
StoreReader::~StoreReader() = default;
StoreReader::StoreReader(StoreReader&&) noexcept = default;

bool StoreReader::complete() const { return impl_->view.complete; }
const std::string& StoreReader::spec_toml() const { return impl_->view.header.spec_toml; }
std::vector<std::string> StoreReader::dispersion_parameters() const { return impl_->view.header.dispersion_parameters; }

std::vector<StoredVariant> StoreReader::variants() const {
  const View& v = impl_->view;
  std::vector<StoredVariant> out(v.rows.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v.rows[i], v.status[i], v.message[i]};
  return out;
}

std::vector<std::string> StoreReader::case_ids() const {
  std::vector<std::string> ids;
  for (const CaseLayout& c : impl_->view.layouts) ids.push_back(c.case_id);
  return ids;
}

CaseRows StoreReader::case_rows(const std::string& case_id) const {
  const std::size_t b = impl_->block_or_fail(case_id);
  return {impl_->view.layouts[b], impl_->view.variant_of_row[b]};
}

std::vector<double> StoreReader::signal(const std::string& case_id, const std::string& signal) const {
  const std::size_t b = impl_->block_or_fail(case_id), k = impl_->signal_or_fail(b, signal);
  const std::size_t rows = impl_->view.variant_of_row[b].size(), T = impl_->view.layouts[b].time_s.size();
  std::vector<double> out(rows * T);
  impl_->rows(b, k, 0, rows, out.data());
  return out;
}

std::vector<double> StoreReader::signal_columns(const std::string& case_id, const std::string& signal, std::size_t t0,
                                                std::size_t t1) const {
  const std::size_t b = impl_->block_or_fail(case_id), k = impl_->signal_or_fail(b, signal);
  const std::size_t rows = impl_->view.variant_of_row[b].size(), T = impl_->view.layouts[b].time_s.size();
  const std::size_t V = impl_->view.rows_per_chunk[b];
  if (t0 > t1 || t1 > T)
    impl_->api.fail("case " + case_id + ": records [" + std::to_string(t0) + ", " + std::to_string(t1) + ") of " +
                    std::to_string(T));
  std::vector<double> out((t1 - t0) * rows), chunk;
  for (std::size_t ci = 0; ci * V < rows; ++ci) {
    impl_->chunk_values(b, k, ci, chunk);
    for (std::size_t r = ci * V; r < std::min(rows, (ci + 1) * V); ++r)
      for (std::size_t t = t0; t < t1; ++t) out[(t - t0) * rows + r] = chunk[(r - ci * V) * T + t];
  }
  return out;
}

std::vector<std::vector<double>> StoreReader::column(const std::string& case_id, const std::vector<std::string>& signals,
                                                     std::size_t t) const {
  std::vector<std::vector<double>> out;
  for (const std::string& s : signals) out.push_back(signal_columns(case_id, s, t, t + 1));
  return out;
}

TimeHistory StoreReader::history(std::size_t variant) const {
  const View& v = impl_->view;
  if (variant >= v.rows.size())
    impl_->api.fail("no variant " + std::to_string(variant) + " (the store has " + std::to_string(v.rows.size()) + ")");
  if (v.status[variant] == VariantStatus::Pending)
    impl_->api.fail("variant " + std::to_string(variant) + " has not run");
  const std::size_t b = v.block_of_variant[variant], row = v.row_of_variant[variant];
  const CaseLayout& c = v.layouts[b];
  const std::size_t T = c.time_s.size();
  TimeHistory h;
  h.names = c.signals;
  h.units = c.units;
  for (std::size_t k = 0; k < c.signals.size(); ++k) {
    h.columns.emplace_back(T);
    impl_->rows(b, k, row, 1, h.columns.back().data());
  }
  // Rows past a failure are NaN: the history ends at the last recorded sample.
  std::size_t n = 0;
  for (std::size_t t = 0; t < T; ++t)
    for (const auto& col : h.columns)
      if (!std::isnan(col[t])) n = t + 1;
  h.time_s.assign(c.time_s.begin(), c.time_s.begin() + static_cast<long>(n));
  for (auto& col : h.columns) col.resize(n);
  return h;
}

std::vector<std::string> read_dispersion_parameters(const fs::path& file) {
  return StoreReader(file).dispersion_parameters();
}
std::vector<StoredVariant> read_variants(const fs::path& file) { return StoreReader(file).variants(); }
std::vector<std::string> read_case_ids(const fs::path& file) { return StoreReader(file).case_ids(); }
TimeHistory read_variant_history(const fs::path& file, std::size_t variant) {
  return StoreReader(file).history(variant);
}

CaseData read_case_data(const fs::path& file, const std::string& case_id) {
  const StoreReader r(file);
  CaseRows rows = r.case_rows(case_id);
  CaseData d{std::move(rows.layout), std::move(rows.variant_of_row), {}};
  for (const std::string& s : d.layout.signals) d.values.push_back(r.signal(case_id, s));
  return d;
}

bool results_equal(const fs::path& a, const fs::path& b, std::string* difference) {
  const Api api_a(a.string()), api_b(b.string());
  Id fa = open_store(api_a, a, H5F_ACC_RDONLY), fb = open_store(api_b, b, H5F_ACC_RDONLY);
  auto differ = [&](const std::string& what) {
    if (difference) *difference = what;
    return false;
  };
  // The data of an unfinished store are in its journal, not under /results.
  for (const auto& [api, fid] : {std::pair{&api_a, fa.get()}, std::pair{&api_b, fb.get()}})
    if (read_number_attribute<std::uint8_t>(*api, fid, "complete", H5T_NATIVE_UINT8) != 1)
      return differ(api->file + ": not a finished store");
  std::function<bool(hid_t, hid_t, const std::string&)> same = [&](hid_t ga, hid_t gb, const std::string& path) {
    const auto na = link_names(api_a, ga), nb = link_names(api_b, gb);
    if (na != nb) return differ(path + ": different members");
    for (const std::string& n : na) {
      if (is_group(ga, n)) {
        Id sa = api_a.open_group(ga, n), sb = api_b.open_group(gb, n);
        if (!same(sa.get(), sb.get(), path + "/" + n)) return false;
        continue;
      }
      Id da = api_a.open_dataset(ga, n), db = api_b.open_dataset(gb, n);
      Id ta(H5Dget_type(da.get()), H5Tclose), tb(H5Dget_type(db.get()), H5Tclose);
      const std::size_t pa = element_count(api_a, da.get(), n), pb = element_count(api_b, db.get(), n);
      if (H5Tequal(ta.get(), tb.get()) <= 0 || pa != pb) return differ(path + "/" + n + ": different type or shape");
      if (H5Tget_class(ta.get()) == H5T_STRING) {
        if (read_strings(api_a, ga, n) != read_strings(api_b, gb, n)) return differ(path + "/" + n + ": different text");
        continue;
      }
      const std::size_t bytes = pa * H5Tget_size(ta.get());
      std::vector<unsigned char> ba(bytes), bb(bytes);
      if (bytes) {
        api_a.ok(H5Dread(da.get(), ta.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ba.data()), "reading " + n);
        api_b.ok(H5Dread(db.get(), tb.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bb.data()), "reading " + n);
      }
      if (ba != bb) return differ(path + "/" + n + ": different values");
    }
    return true;
  };
  Id ra = api_a.open_group(fa.get(), "results"), rb = api_b.open_group(fb.get(), "results");
  return same(ra.get(), rb.get(), "/results");
}

const char* to_string(VariantStatus s) {
  return s == VariantStatus::Ok ? "ok" : s == VariantStatus::Failed ? "failed" : "pending";
}

}  // namespace sixdof::batch
