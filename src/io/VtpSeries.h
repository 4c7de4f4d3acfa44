#pragma once
// A time series of .vtp files in DIR/<name>/ with DIR/<name>.pvd listing them with their
// times, so ParaView opens the series at once. The .pvd is rewritten after every file.
#include <string>
#include <vector>

#include "core/StateStream.h"

class vtkPolyData;

namespace fibermps {

class VtpSeries {
 public:
  VtpSeries(std::string outputDir, std::string name, std::string filePrefix);
  // Where the next file goes (write it there, then call added()).
  std::string nextPath() const;
  // Throws std::runtime_error when the collection cannot be written.
  void added(double time);
  long size() const { return static_cast<long>(times_.size()); }
  // The frames written so far, for checkpoints: a resumed run goes on numbering them.
  void saveState(StateWriter& out) const {
    out.tag("series");
    out.putList(times_);
  }
  void loadState(StateReader& in) {
    in.expectTag("series");
    in.getList(times_);
  }

 private:
  std::string fileName(long index) const;

  std::string dir_, name_, prefix_;
  std::vector<double> times_;
};

// Writes poly to path (binary, zlib) under a temporary name and renames it; throws
// std::runtime_error on failure.
void writePolyDataFile(vtkPolyData* poly, const std::string& path);

}  // namespace fibermps
