#include "outputs/hdf5_store.hpp"

#include <set>
#include <sstream>
#include <stdexcept>

#include "io/hdf5_handles.hpp"

namespace sixdof {
namespace {

// ---------------------------------------------------------------- errors

// Context of one public call, used to phrase every error the same way.
struct Ctx {
  std::string api;             // "write_time_history_h5"
  std::filesystem::path file;  // the name the caller gave

  [[noreturn]] void fail(const std::string& operation) const {
    throw OutputError(api + ": " + operation + " failed for '" + file.string() + "': " + io::h5::error_text());
  }
  hid_t check_id(hid_t id, const std::string& operation) const {
    if (id < 0) fail(operation);
    return id;
  }
  void check(herr_t status, const std::string& operation) const {
    if (status < 0) fail(operation);
  }
};

// ------------------------------------------------------------ handles

using io::h5::Handle;

Handle plist(const Ctx& c, hid_t cls, const char* what) { return Handle(c.check_id(H5Pcreate(cls), what), H5Pclose); }

Handle file_access_plist(const Ctx& c, bool in_memory) {
  Handle fapl = plist(c, H5P_FILE_ACCESS, "creating the file-access property list");
  // Default (earliest) library-version bounds on purpose: with a v2/v3
  // superblock (low bound >= V18) HDF5 1.10.8 returns an in-memory image
  // whose superblock checksum fails on reopen. Objects that need newer
  // formats (creation-order tracking) get them individually; large root
  // attributes are fine because they are variable-length strings.
  if (in_memory) {
    // Files are built in memory (core driver, no backing store) and written
    // to disk by our own code. HDF5 therefore never meets a disk error: a
    // failed flush in H5Fclose leaves the file registered in the library
    // (1.10.8) and H5_term_library then crashes at exit.
    c.check(H5Pset_fapl_core(fapl.get(), 1 << 20, 0), "selecting the in-memory file driver");
  } else {
#if H5_VERSION_GE(1, 10, 7)
    // Read-only access; file locks only fail on NFS/Lustre-like file systems.
    c.check(H5Pset_file_locking(fapl.get(), false, true), "disabling file locking");
#endif
  }
  return fapl;
}

// ------------------------------------------------------------ strings

Handle utf8_vlen_string_type(const Ctx& c) {
  Handle t(c.check_id(H5Tcopy(H5T_C_S1), "creating a string type"), H5Tclose);
  c.check(H5Tset_size(t.get(), H5T_VARIABLE), "creating a string type");
  c.check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "creating a string type");
  return t;
}

void write_string_attribute(const Ctx& c, hid_t obj, const std::string& key, const std::string& value,
                            const std::string& where) {
  const std::string op = "writing attribute '" + key + "' on " + where;
  Handle type = utf8_vlen_string_type(c);
  Handle space(c.check_id(H5Screate(H5S_SCALAR), op), H5Sclose);
  Handle acpl = plist(c, H5P_ATTRIBUTE_CREATE, op.c_str());
  c.check(H5Pset_char_encoding(acpl.get(), H5T_CSET_UTF8), op);
  Handle attr(c.check_id(H5Acreate2(obj, key.c_str(), type.get(), space.get(), acpl.get(), H5P_DEFAULT), op),
              H5Aclose);
  const char* p = value.c_str();
  c.check(H5Awrite(attr.get(), type.get(), &p), op);
}

// Reads a scalar string attribute (variable- or fixed-length).
std::string read_string_attribute(const Ctx& c, hid_t obj, const std::string& key, const std::string& where) {
  const std::string op = "reading attribute '" + key + "' of " + where;
  Handle attr(c.check_id(H5Aopen(obj, key.c_str(), H5P_DEFAULT), op), H5Aclose);
  Handle ftype(c.check_id(H5Aget_type(attr.get()), op), H5Tclose);
  if (H5Tget_class(ftype.get()) != H5T_STRING)
    throw OutputError(c.api + ": attribute '" + key + "' of " + where + " in '" + c.file.string() +
                      "' is not a string");
  const H5T_cset_t cset = H5Tget_cset(ftype.get());
  htri_t vlen = H5Tis_variable_str(ftype.get());
  if (vlen < 0) c.fail(op);
  Handle mtype(c.check_id(H5Tcopy(H5T_C_S1), op), H5Tclose);
  c.check(H5Tset_cset(mtype.get(), cset), op);
  if (vlen > 0) {
    c.check(H5Tset_size(mtype.get(), H5T_VARIABLE), op);
    char* p = nullptr;
    c.check(H5Aread(attr.get(), mtype.get(), &p), op);
    std::string s = p ? p : "";
    if (p) H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(ftype.get());
  if (size == 0) return {};
  c.check(H5Tset_size(mtype.get(), size), op);
  c.check(H5Tset_strpad(mtype.get(), H5Tget_strpad(ftype.get())), op);
  std::string buf(size, '\0');
  c.check(H5Aread(attr.get(), mtype.get(), buf.data()), op);
  const H5T_str_t pad = H5Tget_strpad(ftype.get());
  const char fill = pad == H5T_STR_SPACEPAD ? ' ' : '\0';
  std::size_t end = pad == H5T_STR_NULLTERM ? buf.find('\0') : buf.find_last_not_of(fill) + 1;
  if (end == std::string::npos) end = buf.size();
  buf.resize(end);
  return buf;
}

// ------------------------------------------------------------ datasets

constexpr hsize_t kMaxChunk = 16384;
constexpr unsigned kDeflateLevel = 4;

void require_deflate(const Ctx& c) {
  unsigned config = 0;
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0 || H5Zget_filter_info(H5Z_FILTER_DEFLATE, &config) < 0 ||
      !(config & H5Z_FILTER_CONFIG_ENCODE_ENABLED))
    throw OutputError(c.api + ": the HDF5 library has no deflate encoder; cannot write '" + c.file.string() + "'");
}

// One chunked, compressed float64 dataset `name` in `group`; `where` names it in errors.
Handle write_f64_dataset(const Ctx& c, hid_t group, const std::string& name, const std::string& where,
                         const std::vector<double>& values) {
  const std::string op = "writing dataset '" + where + "'";
  const hsize_t n = values.size();
  const hsize_t dims[1] = {n};
  const hsize_t maxdims[1] = {H5S_UNLIMITED};
  const hsize_t chunk[1] = {std::clamp<hsize_t>(n, 1, kMaxChunk)};
  Handle space(c.check_id(H5Screate_simple(1, dims, maxdims), op), H5Sclose);
  Handle dcpl = plist(c, H5P_DATASET_CREATE, op.c_str());
  c.check(H5Pset_chunk(dcpl.get(), 1, chunk), op + " (chunking)");
  c.check(H5Pset_shuffle(dcpl.get()), op + " (shuffle filter)");
  c.check(H5Pset_deflate(dcpl.get(), kDeflateLevel), op + " (deflate filter)");
  Handle lcpl = plist(c, H5P_LINK_CREATE, op.c_str());
  c.check(H5Pset_char_encoding(lcpl.get(), H5T_CSET_UTF8), op);
  Handle dset(c.check_id(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(), dcpl.get(),
                                    H5P_DEFAULT),
                         op),
              H5Dclose);
  if (n > 0) c.check(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), op);
  return dset;
}

