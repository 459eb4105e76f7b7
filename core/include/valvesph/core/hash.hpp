// SHA-256 (OpenSSL) of files and strings, as lowercase hex.
#pragma once
#include <filesystem>
#include <string>

namespace vsph {

std::string sha256_file(const std::filesystem::path& path);
std::string sha256_string(const std::string& data);

}  // namespace vsph
