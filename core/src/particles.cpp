#include "valvesph/core/particles.hpp"

#include <algorithm>

#include "valvesph/core/check.hpp"
#include "valvesph/core/h5.hpp"

namespace vsph {

std::string region_name(int32_t tag) {
  switch (tag) {
    case kRegionA1:
      return "A1";
    case kRegionA2:
      return "A2";
    case kRegionA3:
      return "A3";
    case kRegionP1:
      return "P1";
    case kRegionP2:
      return "P2";
    case kRegionP3:
      return "P3";
    case kRegionAscending:
      return "ascending";
    case kRegionArch:
      return "arch";
    case kRegionBranch1:
      return "branch1";
    case kRegionBranch2:
      return "branch2";
    case kRegionBranch3:
      return "branch3";
    case kRegionDescending:
      return "descending";
    default:
      return "none";
  }
}

size_t Field::count() const {
  size_t n = integer ? ints.size() : real.size();
  return components > 0 ? n / static_cast<size_t>(components) : 0;
}

Field& Body::add(const std::string& n, int components, const std::string& unit, bool integer) {
  VSPH_CHECK(!has(n), "body " << name << ": field " << n << " added twice");
  VSPH_CHECK(components >= 1, "body " << name << ": field " << n << " needs components >= 1");
  Field f;
  f.name = n;
  f.unit = unit;
  f.components = components;
  f.integer = integer;
  if (integer)
    f.ints.assign(count * static_cast<size_t>(components), 0);
  else
    f.real.assign(count * static_cast<size_t>(components), 0.0);
  fields.push_back(std::move(f));
  return fields.back();
}

bool Body::has(const std::string& n) const {
  for (const Field& f : fields)
    if (f.name == n) return true;
  return false;
}

Field& Body::at(const std::string& n) {
  for (Field& f : fields)
    if (f.name == n) return f;
  VSPH_FAIL("body " << name << ": field " << n << " is missing");
}

const Field& Body::at(const std::string& n) const {
  for (const Field& f : fields)
    if (f.name == n) return f;
  VSPH_FAIL("body " << name << ": field " << n << " is missing");
}

void Body::validate() const {
  for (const Field& f : fields) {
    size_t n = f.integer ? f.ints.size() : f.real.size();
    VSPH_CHECK(n == count * static_cast<size_t>(f.components),
               "body " << name << ": field " << f.name << " has " << n << " values, expected "
                       << count << " x " << f.components);
  }
}

Body& ParticleSet::add_body(const std::string& name, const std::string& kind, size_t count) {
  VSPH_CHECK(!has(name), "particle set: body " << name << " added twice");
  Body b;
  b.name = name;
  b.kind = kind;
  b.count = count;
  bodies.push_back(std::move(b));
  return bodies.back();
}

bool ParticleSet::has(const std::string& name) const {
  for (const Body& b : bodies)
    if (b.name == name) return true;
  return false;
}

Body& ParticleSet::body(const std::string& name) {
  for (Body& b : bodies)
    if (b.name == name) return b;
  VSPH_FAIL("particle set: body " << name << " is missing");
}

const Body& ParticleSet::body(const std::string& name) const {
  for (const Body& b : bodies)
    if (b.name == name) return b;
  VSPH_FAIL("particle set: body " << name << " is missing");
}

size_t ParticleSet::total() const {
  size_t n = 0;
  for (const Body& b : bodies) n += b.count;
  return n;
}

void write_particle_set(hid_t file, const std::string& root, const ParticleSet& set) {
  h5::Handle rootg;
  hid_t r = file;
  if (root != "/" && !root.empty()) {
    rootg = h5::exists(file, root) ? h5::open_group(file, root) : h5::create_group(file, root);
    r = rootg.id();
  }
  h5::set_attr(r, "attributes", set.attributes.dump());
  std::string names;
  for (const Body& b : set.bodies) {
    b.validate();
    names += (names.empty() ? "" : ",") + b.name;
    h5::Handle g = h5::create_group(r, b.name);
    h5::set_attr(g.id(), "kind", b.kind);
    h5::set_attr(g.id(), "attributes", b.attributes.dump());
    h5::set_attr(g.id(), "count", static_cast<double>(b.count));
    for (const Field& f : b.fields) {
      size_t cols = f.components > 1 ? static_cast<size_t>(f.components) : 0;
      if (f.integer)
        h5::write(g.id(), f.name, f.ints, cols, f.unit);
      else
        h5::write(g.id(), f.name, f.real, cols, f.unit);
    }
  }
  h5::set_attr(r, "bodies", names);
}

json read_set_attributes(hid_t group, const std::string& where) {
  if (!h5::has_attr(group, "attributes")) return json::object();
  json j;
  try {
    j = json::parse(h5::attr_string(group, "attributes"));
  } catch (const json::exception&) {
    VSPH_FAIL(where << ": attributes are not valid JSON");
  }
  VSPH_CHECK(j.is_object(), where << ": attributes are not a JSON object");
  return j;
}

ParticleSet read_particle_set(hid_t file, const std::string& root,
                              const std::vector<std::string>& fields) {
  h5::Handle rootg;
  hid_t r = file;
  if (root != "/" && !root.empty()) {
    rootg = h5::open_group(file, root);
    r = rootg.id();
  }
  ParticleSet set;
  VSPH_CHECK(h5::has_attr(r, "bodies"), "HDF5 group " << root << " is not a particle set");
  set.attributes = read_set_attributes(r, "HDF5 group " + root);
  std::string names = h5::attr_string(r, "bodies");
  size_t pos = 0;
  while (!names.empty() && pos <= names.size()) {
    size_t next = names.find(',', pos);
    std::string name =
        names.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    h5::Handle g = h5::open_group(r, name);
    Body& b = set.add_body(name, h5::attr_string(g.id(), "kind"),
                           static_cast<size_t>(h5::attr_double(g.id(), "count")));
    b.attributes = json::parse(h5::attr_string(g.id(), "attributes"));
    for (const std::string& fname : h5::list(g.id())) {
      if (!fields.empty() && std::find(fields.begin(), fields.end(), fname) == fields.end())
        continue;
      Field f;
      f.name = fname;
      f.unit = h5::dataset_unit(g.id(), fname);
      std::vector<size_t> sh = h5::shape(g.id(), fname);
      f.components = sh.size() > 1 ? static_cast<int>(sh[1]) : 1;
      f.integer = h5::is_integer(g.id(), fname);
      if (f.integer)
        f.ints = h5::read_int(g.id(), fname);
      else
        f.real = h5::read_double(g.id(), fname);
      b.fields.push_back(std::move(f));
    }
    b.validate();
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return set;
}

void write_particles_file(const fs::path& path, const ParticleSet& set) {
  h5::Handle f = h5::create_file(path);
  try {
    write_particle_set(f.id(), "/", set);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
  h5::close_file(f, path);
}

ParticleSet read_particles_file(const fs::path& path) {
  h5::Handle f = h5::open_file(path);
  try {
    return read_particle_set(f.id(), "/");
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

}  // namespace vsph
