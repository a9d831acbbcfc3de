#include "batch/batch_store.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>

#include "outputs/nesc_csv_writer.hpp"

namespace sixdof::batch {
namespace {

constexpr const char* kFormat = "sixdof-batch-1";
constexpr std::size_t kIdLen = 48, kNameLen = 64, kMessageLen = 512;

// Owns one HDF5 identifier.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
    return *this;
  }
  ~Id() { reset(); }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Error reporting: every failure names the file and the operation.
struct Api {
  std::string file;
  Api(std::string f) : file(std::move(f)) { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
  [[noreturn]] void fail(const std::string& what) const { throw StoreError(file + ": " + what); }
  hid_t id(hid_t v, const std::string& what) const {
    if (v < 0) fail(what + " failed (HDF5)");
    return v;
  }
  void ok(herr_t v, const std::string& what) const {
    if (v < 0) fail(what + " failed (HDF5)");
  }
  Id group(hid_t parent, const std::string& name) const {
    return {id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "creating group " + name),
            H5Gclose};
  }
  Id open_group(hid_t parent, const std::string& name) const {
    return {id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "opening group " + name), H5Gclose};
  }
  Id open_dataset(hid_t parent, const std::string& name) const {
    return {id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "opening dataset " + name), H5Dclose};
  }
};

Id fixed_string_type(const Api& api, std::size_t n) {
  Id t(api.id(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  api.ok(H5Tset_size(t.get(), n), "string size");
  api.ok(H5Tset_strpad(t.get(), H5T_STR_NULLPAD), "string padding");
  return t;
}

void write_string_attribute(const Api& api, hid_t obj, const std::string& name, const std::string& value) {
  Id type(api.id(H5Tcopy(H5T_C_S1), "attribute type"), H5Tclose);
  api.ok(H5Tset_size(type.get(), H5T_VARIABLE), "attribute type");
  api.ok(H5Tset_cset(type.get(), H5T_CSET_UTF8), "attribute type");
  Id space(api.id(H5Screate(H5S_SCALAR), "attribute space"), H5Sclose);
  Id attr(api.id(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 "creating attribute " + name),
          H5Aclose);
  const char* p = value.c_str();
  api.ok(H5Awrite(attr.get(), type.get(), &p), "writing attribute " + name);
}

std::string read_string_attribute(const Api& api, hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) api.fail("missing attribute " + name);
  Id attr(api.id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "opening attribute " + name), H5Aclose);
  Id type(api.id(H5Aget_type(attr.get()), "attribute type"), H5Tclose);
  if (H5Tis_variable_str(type.get()) <= 0) api.fail("attribute " + name + " is not a variable-length string");
  Id mem(api.id(H5Tcopy(H5T_C_S1), "attribute type"), H5Tclose);
  api.ok(H5Tset_size(mem.get(), H5T_VARIABLE), "attribute type");
  api.ok(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), "attribute type");
  char* p = nullptr;
  api.ok(H5Aread(attr.get(), mem.get(), &p), "reading attribute " + name);
  std::string v = p ? p : "";
  H5free_memory(p);
  return v;
}

// Opens a store for reading and checks that it is one in this format: a
// store of another format (an older sixdof, another tool) is refused by name
// rather than read by guesswork.
Id open_store(const Api& api, const std::filesystem::path& file, unsigned flags) {
  Id fid(api.id(H5Fopen(file.c_str(), flags, H5P_DEFAULT), "opening the store (not an HDF5 file, or damaged)"),
         H5Fclose);
  if (H5Aexists(fid.get(), "format") <= 0)
    api.fail("no 'format' attribute: not a sixdof batch store, or one from a version before " + std::string(kFormat));
  const std::string format = read_string_attribute(api, fid.get(), "format");
  if (format != kFormat)
    api.fail("store format '" + format + "', this sixdof reads '" + kFormat + "' (re-run the batch with this version)");
  return fid;
}

// A contiguous dataset allocated (and filled) at creation: later writes of
// raw data never touch the file's metadata.
Id create_preallocated(const Api& api, hid_t parent, const std::string& name, hid_t type,
                       std::vector<hsize_t> dims, const void* fill) {
  Id space(api.id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "dataspace " + name),
           H5Sclose);
  Id dcpl(api.id(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
  api.ok(H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS), "layout");
  api.ok(H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY), "allocation time");
  if (fill) {
    api.ok(H5Pset_fill_value(dcpl.get(), type, fill), "fill value");
    api.ok(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_ALLOC), "fill time");
  } else {
    // Rows are only read once their status says they were written in full.
    api.ok(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), "fill time");
  }
  return {api.id(H5Dcreate2(parent, name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                 "creating dataset " + name),
          H5Dclose};
}

