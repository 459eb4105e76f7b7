#include "valvesph/core/h5.hpp"

#include "h5_deflate.hpp"
#include "valvesph/core/check.hpp"

namespace vsph::h5 {
namespace {

constexpr hsize_t kChunkRows = 4096;  // a few chunks per field of a 25 k particle body

struct SilenceErrors {
  SilenceErrors() {
    // No library shutdown at exit: after a failed write (a full disk) HDF5 1.10 keeps the file
    // it could not close and crashes closing it again at exit, hiding the stage's error. Every
    // file is closed by its Handle before then.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const SilenceErrors g_silence;  // errors become exceptions below, not HDF5's stack dumps

template <class T>
hid_t mem_type();
template <>
hid_t mem_type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
hid_t mem_type<float>() {
  return H5T_NATIVE_FLOAT;
}
template <>
hid_t mem_type<int32_t>() {
  return H5T_NATIVE_INT32;
}

template <class T>
void write_t(hid_t parent, const std::string& name, const std::vector<T>& data, size_t cols,
             const std::string& unit) {
  hsize_t dims[2] = {cols ? data.size() / cols : data.size(), cols};
  VSPH_CHECK(cols == 0 || data.size() % cols == 0,
             "HDF5 dataset " << name << ": " << data.size() << " values are not rows of " << cols);
  Handle space(H5Screate_simple(cols ? 2 : 1, dims, nullptr));
  Handle plist(H5Pcreate(H5P_DATASET_CREATE));
  // no creation times in the object headers: the same content gives the same bytes, so a
  // rerun that changes no number changes no hash downstream
  H5Pset_obj_track_times(plist.id(), false);
  // chunks of kChunkRows rows, byte-shuffled and deflated (level 1) on all threads
  // (h5_deflate.hpp), then written as they are. On a 008 mitral output step (7.7 MB) shuffle
  // and deflate give 6.0 MB against 6.2 MB for deflate alone; filtering them on one thread
  // took 0.21 s of the step's 0.23 s.
  const hsize_t chunk_rows = std::min<hsize_t>(dims[0], kChunkRows);
  if (dims[0] > 0) {
    hsize_t chunk[2] = {chunk_rows, cols};
    H5Pset_chunk(plist.id(), cols ? 2 : 1, chunk);
    H5Pset_shuffle(plist.id());
    H5Pset_deflate(plist.id(), 1);
  }
  Handle ds(H5Dcreate2(parent, name.c_str(), mem_type<T>(), space.id(), H5P_DEFAULT, plist.id(),
                       H5P_DEFAULT));
  VSPH_CHECK(ds.valid(), "HDF5: cannot create dataset " << name << " (" << last_error() << ")");
  if (dims[0] > 0) {
    const size_t row_bytes = std::max<size_t>(cols, 1) * sizeof(T);
    const auto chunks =
        detail::shuffle_deflate_chunks(data.data(), dims[0], row_bytes, sizeof(T), chunk_rows, 1);
    for (size_t c = 0; c < chunks.size(); ++c) {
      const hsize_t offset[2] = {hsize_t(c) * chunk_rows, 0};
      VSPH_CHECK(
          H5Dwrite_chunk(ds.id(), H5P_DEFAULT, 0, offset, chunks[c].size(), chunks[c].data()) >= 0,
          "HDF5: cannot write dataset " << name << " (" << last_error() << ")");
    }
  }
  if (!unit.empty()) set_attr(ds.id(), "unit", unit);
}

template <class T>
std::vector<T> read_t(hid_t parent, const std::string& name) {
  Handle ds(H5Dopen2(parent, name.c_str(), H5P_DEFAULT));
  VSPH_CHECK(ds.valid(), "HDF5: dataset " << name << " is missing");
  Handle space(H5Dget_space(ds.id()));
  hssize_t n = H5Sget_simple_extent_npoints(space.id());
  std::vector<T> out(static_cast<size_t>(n));
  if (n > 0)
    VSPH_CHECK(H5Dread(ds.id(), mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0,
               "HDF5: cannot read dataset " << name);
  return out;
}

}  // namespace

void Handle::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE:
      H5Fclose(id_);
      break;
    case H5I_GROUP:
      H5Gclose(id_);
      break;
    case H5I_DATASET:
      H5Dclose(id_);
      break;
    case H5I_DATASPACE:
      H5Sclose(id_);
      break;
    case H5I_DATATYPE:
      H5Tclose(id_);
      break;
    case H5I_ATTR:
      H5Aclose(id_);
      break;
    case H5I_GENPROP_LST:
      H5Pclose(id_);
      break;
    default:
      break;
  }
  id_ = -1;
}

std::string last_error() {
  // The innermost message of HDF5's error stack; the file driver's holds the system's text
  // ("..., errno = 28, error message = 'No space left on device', ...").
  std::string desc, sys;
  struct Found {
    std::string* desc;
    std::string* sys;
  } found{&desc, &sys};
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
        auto* f = static_cast<Found*>(data);
        const std::string d = e->desc ? e->desc : "";
        const std::string key = "error message = '";
        const size_t at = d.find(key);
        if (at != std::string::npos && f->sys->empty())
          *f->sys = d.substr(at + key.size(), d.find('\'', at + key.size()) - at - key.size());
        if (f->desc->empty()) *f->desc = d;
        return 0;
      },
      &found);
  if (!sys.empty()) return sys;
  return desc.empty() ? "unknown HDF5 error" : desc;
}

void flush_file(hid_t file, const std::filesystem::path& path) {
  VSPH_CHECK(H5Fflush(file, H5F_SCOPE_GLOBAL) >= 0,
             path.string() << ": cannot write (" << last_error() << ")");
}