void write_signal(const Ctx& c, hid_t group, const std::string& name, const std::string& units,
                  const std::vector<double>& values) {
  const std::string where = "/signals/" + name;
  Handle dset = write_f64_dataset(c, group, name, where, values);
  write_string_attribute(c, dset.get(), "units", units, "'" + where + "'");
}

std::vector<double> read_signal(const Ctx& c, hid_t group, const std::string& name, std::string& units) {
  const std::string op = "reading dataset '/signals/" + name + "'";
  Handle dset(c.check_id(H5Dopen2(group, name.c_str(), H5P_DEFAULT), op), H5Dclose);
  Handle space(c.check_id(H5Dget_space(dset.get()), op), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) c.fail(op);
  Handle ftype(c.check_id(H5Dget_type(dset.get()), op), H5Tclose);
  if (rank != 1 || H5Tget_class(ftype.get()) != H5T_FLOAT)
    throw OutputError(c.api + ": '/signals/" + name + "' in '" + c.file.string() +
                      "' is not a 1-D floating-point dataset");
  hsize_t dims[1] = {0};
  c.check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), op);
  std::vector<double> v(dims[0]);
  if (!v.empty()) c.check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), op);
  htri_t has_units = H5Aexists(dset.get(), "units");
  if (has_units < 0) c.fail(op);
  units = has_units > 0 ? read_string_attribute(c, dset.get(), "units", "'/signals/" + name + "'") : std::string();
  return v;
}

