#include "outputs/nesc_csv_writer.hpp"

#include "io/csv.hpp"

namespace sixdof {
namespace detail {

void validate_time_history(const TimeHistory& th, const std::string& what_for) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("invalid time history for '" + what_for + "': " + why);
  };
  if (th.names.size() != th.columns.size())
    fail(std::to_string(th.names.size()) + " names but " + std::to_string(th.columns.size()) + " columns");
  if (!th.units.empty() && th.units.size() != th.names.size())
    fail(std::to_string(th.units.size()) + " units for " + std::to_string(th.names.size()) + " names");
  for (std::size_t k = 0; k < th.columns.size(); ++k) {
    if (th.columns[k].size() != th.time_s.size())
      fail("column '" + th.names[k] + "' has " + std::to_string(th.columns[k].size()) + " samples, time has " +
           std::to_string(th.time_s.size()));
    const std::string& n = th.names[k];
    if (n.empty()) fail("column " + std::to_string(k) + " has an empty name");
    if (n.find_first_of(",\"\r\n") != std::string::npos) fail("column name '" + n + "' contains , \" CR or LF");
  }
}

namespace {

class FdWriter {
 public:
  FdWriter(int fd, const std::string& name) : fd_(fd), name_(name) { buf_.reserve(kFlushAt + 4096); }
  std::string& buffer() { return buf_; }
  void maybe_flush() {
    if (buf_.size() >= kFlushAt) flush();
  }
  void flush() {
    io::write_all_to_fd(fd_, buf_.data(), buf_.size(), "write_nesc_csv", name_);
    buf_.clear();
  }

 private:
  static constexpr std::size_t kFlushAt = 1 << 20;
  int fd_;
  std::string name_;
  std::string buf_;
};

}  // namespace

void write_nesc_csv_to_fd(int fd, const TimeHistory& th, const std::string& name_for_errors) {
  FdWriter w(fd, name_for_errors);
  std::string& b = w.buffer();
  b += "time";
  for (const auto& n : th.names) {
    b += ',';
    b += n;
  }
  b += '\n';
  const std::size_t rows = th.time_s.size();
  for (std::size_t i = 0; i < rows; ++i) {
    io::append_shortest_number(b, th.time_s[i]);
    for (const auto& col : th.columns) {
      b += ',';
      io::append_shortest_number(b, col[i]);
    }
    b += '\n';
    w.maybe_flush();
  }
  w.flush();
}

}  // namespace detail

void write_nesc_csv(const std::filesystem::path& file, const TimeHistory& th) {
  detail::validate_time_history(th, file.string());
  io::write_atomically(file, "write_nesc_csv",
                       [&](int fd, const std::string& desc) { detail::write_nesc_csv_to_fd(fd, th, desc); });
}

}  // namespace sixdof
