// Thin RAII helpers over the HDF5 C API: files, groups, typed 1-D/2-D datasets, attributes.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::h5 {

/// Owns one HDF5 identifier and closes it with the right function.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Gives up ownership: the caller closes the identifier.
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  void reset();
  hid_t id_ = -1;
};

Handle create_file(const std::filesystem::path& path);  // truncates
/// Writes what HDF5 still buffers for a file and closes it; throws naming the file and the
/// system's reason ("No space left on device") when the disk refuses the data. Every file
/// written must end here: a close in a destructor cannot report a failed write.
void close_file(Handle& file, const std::filesystem::path& path);
/// Flushes an open file the same way (the file stays open).
void flush_file(hid_t file, const std::filesystem::path& path);
/// The reason of the most recent HDF5 failure in this thread: the system's error text where
/// a read or write failed (errno), else HDF5's own description.
std::string last_error();
Handle open_file(const std::filesystem::path& path, bool writable = false);
Handle create_group(hid_t parent, const std::string& name);
Handle open_group(hid_t parent, const std::string& name);
bool exists(hid_t parent, const std::string& path);
/// Names of the links in a group, in name order.
std::vector<std::string> list(hid_t group);

/// Writes a dataset of shape (rows) or (rows, cols) (cols == 0 means 1-D), with a "unit"
/// attribute when unit is not empty.
void write(hid_t parent, const std::string& name, const std::vector<double>& data, size_t cols,
           const std::string& unit = "");
void write(hid_t parent, const std::string& name, const std::vector<float>& data, size_t cols,
           const std::string& unit = "");
void write(hid_t parent, const std::string& name, const std::vector<int32_t>& data, size_t cols,
           const std::string& unit = "");

/// Shape of a dataset: {rows} or {rows, cols}.
std::vector<size_t> shape(hid_t parent, const std::string& name);
std::vector<double> read_double(hid_t parent, const std::string& name);
std::vector<int32_t> read_int(hid_t parent, const std::string& name);
/// True if the dataset stores integers.
bool is_integer(hid_t parent, const std::string& name);

void set_attr(hid_t obj, const std::string& name, const std::string& value);
void set_attr(hid_t obj, const std::string& name, double value);
bool has_attr(hid_t obj, const std::string& name);
std::string attr_string(hid_t obj, const std::string& name);
double attr_double(hid_t obj, const std::string& name);
/// The "unit" attribute of a dataset, "" if none.
std::string dataset_unit(hid_t parent, const std::string& name);

}  // namespace vsph::h5
