// Time series of particle sets (results.h5) and the XDMF files that let ParaView open
// particles.h5 and play results.h5 (Debian's VTK has no XDMF module, so the XML is written here).
//
// results.h5 layout:
//   /time                       (nt) s, the output times
//   /steps/<k:06d>/             a particle set (particles.hpp layout), attribute "time"
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "valvesph/core/h5.hpp"
#include "valvesph/core/particles.hpp"

namespace vsph {

/// Appends snapshots to a results file; `open` continues an existing file (resume).
class ResultsWriter {
 public:
  static ResultsWriter create(const fs::path& path);
  static ResultsWriter open(const fs::path& path);
  /// Adds one output step; returns its index.
  size_t append(double time, const ParticleSet& snapshot);
  /// Sets the step's scalars (a JSON object: step, dt, flows, ...; read by scalars()).
  void set_scalars(size_t k, const json& scalars);
  /// Drops steps with time > t (resume after a checkpoint at t).
  void truncate_after(double t);
  const std::vector<double>& times() const { return times_; }
  /// Writes /time and flushes (throws naming the file if the disk refuses it); the destructor
  /// flushes too but cannot report a failure: call flush() after the last append.
  void flush();
  ~ResultsWriter();
  ResultsWriter(ResultsWriter&&) = default;

 private:
  ResultsWriter() = default;
  fs::path path_;
  h5::Handle file_;
  std::vector<double> times_;
};

/// Rewrites a results file with only what it holds now: the space of the steps a resume
/// dropped, and of the rewritten /time, is given back (the file is replaced atomically).
void compact_results(const fs::path& path);

/// Reads a results file step by step.
class ResultsReader {
 public:
  explicit ResultsReader(const fs::path& path);
  const std::vector<double>& times() const { return times_; }
  size_t steps() const { return times_.size(); }
  /// Reads step k (only the named fields if `fields` is not empty).
  ParticleSet step(size_t k, const std::vector<std::string>& fields = {}) const;
  /// The scalars set for step k (an empty object if none); throws naming the file if they
  /// are not a JSON object.
  json scalars(size_t k) const;

 private:
  fs::path path_;
  h5::Handle file_;
  std::vector<double> times_;
};

/// Group name of output step k ("/steps/000012").
std::string step_group(size_t k);

/// One particle set inside an HDF5 file, for an XDMF file to point at.
struct XdmfFrame {
  double time = 0.0;       // ignored for a single frame without time
  std::string group;       // "/" or "/steps/000012"
  const ParticleSet* set;  // bodies, counts and field shapes (data itself is not read)
};

/// Writes an XDMF file describing frames of `h5_name` (a path relative to the XDMF file).
/// With more than one frame, or `temporal`, it is a temporal collection ParaView plays.
void write_xdmf(const fs::path& xdmf_path, const std::string& h5_name,
                const std::vector<XdmfFrame>& frames, bool temporal);

}  // namespace vsph
