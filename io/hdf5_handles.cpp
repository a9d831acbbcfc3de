#include "io/hdf5_handles.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace sixdof::io::h5 {

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && closer_) {
    closer_(id_);
    H5Eclear2(H5E_DEFAULT);
  }
  id_ = H5I_INVALID_HID;
}

herr_t Handle::close() {
  herr_t s = 0;
  if (id_ >= 0 && closer_) s = closer_(id_);
  id_ = H5I_INVALID_HID;
  return s;
}

void quiet_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace {

struct Entry {
  std::string func, desc;
};

// The stack from the API function down (H5E_WALK_DOWNWARD), then cleared.
std::vector<Entry> take_error_stack() {
  std::vector<Entry> stack;
  auto collect = [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
    static_cast<std::vector<Entry>*>(data)->push_back({e->func_name ? e->func_name : "", e->desc ? e->desc : ""});
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect, &stack);
  H5Eclear2(H5E_DEFAULT);
  return stack;
}

}  // namespace

std::string error_text() {
  const std::vector<Entry> stack = take_error_stack();
  if (stack.empty()) return "unknown HDF5 error";
  auto line = [](const Entry& e) {
    std::string text;
    if (!e.func.empty()) text += e.func + "(): ";
    text += e.desc.empty() ? "(no description)" : e.desc;
    std::replace(text.begin(), text.end(), '\n', ' ');  // sec2 messages embed ctime()
    return text;
  };
  const std::string api_level = line(stack.front()), innermost = line(stack.back());
  return innermost == api_level ? api_level : api_level + " [" + innermost + "]";
}

std::string error_reason() {
  const std::vector<Entry> stack = take_error_stack();
  constexpr const char* kOsMarker = "error message = '";  // how the sec2 driver quotes strerror()
  std::string os;
  for (const Entry& e : stack) {
    const auto at = e.desc.find(kOsMarker);
    if (at == std::string::npos) continue;
    const auto from = at + std::strlen(kOsMarker);
    os = e.desc.substr(from, e.desc.find('\'', from) - from);
  }
  if (!os.empty()) return os;
  return stack.empty() || stack.front().desc.empty() ? "HDF5 error" : stack.front().desc;
}

}  // namespace sixdof::io::h5