// Whether a group (or the root, via its gcpl) tracks link/attribute creation order.
bool tracks_link_order(hid_t group) {
  hid_t gcpl = H5Gget_create_plist(group);
  if (gcpl < 0) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  unsigned flags = 0;
  herr_t s = H5Pget_link_creation_order(gcpl, &flags);
  H5Pclose(gcpl);
  if (s < 0) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  return flags & H5P_CRT_ORDER_TRACKED;
}

herr_t collect_attribute_name(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

void validate_for_h5(const TimeHistory& th, const RootAttributes& root_attributes, const std::string& file) {
  detail::validate_time_history(th, file);
  std::set<std::string> seen;
  for (const auto& n : th.names) {
    if (n == "time") throw std::invalid_argument("invalid time history for '" + file + "': a signal is named 'time'");
    if (n.find('/') != std::string::npos || n == "." || n == "..")
      throw std::invalid_argument("invalid time history for '" + file + "': signal name '" + n +
                                  "' is not a valid HDF5 link name");
    if (!seen.insert(n).second)
      throw std::invalid_argument("invalid time history for '" + file + "': duplicate signal '" + n + "'");
  }
  std::set<std::string> keys;
  for (const auto& [k, v] : root_attributes) {
    if (k.empty() || k == "." || k.find('\0') != std::string::npos)
      throw std::invalid_argument("invalid root attribute name '" + k + "' for '" + file + "'");
    if (!keys.insert(k).second)
      throw std::invalid_argument("duplicate root attribute '" + k + "' for '" + file + "'");
  }
}

std::vector<unsigned char> build_h5_image(const Ctx& c, const TimeHistory& th, const RootAttributes& root_attributes) {
  Handle fcpl = plist(c, H5P_FILE_CREATE, "creating the file-creation property list");
  c.check(H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          "enabling creation order on the root group");
  c.check(H5Pset_attr_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          "enabling attribute creation order on the root group");
  Handle fapl = file_access_plist(c, true);
  // The name only labels the in-memory file (no backing store).
  Handle file(c.check_id(H5Fcreate(c.file.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), "creating the file"),
              H5Fclose);
  {
    Handle root(c.check_id(H5Gopen2(file.get(), "/", H5P_DEFAULT), "opening the root group"), H5Gclose);
    for (const auto& [k, v] : root_attributes) write_string_attribute(c, root.get(), k, v, "the root group");

    Handle gcpl = plist(c, H5P_GROUP_CREATE, "creating group '/signals'");
    c.check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
            "creating group '/signals'");
    Handle group(c.check_id(H5Gcreate2(file.get(), "signals", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                            "creating group '/signals'"),
                 H5Gclose);
    write_signal(c, group.get(), "time", "s", th.time_s);
    for (std::size_t k = 0; k < th.names.size(); ++k)
      write_signal(c, group.get(), th.names[k], th.units.empty() ? std::string() : th.units[k], th.columns[k]);
  }
  c.check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "flushing the file");
  const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
  if (size < 0) c.fail("sizing the file image");
  std::vector<unsigned char> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file.get(), image.data(), image.size()) < 0) c.fail("copying the file image");
  c.check(file.close(), "closing the file");
  return image;
}

