#include "batch/chunk_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "batch/chunk_codec.hpp"
#include "batch/fault_points.hpp"

namespace sixdof::batch {
namespace {

constexpr char kFileMagic[8] = {'S', 'X', 'J', 'O', 'U', 'R', 'N', '1'};
constexpr std::size_t kFileHeader = 16;
constexpr std::uint32_t kRecordMagic = 0x43525853;  // "SXRC"
constexpr std::size_t kRecordHeader = 40;
// A record larger than this is damage, not data (a chunk is at most ~1 MiB
// per signal, docs/batch.md).
constexpr std::uint64_t kMaxPayload = std::uint64_t{1} << 34;

std::string os_error(int err) { return std::strerror(err); }

void put(std::vector<unsigned char>& b, const void* p, std::size_t n) {
  const auto* c = static_cast<const unsigned char*>(p);
  b.insert(b.end(), c, c + n);
}
template <class T>
void put_value(std::vector<unsigned char>& b, T v) {
  put(b, &v, sizeof v);
}

// Reads fixed-size values out of a byte range, refusing to run past it.
struct Reader {
  const unsigned char* p;
  std::size_t left;
  const std::string& what;
  void get(void* out, std::size_t n) {
    if (n > left) throw StoreError(what + ": a record is shorter than its contents say");
    std::memcpy(out, p, n);
    p += n;
    left -= n;
  }
  template <class T>
  T value() {
    T v{};
    get(&v, sizeof v);
    return v;
  }
};

struct Header {
  std::uint32_t magic, block;
  std::uint64_t chunk;
  std::uint32_t variants, signals;
  std::uint64_t payload;
  std::uint32_t payload_crc, header_crc;
};
static_assert(sizeof(Header) == kRecordHeader);

bool read_exact(int fd, void* buf, std::size_t n, std::uint64_t offset) {
  auto* c = static_cast<unsigned char*>(buf);
  while (n > 0) {
    const ssize_t r = ::pread(fd, c, n, static_cast<off_t>(offset));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    c += r;
    n -= static_cast<std::size_t>(r);
    offset += static_cast<std::uint64_t>(r);
  }
  return true;
}

std::vector<JournalVariant> parse_variants(Reader& r, std::uint32_t count) {
  std::vector<JournalVariant> out(count);
  for (JournalVariant& v : out) {
    v.index = r.value<std::uint64_t>();
    const auto s = r.value<std::int8_t>();
    if (s < 1 || s > 2) throw StoreError(r.what + ": a record's variant status is " + std::to_string(s));
    v.status = static_cast<VariantStatus>(s);
    const auto len = r.value<std::uint32_t>();
    if (len > r.left) throw StoreError(r.what + ": a record is shorter than its contents say");
    v.message.assign(reinterpret_cast<const char*>(r.p), len);
    r.p += len;
    r.left -= len;
  }
  return out;
}

// The reference to a record whose checksums matched.
RecordRef reference_of(const Header& h, const unsigned char* payload, std::uint64_t offset, const std::string& file) {
  Reader r{payload, h.payload, file};
  RecordRef ref{h.block, h.chunk, offset, kRecordHeader + h.payload, parse_variants(r, h.variants), {}, {}};
  for (std::uint32_t k = 0; k < h.signals; ++k) ref.signal_size.push_back(r.value<std::uint64_t>());
  std::uint64_t at = offset + kRecordHeader + (h.payload - r.left);
  for (std::uint64_t size : ref.signal_size) {
    if (size > r.left) throw StoreError(file + ": a record is shorter than its contents say");
    ref.signal_offset.push_back(at);
    at += size;
    r.left -= size;
  }
  return ref;
}

}  // namespace

std::vector<unsigned char> encode_record(const ChunkRecord& rec) {
  std::vector<unsigned char> payload;
  for (const JournalVariant& v : rec.variants) {
    put_value(payload, v.index);
    put_value(payload, static_cast<std::int8_t>(v.status));
    put_value(payload, static_cast<std::uint32_t>(v.message.size()));
    put(payload, v.message.data(), v.message.size());
  }
  for (const auto& c : rec.signal_chunks) put_value(payload, static_cast<std::uint64_t>(c.size()));
  for (const auto& c : rec.signal_chunks) put(payload, c.data(), c.size());
  Header h{kRecordMagic, rec.block, rec.chunk, static_cast<std::uint32_t>(rec.variants.size()),
           static_cast<std::uint32_t>(rec.signal_chunks.size()), payload.size(),
           codec::crc32(payload.data(), payload.size()), 0};
  h.header_crc = codec::crc32(&h, kRecordHeader - sizeof h.header_crc);
  std::vector<unsigned char> out;
  out.reserve(kRecordHeader + payload.size());
  put(out, &h, sizeof h);
  put(out, payload.data(), payload.size());
  return out;
}

Journal Journal::create(const std::filesystem::path& file, std::uint64_t store_id) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw StoreError(file.string() + ": cannot create the journal: " + os_error(errno));
  Journal j(file, fd);
  std::vector<unsigned char> h;
  put(h, kFileMagic, sizeof kFileMagic);
  put_value(h, store_id);
  j.append(h);
  j.records_.clear();
  return j;
}

