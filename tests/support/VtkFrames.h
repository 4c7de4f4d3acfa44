#pragma once
// Reading a written frame back with VTK's own reader, for the tests of the output.
#include <filesystem>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

namespace fibermps::testing {

inline vtkSmartPointer<vtkPolyData> readVtp(const std::filesystem::path& path) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
  return poly;
}

}  // namespace fibermps::testing
