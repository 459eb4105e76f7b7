// read_image_header: format detection, and what the per-format readers share.
#include "valvesph/segmentation/image_header.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "image_header_formats.hpp"
#include "valvesph/core/check.hpp"

namespace vsph::seg {

namespace fs = std::filesystem;

uint64_t ImageHeader::values() const {
  if (format.empty()) return 0;
  uint64_t n = 1;
  for (int64_t s : sizes) n *= static_cast<uint64_t>(s);
  return n;
}

namespace detail {

std::vector<double> parse_numbers(const std::string& text, const std::string& f,
                                  const std::string& key) {
  std::string t = text;
  std::replace_if(
      t.begin(), t.end(), [](char c) { return c == ',' || c == '(' || c == ')'; }, ' ');
  std::istringstream in(t);
  std::vector<double> out;
  for (std::string tok; in >> tok;) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    VSPH_CHECK(end && *end == '\0', f << ": " << key << " holds '" << tok << "', not a number");
    out.push_back(v);
  }
  return out;
}

const uint64_t kMaxHeaderBytes = 1 << 24;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> header_lines(const fs::path& p, const std::string& last_key,
                                      uint64_t& end) {
  std::ifstream in(p, std::ios::binary);
  VSPH_CHECK(in, p.string() << ": cannot open the file");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    line = trim(line);
    const auto at = in.tellg();
    end = at < 0 ? fs::file_size(p) : static_cast<uint64_t>(at);
    if (line.empty() && last_key.empty()) return lines;
    if (!line.empty()) lines.push_back(line);
    if (!last_key.empty() && line.rfind(last_key, 0) == 0) return lines;
    VSPH_CHECK(end < kMaxHeaderBytes,
               p.string() << ": the header does not end within " << kMaxHeaderBytes << " bytes");
  }
  end = fs::file_size(p);
  return lines;
}

std::vector<int64_t> parse_sizes(const std::string& text, size_t n, const std::string& f,
                                 const std::string& key) {
  std::vector<int64_t> out;
  for (double v : parse_numbers(text, f, key)) {
    VSPH_CHECK(v >= 1 && v < 9e18 && v == std::floor(v),
               f << ": " << key << " holds " << v << ", not a positive whole number");
    out.push_back(static_cast<int64_t>(v));
  }
  VSPH_CHECK(out.size() == n,
             f << ": " << key << " has " << out.size() << " values for " << n << " axes");
  return out;
}

fs::path named_data_file(const std::string& name, const fs::path& header) {
  if (name.find_first_of(" \t%") != std::string::npos || name == "LIST") return {};
  fs::path p(name);
  return p.is_absolute() ? p : header.parent_path() / p;
}

}  // namespace detail

namespace {

// Up to n leading bytes of a file, decompressed when it is gzip (zlib reads plain files as
// they are).
std::string leading_bytes(const fs::path& p, unsigned n) {
  gzFile z = gzopen(p.c_str(), "rb");
  VSPH_CHECK(z, p.string() << ": cannot open the file");
  std::string b(n, '\0');
  const int got = gzread(z, b.data(), n);
  gzclose(z);
  b.resize(got > 0 ? static_cast<size_t>(got) : 0);
  return b;
}

bool is_gzip(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char m[2] = {0, 0};
  in.read(m, 2);
  return in && static_cast<unsigned char>(m[0]) == 0x1f && static_cast<unsigned char>(m[1]) == 0x8b;
}

}  // namespace

ImageHeader read_image_header(const fs::path& path) {
  const bool gz = is_gzip(path);
  const std::string head = leading_bytes(path, 348);
  if (head.size() == 348) {
    int32_t size = 0;
    std::memcpy(&size, head.data(), 4);
    if (size == 348 || __builtin_bswap32(static_cast<uint32_t>(size)) == 348u)
      return detail::nifti1_header(head, size != 348, gz, path);
  }
  if (!gz && head.rfind("NRRD000", 0) == 0) return detail::nrrd_header(path);
  const std::string ext = path.extension().string();
  if (!gz && (ext == ".mha" || ext == ".mhd")) return detail::metaimage_header(path);
  ImageHeader h;
  if (gz) h.data = VoxelData{path, 0, true, 0};
  return h;
}

}  // namespace vsph::seg
