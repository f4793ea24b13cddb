// HDF5 C-API helpers under the typed HDF5 layer (hdf5_io.h): an identifier closed at scope exit, HDF5's own error
// printing switched off (its failures become rodflow errors naming the file), and a test for a
// path whose intermediate groups may be missing.
#pragma once
#include <hdf5.h>

#include <string>

namespace rodflow::hdf5 {

// One HDF5 identifier (file, group, dataset, dataspace, type, property list), closed by its
// closer at scope exit; movable, not copyable.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Gives up ownership: the caller closes the identifier (exactly once).
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  void reset() {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  herr_t (*closer_)(hid_t) = nullptr;
};

// HDF5 prints its error stack on stderr unless told not to: every caller turns failures into
// DataError itself, so the printing is switched off. The thread-safe HDF5 keeps that setting
// per thread, so every entry point of the HDF5 layer calls this (once per thread is enough).
inline void silence_errors() {
  thread_local const bool silenced = H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0;
  (void)silenced;
}

// True when every component of the absolute or relative path exists below loc (H5Lexists on
// the full path fails when an intermediate group is missing).
inline bool link_exists(hid_t loc, const std::string& path) {
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    const std::size_t next = path.find('/', pos + 1);
    const std::string part = path.substr(0, next);
    if (!part.empty() && part != "/" && H5Lexists(loc, part.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

}  // namespace rodflow::hdf5