template <class T>
void write_whole(const Api& api, hid_t dset, hid_t mem_type, const std::vector<T>& v, const std::string& what) {
  if (!v.empty()) api.ok(H5Dwrite(dset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "writing " + what);
}

std::vector<char> pack_strings(const std::vector<std::string>& v, std::size_t n, const Api& api, const char* what) {
  std::vector<char> buf(v.size() * n, '\0');
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].size() > n) api.fail(std::string(what) + " '" + v[i] + "' longer than " + std::to_string(n) + " bytes");
    std::memcpy(buf.data() + i * n, v[i].data(), v[i].size());
  }
  return buf;
}

// Writes element `index` of a 1-D dataset.
void write_element(const Api& api, hid_t dset, hid_t mem_type, std::size_t index, const void* value,
                   const std::string& what) {
  Id fspace(api.id(H5Dget_space(dset), "dataspace"), H5Sclose);
  const hsize_t start = index, count = 1;
  api.ok(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr), "selection");
  Id mspace(api.id(H5Screate_simple(1, &count, nullptr), "dataspace"), H5Sclose);
  api.ok(H5Dwrite(dset, mem_type, mspace.get(), fspace.get(), H5P_DEFAULT, value), "writing " + what);
}

std::vector<std::string> read_strings(const Api& api, hid_t parent, const std::string& name) {
  Id d = api.open_dataset(parent, name);
  Id type(api.id(H5Dget_type(d.get()), "type"), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    api.fail("dataset " + name + " is not of fixed-length strings");
  const std::size_t n = H5Tget_size(type.get());
  Id space(api.id(H5Dget_space(d.get()), "space"), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  std::vector<char> buf(static_cast<std::size_t>(count) * n);
  if (count > 0) api.ok(H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "reading " + name);
  std::vector<std::string> out(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char* p = buf.data() + i * n;
    out[i].assign(p, strnlen(p, n));
  }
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
  Id space(api.id(H5Dget_space(d.get()), "space"), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  std::vector<T> out(static_cast<std::size_t>(count));
  if (count > 0) api.ok(H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "reading " + name);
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

void copy_attributes(const Api& api, hid_t src, hid_t dst) {
  std::vector<std::string> names;
  auto cb = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  api.ok(H5Aiterate2(src, H5_INDEX_NAME, H5_ITER_INC, nullptr, cb, &names), "listing attributes");
  for (const std::string& name : names) {
    Id a(api.id(H5Aopen(src, name.c_str(), H5P_DEFAULT), "opening attribute " + name), H5Aclose);
    Id type(api.id(H5Aget_type(a.get()), "attribute type"), H5Tclose);
    Id space(api.id(H5Aget_space(a.get()), "attribute space"), H5Sclose);
    if (H5Tis_variable_str(type.get()) > 0) {
      write_string_attribute(api, dst, name, read_string_attribute(api, src, name));
      continue;
    }
    const std::size_t bytes =
        H5Tget_size(type.get()) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
    std::vector<unsigned char> buf(bytes);
    api.ok(H5Aread(a.get(), type.get(), buf.data()), "reading attribute " + name);
    Id b(api.id(H5Acreate2(dst, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                "creating attribute " + name),
         H5Aclose);
    api.ok(H5Awrite(b.get(), type.get(), buf.data()), "writing attribute " + name);
  }
}

// Recursive copy of a group; datasets become chunked and compressed.
void copy_compressed(const Api& api, hid_t src, hid_t dst) {
  copy_attributes(api, src, dst);
  for (const std::string& name : link_names(api, src)) {
    if (is_group(src, name)) {
      Id s = api.open_group(src, name);
      Id d = api.group(dst, name);
      copy_compressed(api, s.get(), d.get());
      continue;
    }
    Id sd = api.open_dataset(src, name);
    Id type(api.id(H5Dget_type(sd.get()), "type"), H5Tclose);
    Id space(api.id(H5Dget_space(sd.get()), "space"), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    const std::size_t points = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
    std::vector<unsigned char> buf(points * H5Tget_size(type.get()));
    if (points) api.ok(H5Dread(sd.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "reading " + name);
    Id dcpl(api.id(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
    if (points > 0 && rank >= 1) {
      std::vector<hsize_t> chunk = dims;
      chunk[0] = std::min<hsize_t>(dims[0], rank == 1 ? 65536 : 64);
      api.ok(H5Pset_chunk(dcpl.get(), rank, chunk.data()), "chunking");
      api.ok(H5Pset_shuffle(dcpl.get()), "shuffle filter");
      // Level 1: after the shuffle filter most of the gain is there (measured
      // 2.3x vs 2.5x at level 4 on case-9 histories) at a fraction of the time.
      api.ok(H5Pset_deflate(dcpl.get(), 1), "deflate filter");
    }
    Id dd(api.id(H5Dcreate2(dst, name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                 "creating " + name),
          H5Dclose);
    if (points) api.ok(H5Dwrite(dd.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "writing " + name);
    copy_attributes(api, sd.get(), dd.get());
  }
}

std::vector<StoredVariant> read_variants_of(const Api& api, hid_t fid);

}  // namespace

struct BatchStore::Impl {
  std::filesystem::path file;
  Api api{""};
  Id fid;
  Id status_ds, message_ds;
  Id message_type;
  // Per variant: its case block's signal datasets and its row in them.
  struct Block {
    std::vector<Id> signals;
    std::size_t times = 0;
  };
  std::vector<Block> blocks;
  std::map<std::string, std::size_t> block_of_case;
  std::vector<std::size_t> block_of_variant, row_of_variant;
  std::vector<std::string> case_of_block;
  std::vector<std::vector<std::string>> signals_of_block;

  void open_datasets() {
    Id results = api.open_group(fid.get(), "results");
    Id variants = api.open_group(results.get(), "variants");
    status_ds = api.open_dataset(variants.get(), "status");
    message_ds = api.open_dataset(variants.get(), "message");
    message_type = fixed_string_type(api, kMessageLen);
    const std::vector<std::string> cases = read_strings(api, variants.get(), "case");
    const auto rows = read_numbers<std::int64_t>(api, variants.get(), "row", H5T_NATIVE_INT64);
    Id cases_g = api.open_group(results.get(), "cases");
    for (const std::string& c : link_names(api, cases_g.get())) {
      Id cg = api.open_group(cases_g.get(), c);
      Id sg = api.open_group(cg.get(), "signals");
      Block b;
      b.times = read_numbers<double>(api, cg.get(), "time", H5T_NATIVE_DOUBLE).size();
      std::vector<std::string> names;
      for (const std::string& s : link_names(api, sg.get())) {
        b.signals.push_back(api.open_dataset(sg.get(), s));
        names.push_back(s);
      }
      block_of_case[c] = blocks.size();
      case_of_block.push_back(c);
      signals_of_block.push_back(std::move(names));
      blocks.push_back(std::move(b));
    }
    if (rows.size() != cases.size()) api.fail("results/variants: 'row' and 'case' differ in length");
    const auto statuses = read_numbers<std::int32_t>(api, variants.get(), "status", H5T_NATIVE_INT32);
    if (statuses.size() != cases.size()) api.fail("results/variants: 'status' and 'case' differ in length");
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const auto it = block_of_case.find(cases[i]);
      if (it == block_of_case.end()) api.fail("variant " + std::to_string(i) + " names case " + cases[i] + " without data");
      block_of_variant.push_back(it->second);
      row_of_variant.push_back(static_cast<std::size_t>(rows[i]));
    }
    // Every signal dataset is [rows of its case x times]; every row in range.
    std::vector<hsize_t> rows_of_block(blocks.size(), 0);
    for (std::size_t b = 0; b < blocks.size(); ++b)
      for (std::size_t k = 0; k < blocks[b].signals.size(); ++k) {
        Id space(api.id(H5Dget_space(blocks[b].signals[k].get()), "space"), H5Sclose);
        hsize_t dims[2] = {0, 0};
        if (H5Sget_simple_extent_ndims(space.get()) != 2) api.fail("signal " + signals_of_block[b][k] + " of case " + case_of_block[b] + " is not 2-D");
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        if (dims[1] != blocks[b].times || (k > 0 && dims[0] != rows_of_block[b]))
          api.fail("signal " + signals_of_block[b][k] + " of case " + case_of_block[b] + " has the wrong shape");
        rows_of_block[b] = dims[0];
      }
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (rows[i] < 0 || static_cast<hsize_t>(rows[i]) >= rows_of_block[block_of_variant[i]])
        api.fail("variant " + std::to_string(i) + ": row " + std::to_string(rows[i]) + " outside its case's data");
  }
};

BatchStore::BatchStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BatchStore::BatchStore(BatchStore&&) noexcept = default;
BatchStore& BatchStore::operator=(BatchStore&&) noexcept = default;
BatchStore::~BatchStore() = default;

BatchStore BatchStore::create(const std::filesystem::path& file, const StoreHeader& h,
                              const std::vector<VariantRow>& variants, const std::vector<CaseLayout>& cases) {
  auto impl = std::make_unique<Impl>();
  impl->file = file;
  impl->api = Api(file.string());
  const Api& api = impl->api;
  {
    Id fcpl(api.id(H5Pcreate(H5P_FILE_CREATE), "file properties"), H5Pclose);
    Id fid(api.id(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), "creating the store"), H5Fclose);
    write_string_attribute(api, fid.get(), "format", kFormat);
    write_string_attribute(api, fid.get(), "sixdof_version", h.sixdof_version);
    write_string_attribute(api, fid.get(), "git_revision", h.git_revision);
    write_string_attribute(api, fid.get(), "spec_name", h.spec_name);
    write_string_attribute(api, fid.get(), "spec_toml", h.spec_toml);
    write_string_attribute(api, fid.get(), "master_seed", std::to_string(h.master_seed));
    write_string_attribute(api, fid.get(), "complete", "no");
    Id results = api.group(fid.get(), "results");
    Id vg = api.group(results.get(), "variants");
    const std::size_t n = variants.size();
    const std::vector<hsize_t> dn{static_cast<hsize_t>(n)};

    std::map<std::string, std::vector<std::size_t>> rows_of_case;
    std::vector<std::int64_t> row(n);
    for (std::size_t i = 0; i < n; ++i) {
      auto& v = rows_of_case[variants[i].case_id];
      row[i] = static_cast<std::int64_t>(v.size());
      v.push_back(i);
    }
    auto strings = [&](const char* name, std::size_t len, auto get) {
      std::vector<std::string> v(n);
      for (std::size_t i = 0; i < n; ++i) v[i] = get(variants[i]);
      Id t = fixed_string_type(api, len);
      Id d = create_preallocated(api, vg.get(), name, t.get(), dn, nullptr);
      const std::vector<char> buf = pack_strings(v, len, api, name);
      if (n) api.ok(H5Dwrite(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), std::string("writing ") + name);
    };
    strings("case", kIdLen, [](const VariantRow& v) { return v.case_id; });
    strings("integrator", kIdLen, [](const VariantRow& v) { return v.integrator; });
    strings("atmosphere", kNameLen, [](const VariantRow& v) { return v.atmosphere; });
    strings("gravity_direction", kIdLen, [](const VariantRow& v) { return v.gravity_direction; });
    strings("constants", kIdLen, [](const VariantRow& v) { return v.constants; });
    auto numbers = [&](const char* name, hid_t type, const auto& values, const char* units) {
      Id d = create_preallocated(api, vg.get(), name, type, dn, nullptr);
      write_whole(api, d.get(), type, values, name);
      if (units) write_string_attribute(api, d.get(), "units", units);
    };
    std::vector<double> step(n);
    std::vector<std::int32_t> lag(n), status(n, 0);
    std::vector<std::int64_t> sample(n);
    for (std::size_t i = 0; i < n; ++i) {
      step[i] = variants[i].step_s;
      lag[i] = variants[i].recording_lag_frames;
      sample[i] = variants[i].sample;
    }
    numbers("step_s", H5T_NATIVE_DOUBLE, step, "s");
    numbers("recording_lag_frames", H5T_NATIVE_INT32, lag, nullptr);
    numbers("sample", H5T_NATIVE_INT64, sample, nullptr);
    numbers("row", H5T_NATIVE_INT64, row, nullptr);
    numbers("status", H5T_NATIVE_INT32, status, nullptr);
    {
      Id t = fixed_string_type(api, kMessageLen);
      Id d = create_preallocated(api, vg.get(), "message", t.get(), dn, nullptr);
    }
    Id disp = api.group(vg.get(), "dispersed");
    for (std::size_t j = 0; j < h.dispersion_parameters.size(); ++j) {
      std::vector<double> delta(n);
      for (std::size_t i = 0; i < n; ++i) delta[i] = variants[i].deltas.at(j);
      // In the "dispersed" group, where read_variants and the docs look for them.
      Id d = create_preallocated(api, disp.get(), h.dispersion_parameters[j].c_str(), H5T_NATIVE_DOUBLE, dn, nullptr);
      write_whole(api, d.get(), H5T_NATIVE_DOUBLE, delta, h.dispersion_parameters[j]);
    }

    Id cg = api.group(results.get(), "cases");
    for (const CaseLayout& c : cases) {
      const auto& members = rows_of_case[c.case_id];
      Id g = api.group(cg.get(), c.case_id);
      {
        Id t = create_preallocated(api, g.get(), "time", H5T_NATIVE_DOUBLE, {c.time_s.size()}, nullptr);
        write_whole(api, t.get(), H5T_NATIVE_DOUBLE, c.time_s, "time");
        write_string_attribute(api, t.get(), "units", "s");
        std::vector<std::int64_t> idx(members.begin(), members.end());
        Id vi = create_preallocated(api, g.get(), "variant", H5T_NATIVE_INT64, {idx.size()}, nullptr);
        write_whole(api, vi.get(), H5T_NATIVE_INT64, idx, "variant");
      }
      Id sg = api.group(g.get(), "signals");
      for (std::size_t k = 0; k < c.signals.size(); ++k) {
        // No fill: write_data writes whole rows (NaN-padded after a failure).
        Id d = create_preallocated(api, sg.get(), c.signals[k], H5T_NATIVE_DOUBLE,
                                   {members.size(), c.time_s.size()}, nullptr);
        write_string_attribute(api, d.get(), "units", c.units[k]);
        // NESC / S-119 names put the frame in the name (ei = Earth-centred inertial, ge = ECEF, fe = NED).
        write_string_attribute(api, d.get(), "frame_convention", "NESC S-119 signal name");
      }
    }
    api.ok(H5Fflush(fid.get(), H5F_SCOPE_GLOBAL), "flushing the new store");
  }
  impl->fid = Id(api.id(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "reopening the store"), H5Fclose);
  impl->open_datasets();
  return BatchStore(std::move(impl));
}

bool BatchStore::is_complete(const std::filesystem::path& file) {
  const Api api(file.string());
  Id fid = open_store(api, file, H5F_ACC_RDONLY);
  return read_string_attribute(api, fid.get(), "complete") == "yes";
}

BatchStore BatchStore::open_for_resume(const std::filesystem::path& file, const std::string& spec_toml) {
  auto impl = std::make_unique<Impl>();
  impl->file = file;
  impl->api = Api(file.string());
  impl->fid = open_store(impl->api, file, H5F_ACC_RDWR);
  if (read_string_attribute(impl->api, impl->fid.get(), "complete") == "yes")
    impl->api.fail("the store is already complete; nothing to resume");
  if (read_string_attribute(impl->api, impl->fid.get(), "spec_toml") != spec_toml)
    impl->api.fail("the store was made from a different spec; --resume needs the same spec file");
  impl->open_datasets();
  return BatchStore(std::move(impl));
}

std::vector<VariantStatus> BatchStore::statuses() const {
  const auto raw = read_numbers<std::int32_t>(impl_->api, impl_->status_ds.get(), ".", H5T_NATIVE_INT32);
  std::vector<VariantStatus> out;
  for (std::int32_t s : raw) {
    if (s < 0 || s > 2) impl_->api.fail("variant status " + std::to_string(s) + " (expected 0, 1 or 2)");
    out.push_back(static_cast<VariantStatus>(s));
  }
  return out;
}

void BatchStore::write_data(std::size_t variant, const TimeHistory& h) {
  const Api& api = impl_->api;
  if (variant >= impl_->block_of_variant.size()) api.fail("variant index out of range");
  Impl::Block& b = impl_->blocks[impl_->block_of_variant[variant]];
  const std::vector<std::string>& names = impl_->signals_of_block[impl_->block_of_variant[variant]];
  const hsize_t row = impl_->row_of_variant[variant];
  std::vector<double> values(b.times);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const long col = h.find(names[k]);
    std::fill(values.begin(), values.end(), std::numeric_limits<double>::quiet_NaN());
    if (col >= 0) {
      const auto& c = h.columns[static_cast<std::size_t>(col)];
      std::copy_n(c.begin(), std::min(c.size(), values.size()), values.begin());
    }
    Id fspace(api.id(H5Dget_space(b.signals[k].get()), "dataspace"), H5Sclose);
    const hsize_t start[2] = {row, 0}, count[2] = {1, b.times};
    api.ok(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "selection");
    Id mspace(api.id(H5Screate_simple(2, count, nullptr), "dataspace"), H5Sclose);
    api.ok(H5Dwrite(b.signals[k].get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, values.data()),
           "writing " + names[k] + " of variant " + std::to_string(variant));
  }
}

void BatchStore::flush() { impl_->api.ok(H5Fflush(impl_->fid.get(), H5F_SCOPE_GLOBAL), "flushing the store"); }

void BatchStore::write_status(std::size_t variant, VariantStatus status, const std::string& message) {
  const Api& api = impl_->api;
  if (variant >= impl_->block_of_variant.size()) api.fail("variant index out of range");
  const auto s = static_cast<std::int32_t>(status);
  write_element(api, impl_->status_ds.get(), H5T_NATIVE_INT32, variant, &s, "status");
  std::vector<char> buf(kMessageLen, '\0');
  std::memcpy(buf.data(), message.data(), std::min(message.size(), kMessageLen));
  write_element(api, impl_->message_ds.get(), impl_->message_type.get(), variant, buf.data(), "message");
}

void BatchStore::finalize(const std::vector<std::pair<std::string, std::string>>& run_attributes) {
  Api api(impl_->file.string());
  flush();
  // Build the compressed store in memory, then write it atomically.
  Id fapl(api.id(H5Pcreate(H5P_FILE_ACCESS), "file access properties"), H5Pclose);
  api.ok(H5Pset_fapl_core(fapl.get(), 64 << 20, 0), "in-memory driver");
  const std::string mem_name = impl_->file.string() + ".final";
  std::vector<unsigned char> image;
  {
    Id out(api.id(H5Fcreate(mem_name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), "creating the final store"),
           H5Fclose);
    copy_attributes(api, impl_->fid.get(), out.get());
    H5Adelete(out.get(), "complete");
    write_string_attribute(api, out.get(), "complete", "yes");
    Id src = api.open_group(impl_->fid.get(), "results");
    Id dst = api.group(out.get(), "results");
    copy_compressed(api, src.get(), dst.get());
    Id run = api.group(out.get(), "run");
    for (const auto& [k, v] : run_attributes) write_string_attribute(api, run.get(), k, v);
    api.ok(H5Fflush(out.get(), H5F_SCOPE_GLOBAL), "flushing the final store");
    const ssize_t size = H5Fget_file_image(out.get(), nullptr, 0);
    if (size <= 0) api.fail("reading the final store image");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(out.get(), image.data(), image.size()) != size) api.fail("reading the final store image");
  }
  impl_->status_ds.reset();
  impl_->message_ds.reset();
  impl_->blocks.clear();
  impl_->fid.reset();
  sixdof::detail::write_file_atomically(impl_->file, image.data(), image.size(), "batch store");
}

BatchStore BatchStore::create_shard(const std::filesystem::path& shard) {
  const Api& api = impl_->api;
  const hid_t f = impl_->fid.get();
  StoreHeader h;
  h.sixdof_version = read_string_attribute(api, f, "sixdof_version");
  h.git_revision = read_string_attribute(api, f, "git_revision");
  h.spec_name = read_string_attribute(api, f, "spec_name");
  h.spec_toml = read_string_attribute(api, f, "spec_toml");
  h.master_seed = std::stoull(read_string_attribute(api, f, "master_seed"));
  {
    Id dg = api.open_group(f, "results/variants/dispersed");
    h.dispersion_parameters = link_names(api, dg.get());
  }
  std::vector<VariantRow> rows;
  for (StoredVariant& v : read_variants_of(api, f)) rows.push_back(std::move(v.row));
  std::vector<CaseLayout> layouts;
  for (std::size_t b = 0; b < impl_->blocks.size(); ++b) {
    CaseLayout c{impl_->case_of_block[b], impl_->signals_of_block[b], {}, {}};
    for (const Id& ds : impl_->blocks[b].signals) c.units.push_back(read_string_attribute(api, ds.get(), "units"));
    Id cg = api.open_group(f, "results/cases/" + c.case_id);
    c.time_s = read_numbers<double>(api, cg.get(), "time", H5T_NATIVE_DOUBLE);
    layouts.push_back(std::move(c));
  }
  return create(shard, h, rows, layouts);
}

std::size_t BatchStore::absorb(const std::filesystem::path& shard) {
  const Api sa(shard.string());
  Id sf(sa.id(H5Fopen(shard.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "opening the shard (delete it to rerun its variants)"),
        H5Fclose);
  if (read_string_attribute(sa, sf.get(), "format") != kFormat) sa.fail("not a sixdof batch store");
  if (read_string_attribute(sa, sf.get(), "spec_toml") != read_string_attribute(impl_->api, impl_->fid.get(), "spec_toml"))
    sa.fail("a shard of another batch: its spec differs from " + impl_->file.string() + "'s");
  Id svg = sa.open_group(sf.get(), "results/variants");
  const auto shard_status = read_numbers<std::int32_t>(sa, svg.get(), "status", H5T_NATIVE_INT32);
  const auto shard_message = read_strings(sa, svg.get(), "message");
  if (shard_status.size() != impl_->block_of_variant.size())
    sa.fail("has " + std::to_string(shard_status.size()) + " variants, " + impl_->file.string() + " has " +
            std::to_string(impl_->block_of_variant.size()));
  const std::vector<VariantStatus> own = statuses();
  std::vector<std::size_t> taken;
  for (std::size_t i = 0; i < own.size(); ++i)
    if (own[i] == VariantStatus::Pending && shard_status[i] != static_cast<std::int32_t>(VariantStatus::Pending))
      taken.push_back(i);
  // The shard's signal datasets, opened once per case block (and checked to have this store's shape).
  std::vector<std::vector<Id>> shard_signals(impl_->blocks.size());
  std::vector<double> row_values;
  for (std::size_t i : taken) {
    const std::size_t b = impl_->block_of_variant[i];
    Impl::Block& block = impl_->blocks[b];
    if (shard_signals[b].empty()) {
      Id sg = sa.open_group(sf.get(), "results/cases/" + impl_->case_of_block[b] + "/signals");
      for (std::size_t k = 0; k < block.signals.size(); ++k) {
        Id ds = sa.open_dataset(sg.get(), impl_->signals_of_block[b][k]);
        Id s1(sa.id(H5Dget_space(ds.get()), "dataspace"), H5Sclose), s2(sa.id(H5Dget_space(block.signals[k].get()), "dataspace"), H5Sclose);
        hsize_t d1[2] = {0, 0}, d2[2] = {0, 0};
        if (H5Sget_simple_extent_ndims(s1.get()) != 2 || H5Sget_simple_extent_dims(s1.get(), d1, nullptr) < 0 ||
            H5Sget_simple_extent_dims(s2.get(), d2, nullptr) < 0 || d1[0] != d2[0] || d1[1] != d2[1])
          sa.fail("signal " + impl_->signals_of_block[b][k] + " of case " + impl_->case_of_block[b] +
                  " has another shape than in " + impl_->file.string());
        shard_signals[b].push_back(std::move(ds));
      }
    }
    const hsize_t start[2] = {impl_->row_of_variant[i], 0}, count[2] = {1, block.times};
    row_values.resize(block.times);
    for (std::size_t k = 0; k < block.signals.size(); ++k) {
      Id mspace(sa.id(H5Screate_simple(2, count, nullptr), "dataspace"), H5Sclose);
      Id from(sa.id(H5Dget_space(shard_signals[b][k].get()), "dataspace"), H5Sclose);
      sa.ok(H5Sselect_hyperslab(from.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "selection");
      sa.ok(H5Dread(shard_signals[b][k].get(), H5T_NATIVE_DOUBLE, mspace.get(), from.get(), H5P_DEFAULT, row_values.data()),
            "reading variant " + std::to_string(i));
      Id to(impl_->api.id(H5Dget_space(block.signals[k].get()), "dataspace"), H5Sclose);
      impl_->api.ok(H5Sselect_hyperslab(to.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "selection");
      impl_->api.ok(H5Dwrite(block.signals[k].get(), H5T_NATIVE_DOUBLE, mspace.get(), to.get(), H5P_DEFAULT,
                             row_values.data()),
                    "writing variant " + std::to_string(i) + " from " + shard.string());
    }
  }
  // As the writer does: the statuses become durable only after the data.
  flush();
  for (std::size_t i : taken) write_status(i, static_cast<VariantStatus>(shard_status[i]), shard_message[i]);
  flush();
  return taken.size();
}

std::vector<std::string> read_dispersion_parameters(const std::filesystem::path& file) {
  const Api api(file.string());
  Id fid = open_store(api, file, H5F_ACC_RDONLY);
  Id g = api.open_group(fid.get(), "results/variants/dispersed");
  return link_names(api, g.get());
}

std::vector<StoredVariant> read_variants(const std::filesystem::path& file) {
  const Api api(file.string());
  Id fid = open_store(api, file, H5F_ACC_RDONLY);
  return read_variants_of(api, fid.get());
}

namespace {
std::vector<StoredVariant> read_variants_of(const Api& api, hid_t fid) {
  Id vg = api.open_group(fid, "results/variants");
  const auto cases = read_strings(api, vg.get(), "case");
  const auto integ = read_strings(api, vg.get(), "integrator");
  const auto atm = read_strings(api, vg.get(), "atmosphere");
  const auto grav = read_strings(api, vg.get(), "gravity_direction");
  const auto cons = read_strings(api, vg.get(), "constants");
  const auto msg = read_strings(api, vg.get(), "message");
  const auto step = read_numbers<double>(api, vg.get(), "step_s", H5T_NATIVE_DOUBLE);
  const auto lag = read_numbers<std::int32_t>(api, vg.get(), "recording_lag_frames", H5T_NATIVE_INT32);
  const auto sample = read_numbers<std::int64_t>(api, vg.get(), "sample", H5T_NATIVE_INT64);
  const auto status = read_numbers<std::int32_t>(api, vg.get(), "status", H5T_NATIVE_INT32);
  Id dg = api.open_group(vg.get(), "dispersed");
  std::vector<std::vector<double>> deltas;
  for (const std::string& p : link_names(api, dg.get()))
    deltas.push_back(read_numbers<double>(api, dg.get(), p, H5T_NATIVE_DOUBLE));
  const std::size_t n = cases.size();
  bool same = integ.size() == n && atm.size() == n && grav.size() == n && cons.size() == n && msg.size() == n &&
              step.size() == n && lag.size() == n && sample.size() == n && status.size() == n;
  for (const auto& d : deltas) same = same && d.size() == n;
  if (!same) api.fail("results/variants: the per-variant datasets differ in length");
  for (std::size_t i = 0; i < n; ++i)
    if (status[i] < 0 || status[i] > 2)
      api.fail("variant " + std::to_string(i) + ": status " + std::to_string(status[i]) + " (expected 0, 1 or 2)");
  std::vector<StoredVariant> out(n);
  for (std::size_t i = 0; i < out.size(); ++i) {
    VariantRow& r = out[i].row;
    r = {cases[i], integ[i], step[i], atm[i], grav[i], cons[i], lag[i], sample[i], {}};
    for (const auto& d : deltas) r.deltas.push_back(d[i]);
    out[i].status = static_cast<VariantStatus>(status[i]);
    out[i].message = msg[i];
  }
  return out;
}
}  // namespace

std::vector<std::string> read_case_ids(const std::filesystem::path& file) {
  const Api api(file.string());
  Id fid = open_store(api, file, H5F_ACC_RDONLY);
  Id g = api.open_group(fid.get(), "results/cases");
  return link_names(api, g.get());
}

CaseData read_case_data(const std::filesystem::path& file, const std::string& case_id) {
  const Api api(file.string());
  Id fid = open_store(api, file, H5F_ACC_RDONLY);
  if (H5Lexists(fid.get(), ("results/cases/" + case_id).c_str(), H5P_DEFAULT) <= 0)
    api.fail("no case " + case_id + " in the store");
  Id cg = api.open_group(fid.get(), "results/cases/" + case_id);
  CaseData d;
  d.layout.case_id = case_id;
  d.layout.time_s = read_numbers<double>(api, cg.get(), "time", H5T_NATIVE_DOUBLE);
  d.variant_of_row = read_numbers<std::int64_t>(api, cg.get(), "variant", H5T_NATIVE_INT64);
  {
    // Callers index the variant list with these: each must name a variant.
    Id vg = api.open_group(fid.get(), "results/variants");
    Id st = api.open_dataset(vg.get(), "status");
    Id space(api.id(H5Dget_space(st.get()), "space"), H5Sclose);
    const hssize_t variants = H5Sget_simple_extent_npoints(space.get());
    for (std::int64_t v : d.variant_of_row)
      if (v < 0 || v >= variants)
        api.fail("case " + case_id + ": row names variant " + std::to_string(v) + ", the store has " +
                 std::to_string(variants));
  }
  Id sg = api.open_group(cg.get(), "signals");
  const std::size_t expected = d.variant_of_row.size() * d.layout.time_s.size();
  for (const std::string& s : link_names(api, sg.get())) {
    d.layout.signals.push_back(s);
    Id ds = api.open_dataset(sg.get(), s);
    d.layout.units.push_back(read_string_attribute(api, ds.get(), "units"));
    d.values.push_back(read_numbers<double>(api, sg.get(), s, H5T_NATIVE_DOUBLE));
    if (d.values.back().size() != expected)
      api.fail("case " + case_id + ": signal " + s + " does not hold one record per row and time");
  }
  return d;
}

TimeHistory read_variant_history(const std::filesystem::path& file, std::size_t variant) {
  const std::vector<StoredVariant> vs = read_variants(file);
  if (variant >= vs.size())
    throw StoreError(file.string() + ": no variant " + std::to_string(variant) + " (the store has " +
                     std::to_string(vs.size()) + ")");
  const CaseData d = read_case_data(file, vs[variant].row.case_id);
  std::size_t row = 0;
  while (row < d.variant_of_row.size() && d.variant_of_row[row] != static_cast<std::int64_t>(variant)) ++row;
  if (row == d.variant_of_row.size())
    throw StoreError(file.string() + ": variant " + std::to_string(variant) + " has no row in case " +
                     vs[variant].row.case_id);
  TimeHistory h;
  h.names = d.layout.signals;
  h.units = d.layout.units;
  const std::size_t T = d.layout.time_s.size();
  // Rows past a failure are NaN: the history ends at the last recorded sample.
  std::size_t rows = 0;
  for (std::size_t k = 0; k < T; ++k)
    for (const auto& v : d.values)
      if (!std::isnan(v[row * T + k])) rows = k + 1;
  h.time_s.assign(d.layout.time_s.begin(), d.layout.time_s.begin() + static_cast<long>(rows));
  for (const auto& v : d.values)
    h.columns.emplace_back(v.begin() + static_cast<long>(row * T), v.begin() + static_cast<long>(row * T + rows));
  return h;
}

bool results_equal(const std::filesystem::path& a, const std::filesystem::path& b, std::string* difference) {
  const Api api_a(a.string()), api_b(b.string());
  Id fa(api_a.id(H5Fopen(a.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "opening"), H5Fclose);
  Id fb(api_b.id(H5Fopen(b.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "opening"), H5Fclose);
  std::function<bool(hid_t, hid_t, const std::string&)> same = [&](hid_t ga, hid_t gb, const std::string& path) {
    const auto na = link_names(api_a, ga), nb = link_names(api_b, gb);
    if (na != nb) {
      if (difference) *difference = path + ": different members";
      return false;
    }
    for (const std::string& n : na) {
      if (is_group(ga, n)) {
        Id sa = api_a.open_group(ga, n), sb = api_b.open_group(gb, n);
        if (!same(sa.get(), sb.get(), path + "/" + n)) return false;
        continue;
      }
      Id da = api_a.open_dataset(ga, n), db = api_b.open_dataset(gb, n);
      Id ta(H5Dget_type(da.get()), H5Tclose), tb(H5Dget_type(db.get()), H5Tclose);
      Id sa(H5Dget_space(da.get()), H5Sclose), sb(H5Dget_space(db.get()), H5Sclose);
      const hssize_t pa = H5Sget_simple_extent_npoints(sa.get()), pb = H5Sget_simple_extent_npoints(sb.get());
      if (H5Tequal(ta.get(), tb.get()) <= 0 || pa != pb) {
        if (difference) *difference = path + "/" + n + ": different type or shape";
        return false;
      }
      const std::size_t bytes = static_cast<std::size_t>(pa) * H5Tget_size(ta.get());
      std::vector<unsigned char> ba(bytes), bb(bytes);
      if (bytes) {
        api_a.ok(H5Dread(da.get(), ta.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ba.data()), "reading " + n);
        api_b.ok(H5Dread(db.get(), tb.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bb.data()), "reading " + n);
      }
      if (ba != bb) {
        if (difference) *difference = path + "/" + n + ": different values";
        return false;
      }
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
