// Per-format header readers behind read_image_header (image_header.cpp).
#pragma once
#include <string>

#include "valvesph/segmentation/image_header.hpp"

namespace vsph::seg::detail {

/// NIfTI-1 or Analyze 7.5 from the first 348 bytes (decompressed) of `path`.
ImageHeader nifti1_header(const std::string& head, bool swap, bool gz,
                          const std::filesystem::path& path);
/// NRRD (attached data or a detached .nhdr).
ImageHeader nrrd_header(const std::filesystem::path& path);
/// MetaImage (.mha, or .mhd beside its data file).
ImageHeader metaimage_header(const std::filesystem::path& path);

/// Whitespace- or comma-separated numbers of `text`; throws naming `f` and `key` when a
/// token is not a number ("nan" and "inf" are numbers here, checked later).
std::vector<double> parse_numbers(const std::string& text, const std::string& f,
                                  const std::string& key);

/// `s` without leading and trailing blanks.
std::string trim(const std::string& s);

/// Lines of a text header, trimmed: up to the first empty line (NRRD) when `last_key` is
/// empty, else up to and including the line starting with it (MetaImage), empty lines left
/// out. `end` is the byte after the header (the file size when it runs to the end).
std::vector<std::string> header_lines(const std::filesystem::path& p, const std::string& last_key,
                                      uint64_t& end);

/// `n` axis sizes (whole numbers >= 1) from `text`; throws naming `f` and `key`.
std::vector<int64_t> parse_sizes(const std::string& text, size_t n, const std::string& f,
                                 const std::string& key);

/// The data file a header names, relative to the header's folder; empty for a list or a
/// numbered pattern of files (their lengths are left to ITK).
std::filesystem::path named_data_file(const std::string& name, const std::filesystem::path& header);

}  // namespace vsph::seg::detail
