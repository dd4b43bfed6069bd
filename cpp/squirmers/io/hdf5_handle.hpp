// Thin RAII over the HDF5 C library (hid_t handles) and the few typed reads and writes the
// run file needs. Every failure throws std::runtime_error naming the file object.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace squirmers::io {

// Owns one hid_t and closes it with the right H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id, const std::string& what);
  ~Handle();
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t id() const { return id_; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

// The most specific message on HDF5's error stack of this thread (after a failed call:
// e.g. "truncated file: eof = …"), "" if the stack is empty.
std::string error_detail();

bool exists(hid_t loc, const std::string& path);        // link path (each level checked)
bool has_attr(hid_t obj, const std::string& name);
Handle open_group(hid_t loc, const std::string& path);
Handle open_dataset(hid_t loc, const std::string& path);

// Attributes of one object: scalars, fixed-length numeric vectors and strings (any HDF5
// string type on read; variable-length UTF-8 on write). Writing replaces an attribute of
// the same shape in place.
double read_attr_double(hid_t obj, const std::string& name);
std::int64_t read_attr_int(hid_t obj, const std::string& name);
std::vector<double> read_attr_doubles(hid_t obj, const std::string& name);
std::string read_attr_string(hid_t obj, const std::string& name);
void write_attr_double(hid_t obj, const std::string& name, double v);
void write_attr_int(hid_t obj, const std::string& name, std::int64_t v);

// Dataset shape; whole-dataset reads and writes of float64 / int64.
std::vector<hsize_t> shape(hid_t dset);
std::vector<double> read_doubles(hid_t dset);
void write_doubles(hid_t dset, const double* data);
// Append one row (all dimensions but the first given by data's size) to a chunked,
// resizable dataset; set the first extent.
void append_row(hid_t dset, hid_t memtype, const void* data);
void set_rows(hid_t dset, hsize_t rows);

}  // namespace squirmers::io
