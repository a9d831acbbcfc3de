// HDF5 store for a recorded TimeHistory (HDF5 C API; HDF5 stays a private
// dependency of sixdof_outputs, nothing HDF5 leaks through this header).
//
// File layout:
//   /                      root group; one scalar UTF-8 variable-length
//                          string attribute per `root_attributes` entry
//                          (case_id, sixdof version, scenario TOML text,
//                          integrator, step, data dir, ... as the caller
//                          passes them), in the caller's order
//   /signals               group, links tracked in creation order
//   /signals/time          1-D float64, attribute units = "s"
//   /signals/<name>        1-D float64 per signal, attribute units = <unit>
// Every dataset is chunked (at most 16384 samples per chunk, unlimited max
// size so a resumed run can extend it) with the shuffle + deflate(4) filters.
// Values are stored as IEEE little-endian doubles: bit-exact round trip.
//
// The file is built in memory (HDF5 core driver, no backing store) and then
// written by the same atomic protocol as write_nesc_csv: "<file>.tmp",
// fsync, rename. So HDF5 itself never touches the disk when writing; disk
// errors (ENOSPC, EFBIG, EIO, ...) are reported with errno like the CSV
// writer's, and no half-closed HDF5 file is left registered in the library.
// Memory cost: one copy of the (compressed) file image.
// HDF5's automatic error printing is switched off (H5Eset_auto2) for the
// calling thread; every HDF5 failure becomes OutputError naming the file,
// the operation and the HDF5 error stack (API-level and innermost entry).
// No partial file is ever left under the final name.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/recording/time_history.hpp"
#include "outputs/nesc_csv_writer.hpp"  // OutputError, atomic-file helpers

namespace sixdof {

using RootAttributes = std::vector<std::pair<std::string, std::string>>;

// Throws std::invalid_argument for an inconsistent TimeHistory (see
// write_nesc_csv), a signal named "time", a duplicate signal name, a name
// containing '/', or an empty/duplicate root attribute key.
// Throws OutputError on any HDF5 / file-system failure.
void write_time_history_h5(const std::filesystem::path& file, const TimeHistory& th,
                           const RootAttributes& root_attributes);

// Reads back what write_time_history_h5 wrote: names and units in the
// original order (creation order; name order for files without it), time_s
// from /signals/time. A missing units attribute reads as "". Throws
// OutputError if the file cannot be opened or is not laid out as above.
TimeHistory read_time_history_h5(const std::filesystem::path& file);

// The root attributes, in creation order when tracked: strings as they are,
// scalar numbers as text (integers exactly, floating point to 17 digits).
RootAttributes read_root_attributes_h5(const std::filesystem::path& file);

// Groups of 1-D columns in one file (the explain store, docs/explain.md):
//   /<path>/<column>   float64 (chunked, compressed; attribute units when
//                      given) or UTF-8 variable-length strings
// Paths are relative ("table", "series/atmos-09/02/altitudeMsl_ft");
// intermediate groups are created. Same in-memory build and atomic write as
// write_time_history_h5; std::invalid_argument for an empty, absolute or
// repeated path or a column name with '/'; OutputError on HDF5/disk failure.
struct H5Column {
  std::string name;
  bool is_text = false;
  std::vector<std::string> text;
  std::vector<double> numbers;
  std::string units;
};
struct H5Group {
  std::string path;
  std::vector<H5Column> columns;
};
void write_groups_h5(const std::filesystem::path& file, const RootAttributes& root_attributes,
                     const std::vector<H5Group>& groups);
// The datasets directly in /<path>, in creation order. OutputError if absent.
H5Group read_group_h5(const std::filesystem::path& file, const std::string& path);

namespace detail {
// The complete HDF5 file image write_time_history_h5 would write; `label`
// names the file in error messages. Same exceptions as the writer, minus
// the disk ones. Exposed for tests (e.g. writing an image to /dev/full).
std::vector<unsigned char> time_history_h5_image(const TimeHistory& th, const RootAttributes& root_attributes,
                                                 const std::filesystem::path& label);
}  // namespace detail

}  // namespace sixdof