Journal Journal::open(const std::filesystem::path& file, std::uint64_t store_id, bool for_append) {
  const int fd = ::open(file.c_str(), (for_append ? O_RDWR : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw StoreError(file.string() + ": cannot open the journal: " + os_error(errno));
  Journal j(file, fd);
  unsigned char fh[kFileHeader];
  std::uint64_t id = 0;
  if (!read_exact(fd, fh, sizeof fh, 0) || std::memcmp(fh, kFileMagic, sizeof kFileMagic) != 0)
    throw StoreError(file.string() + ": not a sixdof journal");
  std::memcpy(&id, fh + sizeof kFileMagic, sizeof id);
  if (id != store_id) throw StoreError(file.string() + ": the journal of another store (its identity differs)");
  std::uint64_t at = kFileHeader;
  std::vector<unsigned char> payload;
  for (;;) {
    Header h{};
    if (!read_exact(fd, &h, sizeof h, at)) break;
    if (h.magic != kRecordMagic || h.header_crc != codec::crc32(&h, kRecordHeader - sizeof h.header_crc) ||
        h.payload > kMaxPayload)
      break;
    payload.resize(h.payload);
    if (!read_exact(fd, payload.data(), payload.size(), at + kRecordHeader) ||
        codec::crc32(payload.data(), payload.size()) != h.payload_crc)
      break;
    j.records_.push_back(reference_of(h, payload.data(), at, file.string()));
    at += kRecordHeader + h.payload;
  }
  j.end_ = at;
  // What follows the last whole record is a write a kill interrupted.
  if (for_append && ::ftruncate(fd, static_cast<off_t>(at)) != 0)
    throw StoreError(file.string() + ": cannot cut the journal's torn tail: " + os_error(errno));
  return j;
}

Journal::Journal(Journal&& o) noexcept
    : file_(std::move(o.file_)), fd_(o.fd_), end_(o.end_), records_(std::move(o.records_)) {
  o.fd_ = -1;
}
Journal& Journal::operator=(Journal&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    file_ = std::move(o.file_);
    fd_ = o.fd_;
    end_ = o.end_;
    records_ = std::move(o.records_);
    o.fd_ = -1;
  }
  return *this;
}
Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<unsigned char> Journal::read_raw(const RecordRef& ref) const {
  std::vector<unsigned char> b(ref.size);
  if (!read_exact(fd_, b.data(), b.size(), ref.offset))
    throw StoreError(file_.string() + ": a record ends past the end of the journal");
  return b;
}

std::vector<unsigned char> Journal::read_signal(const RecordRef& ref, std::size_t k) const {
  if (k >= ref.signal_size.size()) throw StoreError(file_.string() + ": a record lacks signal " + std::to_string(k));
  std::vector<unsigned char> b(ref.signal_size[k]);
  if (!read_exact(fd_, b.data(), b.size(), ref.signal_offset[k]))
    throw StoreError(file_.string() + ": a record ends past the end of the journal");
  return b;
}

ChunkRecord Journal::read(const RecordRef& ref) const {
  const std::vector<unsigned char> b = read_raw(ref);
  Header h{};
  std::memcpy(&h, b.data(), sizeof h);
  if (codec::crc32(b.data() + kRecordHeader, b.size() - kRecordHeader) != h.payload_crc)
    throw StoreError(file_.string() + ": a record's checksum does not match (the journal changed on disk)");
  Reader r{b.data() + kRecordHeader, b.size() - kRecordHeader, file_.string()};
  ChunkRecord rec;
  rec.block = h.block;
  rec.chunk = h.chunk;
  rec.variants = parse_variants(r, h.variants);
  std::vector<std::uint64_t> sizes(h.signals);
  for (auto& s : sizes) s = r.value<std::uint64_t>();
  for (std::uint64_t s : sizes) {
    if (s > r.left) throw StoreError(file_.string() + ": a record is shorter than its contents say");
    rec.signal_chunks.emplace_back(r.p, r.p + s);
    r.p += s;
    r.left -= s;
  }
  return rec;
}

void Journal::append(const std::vector<unsigned char>& encoded) {
  std::size_t done = 0;
  while (done < encoded.size()) {
    // The fault tests' torn record: half of it on disk when the process dies.
    const std::size_t piece = end_ >= kFileHeader && done == 0 ? encoded.size() / 2 : encoded.size() - done;
    if (done > 0 && done == encoded.size() / 2) fault_point("record-torn");
    const ssize_t w = ::pwrite(fd_, encoded.data() + done, piece, static_cast<off_t>(end_ + done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = w < 0 ? errno : ENOSPC;
      // The partial record is cut off so that the next append starts clean
      // (if even that fails, the next open() cuts it: it is not whole).
      [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(end_));
      throw StoreError(file_.string() + ": cannot write: " + os_error(err));
    }
    done += static_cast<std::size_t>(w);
  }
  if (end_ >= kFileHeader) {  // a record (the file header is the first append)
    Header h{};
    if (encoded.size() < kRecordHeader) throw StoreError(file_.string() + ": appending a truncated record");
    std::memcpy(&h, encoded.data(), sizeof h);
    if (h.payload != encoded.size() - kRecordHeader) throw StoreError(file_.string() + ": appending a damaged record");
    records_.push_back(reference_of(h, encoded.data() + kRecordHeader, end_, file_.string()));
  }
  end_ += encoded.size();
}

void Journal::sync() {
  if (::fdatasync(fd_) != 0 && errno != EINVAL && errno != EROFS)
    throw StoreError(file_.string() + ": cannot sync: " + os_error(errno));
}

}  // namespace sixdof::batch
