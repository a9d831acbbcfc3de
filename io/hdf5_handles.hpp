// What both HDF5 users (outputs/hdf5_store.cpp, batch/batch_store.cpp)
// share: an owning handle for any HDF5 identifier and the text of the
// thread's HDF5 error stack. Include only from .cpp files: HDF5 stays out of
// the public headers.
#pragma once
#include <hdf5.h>

#include <string>

namespace sixdof::io::h5 {

// Owns one HDF5 identifier and closes it with the function it was given.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  // Closes, ignoring the result and clearing the error stack: a failing
  // close during unwinding must not leak into later messages.
  void reset();
  // Closes now and reports the status (H5Fclose is where buffered data
  // reach the disk, so its result matters).
  herr_t close();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Turns off HDF5's printing of error stacks to stderr; per thread in
// thread-safe builds, hence on every entry point.
void quiet_errors();

// The current error stack of this thread as one line: the API-level entry
// and, if different, the innermost one in brackets, each "func(): desc".
// Clears the stack. Call right after the failing call (every HDF5 API call
// resets the stack on entry).
std::string error_text();

// Why the last HDF5 call failed, shortest form: the operating system's
// reason when the file driver reports one ("No space left on device"), else
// the API-level description. Clears the stack.
std::string error_reason();

}  // namespace sixdof::io::h5
