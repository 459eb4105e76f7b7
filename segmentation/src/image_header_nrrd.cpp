// The NRRD header (teem.sourceforge.net/nrrd/format.html): sizes, type, spacing (space
// directions or spacings), origin and where the data lies (attached or a detached file).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "image_header_formats.hpp"
#include "valvesph/core/check.hpp"

namespace vsph::seg::detail {

namespace fs = std::filesystem;

namespace {

// Offset of the byte after `lines` newlines from `offset` in file p.
uint64_t skip_lines(const fs::path& p, uint64_t offset, int64_t lines) {
  std::ifstream in(p, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  for (std::string s; lines > 0 && std::getline(in, s); --lines) offset += s.size() + 1;
  return offset;
}

// NRRD type name -> bytes ("block" and unknown names: 0).
int nrrd_type_bytes(const std::string& type) {
  static const std::pair<int, std::vector<std::string>> kTypes[] = {
      {1, {"signed char", "int8", "int8_t", "uchar", "unsigned char", "uint8", "uint8_t"}},
      {2,
       {"short", "short int", "signed short", "signed short int", "int16", "int16_t", "ushort",
        "unsigned short", "unsigned short int", "uint16", "uint16_t"}},
      {4,
       {"int", "signed int", "int32", "int32_t", "uint", "unsigned int", "uint32", "uint32_t",
        "float"}},
      {8,
       {"longlong", "long long", "long long int", "signed long long", "signed long long int",
        "int64", "int64_t", "ulonglong", "unsigned long long", "unsigned long long int", "uint64",
        "uint64_t", "double"}}};
  for (const auto& [bytes, names] : kTypes)
    if (std::find(names.begin(), names.end(), type) != names.end()) return bytes;
  return 0;
}

// Axis kinds that are positions in space (NRRD: "???" and "none" are unknown, taken as such).
const std::set<std::string> kSpatialKinds = {"domain", "space", "???", "none"};

// "none" or "(x,y,z)" entries of a space directions field, in order.
std::vector<std::string> direction_entries(const std::string& text) {
  std::vector<std::string> out;
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '(') {
      const size_t close = text.find(')', i);
      out.push_back(text.substr(i, close == std::string::npos ? close : close - i + 1));
      if (close == std::string::npos) break;
      i = close + 1;
    } else if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else {
      const size_t e = text.find_first_of(" \t(", i);
      out.push_back(text.substr(i, e == std::string::npos ? e : e - i));
      i = e == std::string::npos ? text.size() : e;
    }
  }
  return out;
}

}  // namespace

ImageHeader nrrd_header(const fs::path& path) {
  const std::string f = path.string();
  uint64_t end = 0;
  const auto lines = header_lines(path, "", end);
  std::map<std::string, std::string> field;  // field name without spaces -> description
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const size_t colon = l.find(": ");
    if (l[0] == '#' || colon == std::string::npos || l.find(":=") < colon) continue;
    std::string key = l.substr(0, colon);
    key.erase(std::remove(key.begin(), key.end(), ' '), key.end());
    field[key] = trim(l.substr(colon + 2));
  }
  ImageHeader h;
  h.format = "NRRD";
  VSPH_CHECK(field.count("dimension") && field.count("sizes"),
             f << ": NRRD header lacks its dimension or sizes field");
  const auto dims = parse_numbers(field["dimension"], f, "dimension");
  VSPH_CHECK(dims.size() == 1 && dims[0] >= 1 && dims[0] <= 16,
             f << ": dimension is " << field["dimension"]);
  const size_t n = static_cast<size_t>(dims[0]);
  h.sizes = parse_sizes(field["sizes"], n, f, "sizes");
  std::istringstream kinds_in(field["kinds"]);
  std::vector<std::string> kinds;
  for (std::string k; kinds_in >> k;) kinds.push_back(k);
  kinds.resize(n, "domain");
  const auto spatial = [&](size_t a) { return kSpatialKinds.count(kinds[a]) > 0; };

  if (field.count("spacedirections")) {
    const auto dirs = direction_entries(field["spacedirections"]);
    VSPH_CHECK(dirs.size() == n,
               f << ": space directions has " << dirs.size() << " entries for " << n << " axes");
    std::vector<Eigen::Vector3d> columns;
    for (size_t a = 0; a < n; ++a) {
      if (dirs[a] == "none") continue;
      const std::string key = "space directions axis " + std::to_string(a);
      const auto v = parse_numbers(dirs[a], f, key);
      for (size_t c = 0; c < v.size(); ++c)
        h.numbers.push_back({key + " component " + std::to_string(c), v[c]});
      double norm2 = 0;
      for (double x : v) norm2 += x * x;
      h.spacings.push_back({key + " (length)", std::sqrt(norm2)});
      if (v.size() == 3) columns.push_back({v[0], v[1], v[2]});
    }
    if (columns.size() == 3) {
      Eigen::Matrix3d m;
      for (int c = 0; c < 3; ++c) m.col(c) = columns[c];
      h.frames.push_back({"space directions", m});
    }
  } else if (field.count("spacings")) {
    const auto sp = parse_numbers(field["spacings"], f, "spacings");
    VSPH_CHECK(sp.size() == n,
               f << ": spacings has " << sp.size() << " values for " << n << " axes");
    for (size_t a = 0; a < n; ++a)
      if (spatial(a)) h.spacings.push_back({"spacings axis " + std::to_string(a), sp[a]});
  } else {
    VSPH_FAIL(f << ": NRRD header gives neither space directions nor spacings (ITK would "
                   "take 1 mm)");
  }
  if (field.count("spaceorigin")) {
    const auto o = parse_numbers(field["spaceorigin"], f, "space origin");
    for (size_t c = 0; c < o.size(); ++c)
      h.numbers.push_back({"space origin component " + std::to_string(c), o[c]});
  }

  const int type_bytes = nrrd_type_bytes(field["type"]);
  const std::string enc = field["encoding"];
  const bool compressed = enc == "gzip" || enc == "gz";
  if (type_bytes == 0 || !(enc == "raw" || compressed)) return h;
  h.value_bytes = type_bytes;
  fs::path data = path;
  uint64_t offset = end;
  if (field.count("datafile")) {
    data = named_data_file(field["datafile"], path);
    offset = 0;
  }
  if (data.empty() || !fs::is_regular_file(data)) return h;
  const auto num = [&](const char* k) {
    const auto v = field.count(k) ? parse_numbers(field[k], f, k) : std::vector<double>{0};
    return v.empty() ? 0.0 : v[0];
  };
  if (num("lineskip") > 0) offset = skip_lines(data, offset, static_cast<int64_t>(num("lineskip")));
  const double byte_skip = num("byteskip");  // -1: the data ends the file (raw)
  h.data =
      VoxelData{data, offset, compressed, byte_skip > 0 ? static_cast<uint64_t>(byte_skip) : 0};
  return h;
}

}  // namespace vsph::seg::detail
