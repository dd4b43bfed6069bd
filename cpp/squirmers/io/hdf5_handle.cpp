#include "squirmers/io/hdf5_handle.hpp"

#include <stdexcept>

namespace squirmers::io {

namespace {
void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}
void close(hid_t id) {
  if (id < 0) return;
  switch (H5Iget_type(id)) {
    case H5I_FILE: H5Fclose(id); break;
    case H5I_GROUP: H5Gclose(id); break;
    case H5I_DATASET: H5Dclose(id); break;
    case H5I_ATTR: H5Aclose(id); break;
    case H5I_DATASPACE: H5Sclose(id); break;
    case H5I_DATATYPE: H5Tclose(id); break;
    case H5I_GENPROP_LST: H5Pclose(id); break;
    default: break;
  }
}
}  // namespace

Handle::Handle(hid_t id, const std::string& what) : id_(id) {
  if (id < 0) throw std::runtime_error("HDF5: " + what + " failed");
}
Handle::~Handle() { close(id_); }
Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    close(id_);
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

std::string error_detail() {
  std::string detail;
  // Walking upwards, entry 0 is where the library detected the error.
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &detail);
  return detail;
}

bool exists(hid_t loc, const std::string& path) {
  std::string::size_type pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (!part.empty() && part != "/" && H5Lexists(loc, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

Handle open_group(hid_t loc, const std::string& path) {
  return Handle(H5Gopen2(loc, path.c_str(), H5P_DEFAULT), "opening group " + path);
}
Handle open_dataset(hid_t loc, const std::string& path) {
  return Handle(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), "opening dataset " + path);
}

namespace {
Handle open_attr(hid_t obj, const std::string& name) {
  if (!has_attr(obj, name)) throw std::runtime_error("HDF5: attribute " + name + " is missing");
  return Handle(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "opening attribute " + name);
}
hssize_t attr_size(hid_t attr) {
  Handle space(H5Aget_space(attr), "attribute space");
  return H5Sget_simple_extent_npoints(space);
}
template <class T>
void write_attr(hid_t obj, const std::string& name, hid_t type, T v) {
  if (has_attr(obj, name)) {
    Handle a = open_attr(obj, name);
    check(H5Awrite(a, type, &v), "writing attribute " + name);
    return;
  }
  Handle space(H5Screate(H5S_SCALAR), "scalar space");
  Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
           "creating attribute " + name);
  check(H5Awrite(a, type, &v), "writing attribute " + name);
}
}  // namespace

std::vector<double> read_attr_doubles(hid_t obj, const std::string& name) {
  Handle a = open_attr(obj, name);
  Handle type(H5Aget_type(a), "attribute type");
  const H5T_class_t cls = H5Tget_class(type);
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    throw std::runtime_error("attribute " + name + " must be numeric");
  std::vector<double> v(static_cast<size_t>(attr_size(a)));
  check(H5Aread(a, H5T_NATIVE_DOUBLE, v.data()), "reading attribute " + name);
  return v;
}

double read_attr_double(hid_t obj, const std::string& name) {
  const auto v = read_attr_doubles(obj, name);
  if (v.size() != 1) throw std::runtime_error("attribute " + name + " must be a scalar");
  return v[0];
}

std::int64_t read_attr_int(hid_t obj, const std::string& name) {
  Handle a = open_attr(obj, name);
  Handle type(H5Aget_type(a), "attribute type");
  if (H5Tget_class(type) != H5T_INTEGER || attr_size(a) != 1)
    throw std::runtime_error("attribute " + name + " must be an integer scalar");
  std::int64_t v = 0;
  check(H5Aread(a, H5T_NATIVE_INT64, &v), "reading attribute " + name);
  return v;
}

std::string read_attr_string(hid_t obj, const std::string& name) {
  Handle a = open_attr(obj, name);
  Handle type(H5Aget_type(a), "attribute type");
  if (H5Tget_class(type) != H5T_STRING || attr_size(a) != 1)
    throw std::runtime_error("attribute " + name + " must be a string");
  if (H5Tis_variable_str(type) > 0) {
    Handle mem(H5Tcopy(H5T_C_S1), "string type");
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5Tget_cset(type));
    char* p = nullptr;
    check(H5Aread(a, mem, &p), "reading attribute " + name);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const size_t n = H5Tget_size(type);
  std::string s(n, '\0');
  check(H5Aread(a, type, s.data()), "reading attribute " + name);
  return s.substr(0, s.find('\0'));
}

void write_attr_double(hid_t obj, const std::string& name, double v) {
  write_attr(obj, name, H5T_NATIVE_DOUBLE, v);
}
void write_attr_int(hid_t obj, const std::string& name, std::int64_t v) {
  write_attr(obj, name, H5T_NATIVE_INT64, v);
}

std::vector<hsize_t> shape(hid_t dset) {
  Handle space(H5Dget_space(dset), "dataset space");
  const int nd = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(nd, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

std::vector<double> read_doubles(hid_t dset) {
  hsize_t n = 1;
  for (hsize_t d : shape(dset)) n *= d;
  std::vector<double> v(n);
  if (n) check(H5Dread(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "reading dataset");
  return v;
}

void write_doubles(hid_t dset, const double* data) {
  check(H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing dataset");
}

void set_rows(hid_t dset, hsize_t rows) {
  auto dims = shape(dset);
  if (dims.empty()) throw std::runtime_error("HDF5: cannot resize a scalar dataset");
  dims[0] = rows;
  check(H5Dset_extent(dset, dims.data()), "resizing dataset");
}

void append_row(hid_t dset, hid_t memtype, const void* data) {
  auto dims = shape(dset);
  const hsize_t row = dims.at(0);
  set_rows(dset, row + 1);
  Handle file_space(H5Dget_space(dset), "dataset space");
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = row;
  count[0] = 1;
  check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
        "selecting row");
  Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), "row space");
  check(H5Dwrite(dset, memtype, mem_space, file_space, H5P_DEFAULT, data), "appending row");
}

}  // namespace squirmers::io
