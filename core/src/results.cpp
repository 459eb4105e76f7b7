#include "valvesph/core/results.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"

namespace vsph {

std::string step_group(size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/steps/%06zu", k);
  return buf;
}

namespace {

std::vector<double> read_times(hid_t file) {
  std::vector<double> t;
  if (!h5::exists(file, "steps")) return t;
  h5::Handle steps = h5::open_group(file, "steps");
  for (const std::string& name : h5::list(steps.id())) {
    h5::Handle g = h5::open_group(steps.id(), name);
    t.push_back(h5::attr_double(g.id(), "time"));
  }
  return t;
}

}  // namespace

ResultsWriter ResultsWriter::create(const fs::path& path) {
  ResultsWriter w;
  w.path_ = path;
  w.file_ = h5::create_file(path);
  h5::create_group(w.file_.id(), "steps");
  return w;
}

ResultsWriter ResultsWriter::open(const fs::path& path) {
  ResultsWriter w;
  w.path_ = path;
  w.file_ = h5::open_file(path, true);
  VSPH_CHECK(h5::exists(w.file_.id(), "steps"), path.string() << ": not a results file");
  w.times_ = read_times(w.file_.id());
  return w;
}

size_t ResultsWriter::append(double time, const ParticleSet& snapshot) {
  VSPH_CHECK(times_.empty() || time > times_.back(),
             "results: output time " << time << " s is not after " << times_.back() << " s");
  size_t k = times_.size();
  try {
    write_particle_set(file_.id(), step_group(k), snapshot);
    h5::Handle g = h5::open_group(file_.id(), step_group(k));
    h5::set_attr(g.id(), "time", time);
  } catch (const Error& e) {
    throw Error(path_.string() + ": " + e.what());
  }
  times_.push_back(time);
  return k;
}

void ResultsWriter::set_scalars(size_t k, const json& scalars) {
  VSPH_CHECK(k < times_.size(), path_.string() << ": step " << k << " does not exist");
  try {
    h5::Handle g = h5::open_group(file_.id(), step_group(k));
    h5::set_attr(g.id(), "scalars", scalars.dump());
  } catch (const Error& e) {
    throw Error(path_.string() + ": " + e.what());
  }
}

void ResultsWriter::truncate_after(double t) {
  while (!times_.empty() && times_.back() > t) {
    H5Ldelete(file_.id(), step_group(times_.size() - 1).c_str(), H5P_DEFAULT);
    times_.pop_back();
  }
}

void ResultsWriter::flush() {
  if (!file_.valid()) return;
  try {
    if (h5::exists(file_.id(), "time")) H5Ldelete(file_.id(), "time", H5P_DEFAULT);
    h5::write(file_.id(), "time", times_, 0, "s");
  } catch (const Error& e) {
    throw Error(path_.string() + ": " + e.what());
  }
  h5::flush_file(file_.id(), path_);
}

ResultsWriter::~ResultsWriter() {
  try {
    flush();
  } catch (...) {
  }
}

void compact_results(const fs::path& path) {
  AtomicPath out(path);
  {
    h5::Handle src = h5::open_file(path);
    VSPH_CHECK(h5::exists(src.id(), "steps"), path.string() << ": not a results file");
    h5::Handle dst = h5::create_file(out.tmp());
    for (const std::string& name : h5::list(src.id()))
      VSPH_CHECK(
          H5Ocopy(src.id(), name.c_str(), dst.id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT) >= 0,
          out.tmp().string() << ": cannot copy " << name << " (" << h5::last_error() << ")");
    h5::close_file(dst, out.tmp());
  }
  out.commit();
}

ResultsReader::ResultsReader(const fs::path& path) : path_(path), file_(h5::open_file(path)) {
  VSPH_CHECK(h5::exists(file_.id(), "steps"), path.string() << ": not a results file (no /steps)");
  times_ = read_times(file_.id());
}

json ResultsReader::scalars(size_t k) const {
  VSPH_CHECK(k < times_.size(),
             path_.string() << ": step " << k << " does not exist (" << times_.size() << " steps)");
  h5::Handle g = h5::open_group(file_.id(), step_group(k));
  if (!h5::has_attr(g.id(), "scalars")) return json::object();
  json j;
  try {
    j = json::parse(h5::attr_string(g.id(), "scalars"));
  } catch (const json::exception&) {
    VSPH_FAIL(path_.string() << ": " << step_group(k) << ": attribute scalars is not JSON");
  }
  VSPH_CHECK(j.is_object(), path_.string()
                                << ": " << step_group(k) << ": attribute scalars is not an object");
  return j;
}

ParticleSet ResultsReader::step(size_t k, const std::vector<std::string>& fields) const {
  VSPH_CHECK(k < times_.size(),
             path_.string() << ": step " << k << " does not exist (" << times_.size() << " steps)");
  try {
    return read_particle_set(file_.id(), step_group(k), fields);
  } catch (const Error& e) {
    throw Error(path_.string() + ": " + e.what());
  }
}

namespace {

void write_grid(std::ostream& os, const std::string& h5, const std::string& group, const Body& b,
                const std::string& indent) {
  const std::string base = h5 + ":" + (group == "/" ? "" : group) + "/" + b.name + "/";
  os << indent << "<Grid Name=\"" << b.name << "\" GridType=\"Uniform\">\n";
  os << indent << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << b.count
     << "\" NodesPerElement=\"1\"/>\n";
  os << indent << "  <Geometry GeometryType=\"XYZ\">\n";
  os << indent << "    <DataItem Dimensions=\"" << b.count
     << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << base
     << "position</DataItem>\n";
  os << indent << "  </Geometry>\n";
  for (const Field& f : b.fields) {
    if (f.name == "position") continue;
    const char* type = f.components == 1   ? "Scalar"
                       : f.components == 3 ? "Vector"
                       : f.components == 9 ? "Tensor"
                                           : "Matrix";
    os << indent << "  <Attribute Name=\"" << f.name << "\" AttributeType=\"" << type
       << "\" Center=\"Node\">\n";
    os << indent << "    <DataItem Dimensions=\"" << b.count;
    if (f.components > 1) os << " " << f.components;
    os << "\" NumberType=\"" << (f.integer ? "Int" : "Float") << "\" Precision=\""
       << (f.integer ? 4 : 8) << "\" Format=\"HDF\">" << base << f.name << "</DataItem>\n";
    os << indent << "  </Attribute>\n";
  }
  os << indent << "</Grid>\n";
}

}  // namespace

void write_xdmf(const fs::path& xdmf_path, const std::string& h5_name,
                const std::vector<XdmfFrame>& frames, bool temporal) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  os << "<Xdmf Version=\"3.0\">\n <Domain>\n";
  std::string ind = "  ";
  if (temporal) {
    os << "  <Grid Name=\"series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    ind = "   ";
  }
  for (const XdmfFrame& fr : frames) {
    VSPH_CHECK(fr.set, "XDMF: frame without a particle set");
    os << ind << "<Grid Name=\"bodies\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    if (temporal) os << ind << " <Time Value=\"" << fr.time << "\"/>\n";
    for (const Body& b : fr.set->bodies)
      if (b.has("position") && b.count > 0) write_grid(os, h5_name, fr.group, b, ind + " ");
    os << ind << "</Grid>\n";
  }
  if (temporal) os << "  </Grid>\n";
  os << " </Domain>\n</Xdmf>\n";
  write_file_atomic(xdmf_path, os.str());
}

}  // namespace vsph