Handle open_for_reading(const Ctx& c) {
  std::error_code ec;
  if (!std::filesystem::exists(c.file, ec))
    throw OutputError(c.api + ": cannot open '" + c.file.string() + "': No such file or directory");
  Handle fapl = file_access_plist(c, false);
  return Handle(c.check_id(H5Fopen(c.file.c_str(), H5F_ACC_RDONLY, fapl.get()), "opening the file"), H5Fclose);
}

}  // namespace

namespace detail {

std::vector<unsigned char> time_history_h5_image(const TimeHistory& th, const RootAttributes& root_attributes,
                                                 const std::filesystem::path& label) {
  io::h5::quiet_errors();
  validate_for_h5(th, root_attributes, label.string());
  const Ctx c{"write_time_history_h5", label};
  require_deflate(c);
  return build_h5_image(c, th, root_attributes);
}

}  // namespace detail

void write_time_history_h5(const std::filesystem::path& file, const TimeHistory& th,
                           const RootAttributes& root_attributes) {
  const std::vector<unsigned char> image = detail::time_history_h5_image(th, root_attributes, file);
  io::write_file_atomically(file, image.data(), image.size(), "write_time_history_h5");
}

TimeHistory read_time_history_h5(const std::filesystem::path& file) {
  io::h5::quiet_errors();
  const Ctx c{"read_time_history_h5", file};
  Handle f = open_for_reading(c);
  htri_t has = H5Lexists(f.get(), "signals", H5P_DEFAULT);
  if (has < 0) c.fail("looking up '/signals'");
  if (has == 0)
    throw OutputError(c.api + ": '" + file.string() + "' has no '/signals' group (not a sixdof time-history file)");
  Handle group(c.check_id(H5Gopen2(f.get(), "signals", H5P_DEFAULT), "opening '/signals'"), H5Gclose);
  H5G_info_t info;
  c.check(H5Gget_info(group.get(), &info), "listing '/signals'");
  const H5_index_t index = tracks_link_order(group.get()) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;

  TimeHistory th;
  bool have_time = false;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const std::string op = "listing '/signals'";
    ssize_t len = H5Lget_name_by_idx(group.get(), ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) c.fail(op);
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    if (H5Lget_name_by_idx(group.get(), ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0)
      c.fail(op);
    name.resize(static_cast<std::size_t>(len));
    std::string units;
    std::vector<double> v = read_signal(c, group.get(), name, units);
    if (name == "time") {
      th.time_s = std::move(v);
      have_time = true;
    } else {
      th.names.push_back(name);
      th.units.push_back(units);
      th.columns.push_back(std::move(v));
    }
  }
  if (!have_time) throw OutputError(c.api + ": '" + file.string() + "' has no '/signals/time' dataset");
  for (std::size_t k = 0; k < th.columns.size(); ++k)
    if (th.columns[k].size() != th.time_s.size())
      throw OutputError(c.api + ": '" + file.string() + "': '/signals/" + th.names[k] + "' has " +
                        std::to_string(th.columns[k].size()) + " samples but time has " +
                        std::to_string(th.time_s.size()));
  return th;
}

