#pragma once
// Particle frames as VTK XML PolyData (.vtp, binary, zlib-compressed), one file per
// frame in DIR/frames/, and DIR/frames.pvd listing them with their times so ParaView
// opens the series at once. Each frame is written under a temporary name and renamed.
#include <string>
#include <vector>

#include "core/NamedField.h"
#include "core/ParticleSet.h"
#include "io/VtpSeries.h"

namespace fibermps {

class FrameWriter {
 public:
  // fields: names from knownOutputFields(); "id" is always written.
  FrameWriter(std::string outputDir, std::vector<std::string> fields);
  // Throws std::runtime_error when a file cannot be written. extra: fields computed
  // elsewhere (analysis/FlowAnalysis), one value per particle, written as they are; pnd:
  // the number density to write instead of particles.pnd (which holds the last step's).
  void write(const ParticleSet& particles, double time, const std::vector<NamedField>& extra = {},
             const std::vector<double>* pnd = nullptr);
  long framesWritten() const { return series_.size(); }
  void saveState(StateWriter& out) const { series_.saveState(out); }
  void loadState(StateReader& in) { series_.loadState(in); }

 private:
  VtpSeries series_;
  std::vector<std::string> fields_;
};

// Writes one particle set to a .vtp file (atomically); used by FrameWriter.
// Field data: TimeValue, "<array>_unit" for every array, kind_names with "kind"
// (docs/output.md).
void writeParticlesVtp(const ParticleSet& particles, const std::vector<std::string>& fields, const std::string& path,
                       double time = 0.0, const std::vector<NamedField>& extra = {},
                       const std::vector<double>* pnd = nullptr);

}  // namespace fibermps
