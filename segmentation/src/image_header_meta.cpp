// The MetaImage header (itk.org/Wiki/ITK/MetaIO): sizes, type, ElementSpacing, transform,
// offset and where the data lies (LOCAL or a data file; raw or zlib-compressed).
#include <initializer_list>
#include <map>

#include "image_header_formats.hpp"
#include "valvesph/core/check.hpp"

namespace vsph::seg::detail {

namespace fs = std::filesystem;

ImageHeader metaimage_header(const fs::path& path) {
  const std::string f = path.string();
  uint64_t end = 0;
  const auto lines = header_lines(path, "ElementDataFile", end);
  std::map<std::string, std::string> field;
  for (const auto& l : lines) {
    const size_t eq = l.find('=');
    if (eq != std::string::npos) field[trim(l.substr(0, eq))] = trim(l.substr(eq + 1));
  }
  const auto first = [&](std::initializer_list<const char*> keys) -> std::string {
    for (const char* k : keys)
      if (field.count(k)) return k;
    return "";
  };
  ImageHeader h;
  h.format = "MetaImage";
  VSPH_CHECK(field.count("NDims") && field.count("DimSize"),
             f << ": MetaImage header lacks NDims or DimSize");
  const auto nd = parse_numbers(field["NDims"], f, "NDims");
  VSPH_CHECK(nd.size() == 1 && nd[0] >= 1 && nd[0] <= 16, f << ": NDims is " << field["NDims"]);
  const size_t n = static_cast<size_t>(nd[0]);
  h.sizes = parse_sizes(field["DimSize"], n, f, "DimSize");
  const std::string sp = first({"ElementSpacing", "ElementSize"});
  VSPH_CHECK(!sp.empty(), f << ": MetaImage header gives no ElementSpacing (ITK would take 1 mm)");
  const auto spacing = parse_numbers(field[sp], f, sp);
  VSPH_CHECK(spacing.size() >= n,
             f << ": " << sp << " has " << spacing.size() << " values for " << n << " axes");
  for (size_t a = 0; a < n; ++a)
    h.spacings.push_back({sp + "[" + std::to_string(a) + "]", spacing[a]});
  const std::string tm = first({"TransformMatrix", "Rotation", "Orientation"});
  if (!tm.empty()) {
    const auto m = parse_numbers(field[tm], f, tm);
    for (size_t i = 0; i < m.size(); ++i)
      h.numbers.push_back({tm + "[" + std::to_string(i) + "]", m[i]});
    if (n == 3 && m.size() == 9)
      h.frames.push_back({tm, Eigen::Map<const Eigen::Matrix3d>(m.data())});
  }
  const std::string off = first({"Offset", "Position", "Origin"});
  if (!off.empty()) {
    const auto o = parse_numbers(field[off], f, off);
    for (size_t i = 0; i < o.size(); ++i)
      h.numbers.push_back({off + "[" + std::to_string(i) + "]", o[i]});
  }

  // MET_CHAR .. MET_DOUBLE as metaTypes.h sizes them.
  static const std::map<std::string, int> bytes = {
      {"MET_CHAR", 1},      {"MET_UCHAR", 1},      {"MET_SHORT", 2}, {"MET_USHORT", 2},
      {"MET_INT", 4},       {"MET_UINT", 4},       {"MET_LONG", 4},  {"MET_ULONG", 4},
      {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}, {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}};
  const auto type = bytes.find(field["ElementType"]);
  const std::string channels =
      field.count("ElementNumberOfChannels") ? field["ElementNumberOfChannels"] : "1";
  const auto nc = parse_numbers(channels, f, "ElementNumberOfChannels");
  VSPH_CHECK(nc.size() == 1 && nc[0] >= 1 && nc[0] < 1e6,
             f << ": ElementNumberOfChannels is " << channels);
  h.components = static_cast<int>(nc[0]);
  if (type == bytes.end() || field["BinaryData"] == "False") return h;
  h.value_bytes = type->second * h.components;
  const std::string name = field["ElementDataFile"];
  const fs::path data = name == "LOCAL" ? path : named_data_file(name, path);
  if (data.empty() || !fs::is_regular_file(data)) return h;
  const auto hs = field.count("HeaderSize") ? parse_numbers(field["HeaderSize"], f, "HeaderSize")
                                            : std::vector<double>{0};
  const uint64_t skip =
      name != "LOCAL" && !hs.empty() && hs[0] > 0 ? static_cast<uint64_t>(hs[0]) : 0;
  const bool compressed = field["CompressedData"] == "True";
  // ITK 5.2 reads compressed data of unstated size as whatever memory held.
  VSPH_CHECK(!compressed || field.count("CompressedDataSize"),
             f << ": CompressedData = True needs CompressedDataSize (the compressed bytes)");
  const auto zsize = compressed
                         ? parse_numbers(field["CompressedDataSize"], f, "CompressedDataSize")
                         : std::vector<double>{0};
  VSPH_CHECK(zsize.size() == 1 && zsize[0] >= (compressed ? 1 : 0) && zsize[0] < 1e18,
             f << ": CompressedDataSize is " << field["CompressedDataSize"]);
  h.data =
      VoxelData{data, name == "LOCAL" ? end : 0, compressed, skip, static_cast<uint64_t>(zsize[0])};
  return h;
}

}  // namespace vsph::seg::detail