RootAttributes read_root_attributes_h5(const std::filesystem::path& file) {
  io::h5::quiet_errors();
  const Ctx c{"read_root_attributes_h5", file};
  Handle f = open_for_reading(c);
  Handle root(c.check_id(H5Gopen2(f.get(), "/", H5P_DEFAULT), "opening the root group"), H5Gclose);
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(root.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_attribute_name, &names) < 0) {
    H5Eclear2(H5E_DEFAULT);  // creation order not tracked: fall back to name order
    names.clear();
    idx = 0;
    c.check(H5Aiterate2(root.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attribute_name, &names),
            "listing root attributes");
  }
  RootAttributes out;
  for (const auto& n : names) {
    // Scalar numbers (the batch store's master_seed, complete, ...) as text.
    Handle attr(c.check_id(H5Aopen(root.get(), n.c_str(), H5P_DEFAULT), "opening attribute '" + n + "'"), H5Aclose);
    Handle type(c.check_id(H5Aget_type(attr.get()), "attribute type"), H5Tclose);
    Handle space(c.check_id(H5Aget_space(attr.get()), "attribute space"), H5Sclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if ((cls == H5T_INTEGER || cls == H5T_FLOAT) && H5Sget_simple_extent_npoints(space.get()) == 1) {
      std::ostringstream text;
      if (cls == H5T_FLOAT) {
        double v = 0.0;
        c.check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), "reading attribute '" + n + "'");
        text.precision(17);
        text << v;
      } else if (H5Tget_sign(type.get()) == H5T_SGN_NONE) {
        unsigned long long v = 0;
        c.check(H5Aread(attr.get(), H5T_NATIVE_ULLONG, &v), "reading attribute '" + n + "'");
        text << v;
      } else {
        long long v = 0;
        c.check(H5Aread(attr.get(), H5T_NATIVE_LLONG, &v), "reading attribute '" + n + "'");
        text << v;
      }
      out.emplace_back(n, text.str());
      continue;
    }
    out.emplace_back(n, read_string_attribute(c, root.get(), n, "the root group"));
  }
  return out;
}

// ------------------------------------------------------------ groups of columns

namespace {

void write_text_dataset(const Ctx& c, hid_t group, const std::string& name, const std::string& where,
                        const std::vector<std::string>& values) {
  const std::string op = "writing dataset '" + where + "'";
  const hsize_t dims[1] = {values.size()};
  Handle type = utf8_vlen_string_type(c);
  Handle space(c.check_id(H5Screate_simple(1, dims, nullptr), op), H5Sclose);
  Handle lcpl = plist(c, H5P_LINK_CREATE, op.c_str());
  c.check(H5Pset_char_encoding(lcpl.get(), H5T_CSET_UTF8), op);
  Handle dset(c.check_id(H5Dcreate2(group, name.c_str(), type.get(), space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), op),
              H5Dclose);
  std::vector<const char*> p;
  p.reserve(values.size());
  for (const std::string& v : values) p.push_back(v.c_str());
  if (!p.empty()) c.check(H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), op);
}

}  // namespace

void write_groups_h5(const std::filesystem::path& file, const RootAttributes& root_attributes,
                     const std::vector<H5Group>& groups) {
  io::h5::quiet_errors();
  const Ctx c{"write_groups_h5", file};
  require_deflate(c);
  std::set<std::string> paths;
  for (const H5Group& g : groups) {
    if (g.path.empty() || g.path.front() == '/' || g.path.back() == '/' || !paths.insert(g.path).second)
      throw std::invalid_argument("write_groups_h5: group path '" + g.path + "' for '" + file.string() +
                                  "' is empty, absolute, ends in '/' or repeats");
    for (const H5Column& col : g.columns)
      if (col.name.empty() || col.name.find('/') != std::string::npos)
        throw std::invalid_argument("write_groups_h5: bad column name '" + col.name + "' in '" + g.path + "'");
  }
  Handle fcpl = plist(c, H5P_FILE_CREATE, "creating the file-creation property list");
  c.check(H5Pset_attr_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          "enabling attribute creation order on the root group");
  Handle fapl = file_access_plist(c, true);
  std::vector<unsigned char> image;
  {
    Handle f(c.check_id(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), "creating the file"), H5Fclose);
    {
      Handle root(c.check_id(H5Gopen2(f.get(), "/", H5P_DEFAULT), "opening the root group"), H5Gclose);
      for (const auto& [k, v] : root_attributes) write_string_attribute(c, root.get(), k, v, "the root group");
    }
    for (const H5Group& g : groups) {
      const std::string op = "creating group '/" + g.path + "'";
      Handle lcpl = plist(c, H5P_LINK_CREATE, op.c_str());
      c.check(H5Pset_create_intermediate_group(lcpl.get(), 1), op);
      c.check(H5Pset_char_encoding(lcpl.get(), H5T_CSET_UTF8), op);
      Handle gcpl = plist(c, H5P_GROUP_CREATE, op.c_str());
      c.check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), op);
      Handle grp(c.check_id(H5Gcreate2(f.get(), g.path.c_str(), lcpl.get(), gcpl.get(), H5P_DEFAULT), op), H5Gclose);
      for (const H5Column& col : g.columns) {
        const std::string where = "/" + g.path + "/" + col.name;
        if (col.is_text) {
          write_text_dataset(c, grp.get(), col.name, where, col.text);
        } else {
          Handle d = write_f64_dataset(c, grp.get(), col.name, where, col.numbers);
          if (!col.units.empty()) write_string_attribute(c, d.get(), "units", col.units, "'" + where + "'");
        }
      }
    }
    c.check(H5Fflush(f.get(), H5F_SCOPE_GLOBAL), "flushing the file");
    const ssize_t size = H5Fget_file_image(f.get(), nullptr, 0);
    if (size < 0) c.fail("sizing the file image");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(f.get(), image.data(), image.size()) < 0) c.fail("copying the file image");
    c.check(f.close(), "closing the file");
  }
  io::write_file_atomically(file, image.data(), image.size(), "write_groups_h5");
}

