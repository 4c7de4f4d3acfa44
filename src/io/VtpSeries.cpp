#include "io/VtpSeries.h"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include "io/AtomicFile.h"

namespace fibermps {

VtpSeries::VtpSeries(std::string outputDir, std::string name, std::string filePrefix)
    : dir_(std::move(outputDir)), name_(std::move(name)), prefix_(std::move(filePrefix)) {
  std::filesystem::create_directories(std::filesystem::path(dir_) / name_);
}

std::string VtpSeries::fileName(long index) const {
  char number[32];
  std::snprintf(number, sizeof number, "_%06ld.vtp", index);
  return name_ + "/" + prefix_ + number;
}

std::string VtpSeries::nextPath() const { return (std::filesystem::path(dir_) / fileName(size())).string(); }

void VtpSeries::added(double time) {
  times_.push_back(time);
  std::ostringstream xml;
  xml.precision(17);
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (long k = 0; k < size(); ++k)
    xml << "    <DataSet timestep=\"" << times_[k] << "\" group=\"\" part=\"0\" file=\"" << fileName(k)
        << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  const std::string path = (std::filesystem::path(dir_) / (name_ + ".pvd")).string();
  if (!writeFileAtomically(path, xml.str())) throw std::runtime_error("cannot write " + path);
}

void writePolyDataFile(vtkPolyData* poly, const std::string& path) {
  const std::string temporary = path + ".tmp.vtp";
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(poly);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw std::runtime_error("cannot write frame " + temporary);
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " + ec.message());
}

}  // namespace fibermps
