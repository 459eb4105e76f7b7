// Levelled logging to stderr (and optionally a log file), and a progress reporter that draws a
// bar with rate and ETA on a terminal and prints periodic plain lines otherwise.
#pragma once
#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>

namespace vsph::log {

enum class Level { Error = 0, Warn = 1, Info = 2, Debug = 3 };

void set_level(Level level);
Level level();
/// Parses "error", "warn", "info", "debug"; throws on anything else.
Level parse_level(const std::string& name);
/// Also append every message to this file (empty path: stop).
void set_file(const std::filesystem::path& path);
void write(Level level, const std::string& message);

/// One log line built with <<, written when it goes out of scope.
class Line {
 public:
  explicit Line(Level level) : level_(level) {}
  ~Line() { write(level_, os_.str()); }
  template <class T>
  Line& operator<<(const T& v) {
    os_ << v;
    return *this;
  }

 private:
  Level level_;
  std::ostringstream os_;
};

inline Line error() { return Line(Level::Error); }
inline Line warn() { return Line(Level::Warn); }
inline Line info() { return Line(Level::Info); }
inline Line debug() { return Line(Level::Debug); }

}  // namespace vsph::log

namespace vsph {

/// Progress of a long loop: `update(done)` with done in [0, total] in the loop's own unit.
class Progress {
 public:
  Progress(std::string label, double total, std::string unit = "",
           double plain_interval_s = 10.0);
  ~Progress();
  /// `extra` is appended to the line (for example the current step size).
  void update(double done, const std::string& extra = "");
  void finish(const std::string& extra = "");
  /// The loop resumed at `done` (a checkpoint): rate and ETA count only this run's progress.
  void resume_at(double done) { origin_ = done; }

 private:
  void draw(double done, const std::string& extra, bool final);
  std::string label_, unit_;
  double total_, interval_, origin_ = 0.0;
  bool tty_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace vsph
