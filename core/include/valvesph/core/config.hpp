// Declared parameters: one table per case section feeds the JSON loader, range checks,
// --help text and the resolved-config echo written into every manifest.
#pragma once
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/check.hpp"

namespace vsph {

using json = nlohmann::json;

enum class ParamType { Number, Integer, Boolean, String, NumberList, Section, SectionList };

class Schema;

/// One declared parameter: name, unit, default, range, one-line doc.
struct Param {
  std::string name;
  ParamType type = ParamType::Number;
  std::string unit;     // symbol from units.hpp, "" for unitless
  json default_value;   // null: required (no default)
  std::optional<double> min, max;
  std::vector<std::string> choices;  // for strings: allowed values (empty: any)
  std::string doc;
  std::shared_ptr<Schema> sub;       // for Section and SectionList
  bool optional = false;             // may be absent (resolved as null)
};

/// Resolved, validated values of one schema, with typed and unit-converting accessors.
class Config {
 public:
  Config() = default;
  Config(json values, std::shared_ptr<const Schema> schema, std::string path)
      : values_(std::move(values)), schema_(std::move(schema)), path_(std::move(path)) {}

  double number(const std::string& name) const;
  /// The value converted to SI using the parameter's declared unit.
  double si(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::string string(const std::string& name) const;
  std::vector<double> numbers(const std::string& name) const;
  std::vector<double> numbers_si(const std::string& name) const;
  Config section(const std::string& name) const;
  std::vector<Config> sections(const std::string& name) const;
  bool has(const std::string& name) const;  // present and not null
  const json& values() const { return values_; }
  const std::string& path() const { return path_; }

 private:
  const Param& param(const std::string& name) const;
  const json& value(const std::string& name) const;
  json values_;
  std::shared_ptr<const Schema> schema_;
  std::string path_;
};

/// A table of declared parameters for one JSON object (a case section or a nested object).
class Schema : public std::enable_shared_from_this<Schema> {
 public:
  static std::shared_ptr<Schema> make(std::string doc = "") {
    return std::shared_ptr<Schema>(new Schema(std::move(doc)));
  }

  Schema& number(std::string name, std::string unit, double def, std::optional<double> min,
                 std::optional<double> max, std::string doc);
  Schema& integer(std::string name, long long def, std::optional<double> min,
                  std::optional<double> max, std::string doc);
  Schema& boolean(std::string name, bool def, std::string doc);
  Schema& string(std::string name, std::string def, std::string doc,
                 std::vector<std::string> choices = {});
  Schema& numbers(std::string name, std::string unit, std::vector<double> def,
                  std::optional<double> min, std::optional<double> max, std::string doc);
  Schema& section(std::string name, std::shared_ptr<Schema> sub, std::string doc);
  Schema& section_list(std::string name, std::shared_ptr<Schema> item, std::string doc);
  /// A key that was renamed or moved: a case that still has it fails naming `now` (where the
  /// value lives today, e.g. "particles.smoothing_factor").
  Schema& moved(std::string old_name, std::string now);
  /// Marks the last declared parameter as optional (absent -> null, no default used).
  Schema& optional();
  /// Marks the last declared parameter as required (no default).
  Schema& required();

  /// Validates `j` (an object or null) and fills defaults; errors name the JSON path.
  Config load(const json& j, const std::string& path) const;
  /// Help text: one line per parameter, nested sections indented.
  std::string help(const std::string& prefix = "") const;
  const std::vector<Param>& params() const { return params_; }
  const Param* find(const std::string& name) const;
  const std::string& doc() const { return doc_; }

 private:
  explicit Schema(std::string doc) : doc_(std::move(doc)) {}
  Param& add(Param p);
  json load_value(const Param& p, const json& v, const std::string& path) const;
  std::vector<Param> params_;
  std::vector<std::pair<std::string, std::string>> moved_;  // old name, where it is now
  std::string doc_;
};

/// Deepest nesting of objects and lists a JSON file may have (case files need about 5).
constexpr int kMaxJsonDepth = 64;

/// Reads a JSON file (comments allowed); errors name the file and the parse position, and
/// refuse numbers beyond the range of a double and nesting deeper than kMaxJsonDepth.
json read_json_file(const std::string& path);

/// The message of a nlohmann::json exception without its "[json.exception...]" prefix.
std::string json_error_text(const std::exception& e);

/// Reads a JSON file and converts it with `read(const json&)`; a nlohmann error inside `read`
/// (a value of the wrong type or a missing key the reader did not check) becomes one line
/// naming the file.
template <class Read>
auto read_json_file(const std::string& path, Read&& read) {
  const json j = read_json_file(path);
  try {
    return read(j);
  } catch (const json::exception& e) {
    throw Error(path + ": " + json_error_text(e));
  }
}

}  // namespace vsph