H5Group read_group_h5(const std::filesystem::path& file, const std::string& path) {
  io::h5::quiet_errors();
  const Ctx c{"read_group_h5", file};
  Handle f = open_for_reading(c);
  htri_t has = H5Lexists(f.get(), path.c_str(), H5P_DEFAULT);
  if (has <= 0) throw OutputError(c.api + ": '" + file.string() + "' has no group '/" + path + "'");
  Handle grp(c.check_id(H5Gopen2(f.get(), path.c_str(), H5P_DEFAULT), "opening '/" + path + "'"), H5Gclose);
  H5G_info_t info;
  c.check(H5Gget_info(grp.get(), &info), "listing '/" + path + "'");
  const H5_index_t index = tracks_link_order(grp.get()) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  H5Group g;
  g.path = path;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const std::string op = "listing '/" + path + "'";
    const ssize_t len = H5Lget_name_by_idx(grp.get(), ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) c.fail(op);
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    if (H5Lget_name_by_idx(grp.get(), ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0) c.fail(op);
    name.resize(static_cast<std::size_t>(len));
    {
      Handle obj(c.check_id(H5Oopen(grp.get(), name.c_str(), H5P_DEFAULT), op), H5Oclose);
      if (H5Iget_type(obj.get()) != H5I_DATASET) continue;
    }
    const std::string rop = "reading '/" + path + "/" + name + "'";
    Handle dset(c.check_id(H5Dopen2(grp.get(), name.c_str(), H5P_DEFAULT), rop), H5Dclose);
    Handle ftype(c.check_id(H5Dget_type(dset.get()), rop), H5Tclose);
    Handle space(c.check_id(H5Dget_space(dset.get()), rop), H5Sclose);
    hsize_t n = 0;
    if (H5Sget_simple_extent_ndims(space.get()) != 1) throw OutputError(c.api + ": " + rop + ": not 1-D");
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    H5Column col;
    col.name = name;
    if (H5Tget_class(ftype.get()) == H5T_STRING) {
      col.is_text = true;
      Handle mtype = utf8_vlen_string_type(c);
      std::vector<char*> p(n, nullptr);
      if (n) c.check(H5Dread(dset.get(), mtype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), rop);
      for (char* s : p) col.text.emplace_back(s ? s : "");
      if (n) H5Dvlen_reclaim(mtype.get(), space.get(), H5P_DEFAULT, p.data());
    } else {
      col.numbers.resize(n);
      if (n) c.check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, col.numbers.data()), rop);
      if (H5Aexists(dset.get(), "units") > 0) col.units = read_string_attribute(c, dset.get(), "units", "'" + rop + "'");
    }
    g.columns.push_back(std::move(col));
  }
  return g;
}

}  // namespace sixdof