void close_file(Handle& file, const std::filesystem::path& path) {
  if (!file.valid()) return;
  flush_file(file.id(), path);
  const hid_t id = file.release();
  VSPH_CHECK(H5Fclose(id) >= 0, path.string() << ": cannot write (" << last_error() << ")");
}

Handle create_file(const std::filesystem::path& path) {
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_obj_track_times(fcpl.id(), false);  // the root group's header (see write_t)
  Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), H5P_DEFAULT));
  VSPH_CHECK(f.valid(), path.string() << ": cannot create HDF5 file (" << last_error() << ")");
  return f;
}

Handle open_file(const std::filesystem::path& path, bool writable) {
  VSPH_CHECK(std::filesystem::exists(path), path.string() << ": file does not exist");
  Handle f(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT));
  VSPH_CHECK(f.valid(), path.string() << ": not a readable HDF5 file");
  return f;
}

Handle create_group(hid_t parent, const std::string& name) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_obj_track_times(gcpl.id(), false);  // see write_t
  Handle g(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT));
  VSPH_CHECK(g.valid(), "HDF5: cannot create group " << name << " (" << last_error() << ")");
  return g;
}

Handle open_group(hid_t parent, const std::string& name) {
  Handle g(H5Gopen2(parent, name.c_str(), H5P_DEFAULT));
  VSPH_CHECK(g.valid(), "HDF5: group " << name << " is missing");
  return g;
}

bool exists(hid_t parent, const std::string& path) {
  // Check each component so a missing intermediate group is not an error.
  std::string part;
  size_t pos = 0;
  while (pos != std::string::npos) {
    size_t next = path.find('/', pos);
    part = path.substr(0, next);
    if (!part.empty() && H5Lexists(parent, part.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next == std::string::npos ? next : next + 1;
  }
  return true;
}

std::vector<std::string> list(hid_t group) {
  std::vector<std::string> names;
  H5Literate(
      group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* op) -> herr_t {
        static_cast<std::vector<std::string>*>(op)->emplace_back(name);
        return 0;
      },
      &names);
  return names;
}

void write(hid_t p, const std::string& n, const std::vector<double>& d, size_t c,
           const std::string& u) {
  write_t(p, n, d, c, u);
}
void write(hid_t p, const std::string& n, const std::vector<float>& d, size_t c,
           const std::string& u) {
  write_t(p, n, d, c, u);
}
void write(hid_t p, const std::string& n, const std::vector<int32_t>& d, size_t c,
           const std::string& u) {
  write_t(p, n, d, c, u);
}

std::vector<size_t> shape(hid_t parent, const std::string& name) {
  Handle ds(H5Dopen2(parent, name.c_str(), H5P_DEFAULT));
  VSPH_CHECK(ds.valid(), "HDF5: dataset " << name << " is missing");
  Handle space(H5Dget_space(ds.id()));
  int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::vector<double> read_double(hid_t parent, const std::string& name) {
  return read_t<double>(parent, name);
}
std::vector<int32_t> read_int(hid_t parent, const std::string& name) {
  return read_t<int32_t>(parent, name);
}

bool is_integer(hid_t parent, const std::string& name) {
  Handle ds(H5Dopen2(parent, name.c_str(), H5P_DEFAULT));
  VSPH_CHECK(ds.valid(), "HDF5: dataset " << name << " is missing");
  Handle type(H5Dget_type(ds.id()));
  return H5Tget_class(type.id()) == H5T_INTEGER;
}

void set_attr(hid_t obj, const std::string& name, const std::string& value) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.id(), std::max<size_t>(1, value.size()));
  Handle space(H5Screate(H5S_SCALAR));
  Handle a(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT));
  VSPH_CHECK(a.valid(), "HDF5: cannot create attribute " << name << " (" << last_error() << ")");
  std::string v = value.empty() ? std::string(1, '\0') : value;
  VSPH_CHECK(H5Awrite(a.id(), type.id(), v.data()) >= 0,
             "HDF5: cannot write attribute " << name << " (" << last_error() << ")");
}

void set_attr(hid_t obj, const std::string& name, double value) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle space(H5Screate(H5S_SCALAR));
  Handle a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT));
  VSPH_CHECK(a.valid(), "HDF5: cannot create attribute " << name << " (" << last_error() << ")");
  VSPH_CHECK(H5Awrite(a.id(), H5T_NATIVE_DOUBLE, &value) >= 0,
             "HDF5: cannot write attribute " << name << " (" << last_error() << ")");
}

bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

std::string attr_string(hid_t obj, const std::string& name) {
  Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  VSPH_CHECK(a.valid(), "HDF5: attribute " << name << " is missing");
  Handle type(H5Aget_type(a.id()));
  VSPH_CHECK(H5Tget_class(type.id()) == H5T_STRING, "HDF5: attribute " << name << " is not text");
  VSPH_CHECK(!H5Tis_variable_str(type.id()), "HDF5: attribute " << name << " is variable length");
  size_t n = H5Tget_size(type.id());
  std::string s(n, '\0');
  H5Aread(a.id(), type.id(), s.data());
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

double attr_double(hid_t obj, const std::string& name) {
  Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  VSPH_CHECK(a.valid(), "HDF5: attribute " << name << " is missing");
  double v = 0;
  H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v);
  return v;
}

std::string dataset_unit(hid_t parent, const std::string& name) {
  Handle ds(H5Dopen2(parent, name.c_str(), H5P_DEFAULT));
  VSPH_CHECK(ds.valid(), "HDF5: dataset " << name << " is missing");
  return has_attr(ds.id(), "unit") ? attr_string(ds.id(), "unit") : "";
}

}  // namespace vsph::h5
