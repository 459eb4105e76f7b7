#include "valvesph/core/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/units.hpp"

namespace vsph {
namespace {

std::string join_path(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

std::string type_name(ParamType t) {
  switch (t) {
    case ParamType::Number: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::NumberList: return "list of numbers";
    case ParamType::Section: return "object";
    case ParamType::SectionList: return "list of objects";
  }
  return "?";
}

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A value as quoted in an error message: at most a line, however large the value.
std::string brief(const json& v) {
  std::string s = v.dump();
  return s.size() <= 60 ? s : s.substr(0, 57) + "...";
}

void check_range(const Param& p, double v, const std::string& path) {
  VSPH_CHECK(std::isfinite(v), path << ": " << v << " is not a finite number");
  if (p.min && v < *p.min) VSPH_FAIL(path << ": " << fmt(v) << " is below the minimum " << fmt(*p.min));
  if (p.max && v > *p.max) VSPH_FAIL(path << ": " << fmt(v) << " is above the maximum " << fmt(*p.max));
}

}  // namespace

Param& Schema::add(Param p) {
  for (const Param& q : params_)
    VSPH_CHECK(q.name != p.name, "parameter '" << p.name << "' declared twice");
  if (!p.unit.empty()) units::lookup(p.unit);
  params_.push_back(std::move(p));
  return params_.back();
}

Schema& Schema::number(std::string name, std::string unit, double def, std::optional<double> min,
                       std::optional<double> max, std::string doc) {
  add({std::move(name), ParamType::Number, std::move(unit), def, min, max, {}, std::move(doc)});
  return *this;
}

Schema& Schema::integer(std::string name, long long def, std::optional<double> min,
                        std::optional<double> max, std::string doc) {
  add({std::move(name), ParamType::Integer, "", def, min, max, {}, std::move(doc)});
  return *this;
}

Schema& Schema::boolean(std::string name, bool def, std::string doc) {
  add({std::move(name), ParamType::Boolean, "", def, {}, {}, {}, std::move(doc)});
  return *this;
}

Schema& Schema::string(std::string name, std::string def, std::string doc,
                       std::vector<std::string> choices) {
  add({std::move(name), ParamType::String, "", def, {}, {}, std::move(choices), std::move(doc)});
  return *this;
}

Schema& Schema::numbers(std::string name, std::string unit, std::vector<double> def,
                        std::optional<double> min, std::optional<double> max, std::string doc) {
  add({std::move(name), ParamType::NumberList, std::move(unit), json(def), min, max, {},
       std::move(doc)});
  return *this;
}

Schema& Schema::section(std::string name, std::shared_ptr<Schema> sub, std::string doc) {
  Param p{std::move(name), ParamType::Section, "", json::object(), {}, {}, {}, std::move(doc)};
  p.sub = std::move(sub);
  add(std::move(p));
  return *this;
}

Schema& Schema::section_list(std::string name, std::shared_ptr<Schema> item, std::string doc) {
  Param p{std::move(name), ParamType::SectionList, "", json::array(), {}, {}, {}, std::move(doc)};
  p.sub = std::move(item);
  add(std::move(p));
  return *this;
}

Schema& Schema::moved(std::string old_name, std::string now) {
  VSPH_CHECK(find(old_name) == nullptr, "moved key " << old_name << " is still declared");
  moved_.emplace_back(std::move(old_name), std::move(now));
  return *this;
}

Schema& Schema::optional() {
  VSPH_CHECK(!params_.empty(), "optional() before any parameter");
  params_.back().optional = true;
  params_.back().default_value = nullptr;
  return *this;
}

Schema& Schema::required() {
  VSPH_CHECK(!params_.empty(), "required() before any parameter");
  params_.back().default_value = nullptr;
  params_.back().optional = false;
  return *this;
}

const Param* Schema::find(const std::string& name) const {
  for (const Param& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

json Schema::load_value(const Param& p, const json& v, const std::string& path) const {
  switch (p.type) {
    case ParamType::Number:
      VSPH_CHECK(v.is_number(), path << ": expected a number, got " << brief(v));
      check_range(p, v.get<double>(), path);
      return v.get<double>();
    case ParamType::Integer: {
      VSPH_CHECK(v.is_number_integer() ||
                     (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()),
                 path << ": expected an integer, got " << brief(v));
      check_range(p, v.get<double>(), path);
      // Beyond 2^53 a double no longer holds every integer (and 2^63 overflows long long).
      VSPH_CHECK(std::abs(v.get<double>()) <= 9007199254740992.0,
                 path << ": " << brief(v) << " is too large for an integer");
      return static_cast<long long>(v.get<double>());
    }
    case ParamType::Boolean:
      VSPH_CHECK(v.is_boolean(), path << ": expected true or false, got " << brief(v));
      return v;
    case ParamType::String: {
      VSPH_CHECK(v.is_string(), path << ": expected a string, got " << brief(v));
      if (!p.choices.empty()) {
        bool ok = false;
        std::string all;
        for (const auto& c : p.choices) {
          ok = ok || c == v.get<std::string>();
          all += (all.empty() ? "" : ", ") + c;
        }
        VSPH_CHECK(ok, path << ": " << brief(v) << " is not one of " << all);
      }
      return v;
    }
    case ParamType::NumberList: {
      VSPH_CHECK(v.is_array(), path << ": expected a list of numbers, got " << brief(v));
      json out = json::array();
      for (size_t i = 0; i < v.size(); ++i) {
        std::string ip = path + "[" + std::to_string(i) + "]";
        VSPH_CHECK(v[i].is_number(), ip << ": expected a number, got " << brief(v[i]));
        check_range(p, v[i].get<double>(), ip);
        out.push_back(v[i].get<double>());
      }
      return out;
    }
    case ParamType::Section:
      return p.sub->load(v, path).values();
    case ParamType::SectionList: {
      VSPH_CHECK(v.is_array(), path << ": expected a list of objects, got " << brief(v));
      json out = json::array();
      for (size_t i = 0; i < v.size(); ++i)
        out.push_back(p.sub->load(v[i], path + "[" + std::to_string(i) + "]").values());
      return out;
    }
  }
  return v;
}

Config Schema::load(const json& j, const std::string& path) const {
  VSPH_CHECK(j.is_null() || j.is_object(), (path.empty() ? "case" : path)
                                               << ": expected an object, got " << brief(j));
  json out = json::object();
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!it.key().empty() && it.key()[0] == '_') continue;  // "_comment" keys are allowed
      for (const auto& [name, now] : moved_)
        VSPH_CHECK(it.key() != name, join_path(path, name)
                                         << ": this key is gone; set " << now << " instead");
      VSPH_CHECK(find(it.key()) != nullptr,
                 join_path(path, it.key()) << ": unknown key (see --help for the parameters)");
    }
  }
  for (const Param& p : params_) {
    const std::string ppath = join_path(path, p.name);
    if (j.is_object() && j.contains(p.name) && !(p.optional && j.at(p.name).is_null())) {
      out[p.name] = load_value(p, j.at(p.name), ppath);
    } else if (p.optional) {
      out[p.name] = nullptr;
    } else if (p.type == ParamType::Section) {
      out[p.name] = p.sub->load(json(), ppath).values();
    } else {
      VSPH_CHECK(!p.default_value.is_null(), ppath << ": required key is missing");
      out[p.name] = p.default_value;
    }
  }
  return Config(std::move(out), shared_from_this(), path);
}

std::string Schema::help(const std::string& prefix) const {
  std::ostringstream os;
  for (const Param& p : params_) {
    os << "  " << prefix << p.name;
    if (p.type == ParamType::Section || p.type == ParamType::SectionList) {
      os << " (" << type_name(p.type) << ")  " << p.doc << "\n";
      os << p.sub->help(prefix + p.name + (p.type == ParamType::SectionList ? "[]." : "."));
      continue;
    }
    os << " (" << type_name(p.type);
    if (!p.unit.empty()) os << ", " << p.unit;
    os << ")";
    if (p.optional)
      os << " optional";
    else if (p.default_value.is_null())
      os << " required";
    else
      os << " default " << p.default_value.dump();
    if (p.min || p.max)
      os << " range [" << (p.min ? fmt(*p.min) : "-inf") << ", " << (p.max ? fmt(*p.max) : "inf")
         << "]";
    if (!p.choices.empty()) {
      os << " one of {";
      for (size_t i = 0; i < p.choices.size(); ++i) os << (i ? ", " : "") << p.choices[i];
      os << "}";
    }
    os << "  " << p.doc << "\n";
  }
  return os.str();
}

const Param& Config::param(const std::string& name) const {
  VSPH_CHECK(schema_, "config " << path_ << " has no schema");
  const Param* p = schema_->find(name);
  VSPH_CHECK(p, join_path(path_, name) << ": parameter is not declared");
  return *p;
}

const json& Config::value(const std::string& name) const {
  param(name);
  const json& v = values_.at(name);
  VSPH_CHECK(!v.is_null(), join_path(path_, name) << ": not set");
  return v;
}

bool Config::has(const std::string& name) const {
  param(name);
  return values_.contains(name) && !values_.at(name).is_null();
}

double Config::number(const std::string& name) const { return value(name).get<double>(); }

double Config::si(const std::string& name) const {
  const Param& p = param(name);
  return p.unit.empty() ? number(name) : units::to_si(number(name), p.unit);
}

long long Config::integer(const std::string& name) const { return value(name).get<long long>(); }
bool Config::boolean(const std::string& name) const { return value(name).get<bool>(); }
std::string Config::string(const std::string& name) const {
  return value(name).get<std::string>();
}

std::vector<double> Config::numbers(const std::string& name) const {
  return value(name).get<std::vector<double>>();
}

std::vector<double> Config::numbers_si(const std::string& name) const {
  const Param& p = param(name);
  std::vector<double> v = numbers(name);
  if (!p.unit.empty())
    for (double& x : v) x = units::to_si(x, p.unit);
  return v;
}

Config Config::section(const std::string& name) const {
  const Param& p = param(name);
  VSPH_CHECK(p.type == ParamType::Section, join_path(path_, name) << ": not a section");
  return Config(value(name), p.sub, join_path(path_, name));
}

std::vector<Config> Config::sections(const std::string& name) const {
  const Param& p = param(name);
  VSPH_CHECK(p.type == ParamType::SectionList, join_path(path_, name) << ": not a list");
  std::vector<Config> out;
  const json& v = value(name);
  for (size_t i = 0; i < v.size(); ++i)
    out.emplace_back(v[i], p.sub, join_path(path_, name) + "[" + std::to_string(i) + "]");
  return out;
}

json read_json_file(const std::string& path) {
  std::ifstream in(path);
  VSPH_CHECK(in.good(), path << ": cannot open file");
  // Refused while parsing, before any recursive copy or dump of the value could overflow the
  // stack (or echo gigabytes of indentation into a record).
  const json::parser_callback_t depth_limit = [&path](int depth, json::parse_event_t event, json&) {
    if (event == json::parse_event_t::object_start || event == json::parse_event_t::array_start)
      VSPH_CHECK(depth < kMaxJsonDepth,
                 path << ": invalid JSON: nested deeper than " << kMaxJsonDepth << " levels");
    return true;
  };
  try {
    return json::parse(in, depth_limit, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond double (1e400)
    VSPH_FAIL(path << ": invalid JSON: " << json_error_text(e));
  }
}

std::string json_error_text(const std::exception& e) {
  // nlohmann prefixes "[json.exception.<kind>.<id>] ": the rest is the sentence.
  std::string s = e.what();
  if (s.rfind("[json.exception.", 0) == 0 && s.find("] ") != std::string::npos)
    s = s.substr(s.find("] ") + 2);
  return s.size() <= 160 ? s : s.substr(0, 157) + "...";  // it quotes the offending token
}

}  // namespace vsph
