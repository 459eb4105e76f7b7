#include "valvesph/core/log.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>

#include "valvesph/core/check.hpp"

namespace vsph::log {
namespace {

std::atomic<int> g_level{static_cast<int>(Level::Info)};
std::mutex g_mutex;
std::ofstream g_file;

const char* name(Level l) {
  switch (l) {
    case Level::Error: return "error";
    case Level::Warn: return "warn";
    case Level::Info: return "info";
    case Level::Debug: return "debug";
  }
  return "?";
}

}  // namespace

void set_level(Level level) { g_level = static_cast<int>(level); }
Level level() { return static_cast<Level>(g_level.load()); }

Level parse_level(const std::string& n) {
  for (Level l : {Level::Error, Level::Warn, Level::Info, Level::Debug})
    if (n == name(l)) return l;
  VSPH_FAIL("--log-level: '" << n << "' is not one of error, warn, info, debug");
}

void set_file(const std::filesystem::path& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_file.is_open()) g_file.close();
  if (!path.empty()) g_file.open(path, std::ios::app);
}

void write(Level l, const std::string& message) {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::ostringstream line;
  line << std::put_time(&tm, "%H:%M:%S") << " [" << name(l) << "] " << message << "\n";
  std::lock_guard<std::mutex> lock(g_mutex);
  if (static_cast<int>(l) <= g_level) std::cerr << line.str() << std::flush;
  if (g_file.is_open()) g_file << line.str() << std::flush;
}

}  // namespace vsph::log

namespace vsph {
namespace {

std::string duration(double s) {
  if (!(s >= 0) || s > 1e7) return "--";
  std::ostringstream os;
  int t = static_cast<int>(s + 0.5);
  if (t >= 3600) os << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
  else if (t >= 60) os << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  else os << t << "s";
  return os.str();
}

}  // namespace

Progress::Progress(std::string label, double total, std::string unit, double plain_interval_s)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      interval_(plain_interval_s),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (tty_ && !finished_) std::cerr << "\n";
}

void Progress::update(double done, const std::string& extra) {
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.2 : interval_)) return;
  last_ = now;
  draw(done, extra, false);
}

void Progress::finish(const std::string& extra) {
  draw(total_, extra, true);
  finished_ = true;
}

void Progress::draw(double done, const std::string& extra, bool final) {
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double frac = total_ > 0 ? std::min(1.0, std::max(0.0, done / total_)) : 1.0;
  double rate = elapsed > 0 ? (done - origin_) / elapsed : 0.0;
  double eta = rate > 0 ? (total_ - done) / rate : -1.0;
  std::ostringstream os;
  os << label_ << " ";
  if (tty_) {
    const int width = 28;
    int filled = static_cast<int>(frac * width);
    os << "[" << std::string(filled, '#') << std::string(width - filled, '.') << "] ";
  }
  os << std::fixed << std::setprecision(1) << 100.0 * frac << "% " << std::setprecision(3) << done
     << "/" << total_ << (unit_.empty() ? "" : " " + unit_) << "  " << std::defaultfloat
     << std::setprecision(3) << rate  // 3 significant digits: a slow run's 0.000312 s/s
     << (unit_.empty() ? "" : " " + unit_) << "/s  elapsed " << duration(elapsed)
     << "  ETA " << (final ? "0s" : duration(eta));
  if (!extra.empty()) os << "  " << extra;
  if (tty_) {
    std::cerr << "\r" << os.str() << "\033[K" << (final ? "\n" : "") << std::flush;
  } else {
    log::info() << os.str();
  }
}

}  // namespace vsph
