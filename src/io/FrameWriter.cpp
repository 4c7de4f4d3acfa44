#include "io/FrameWriter.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include "io/AtomicFile.h"
#include "io/VtkArrays.h"
#include "io/VtpSeries.h"

namespace fibermps {
namespace {

bool wants(const std::vector<std::string>& fields, const char* name) {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}


}  // namespace

void writeParticlesVtp(const ParticleSet& p, const std::vector<std::string>& fields, const std::string& path,
                       double time, const std::vector<NamedField>& extra, const std::vector<double>* pnd) {
  const std::size_t n = p.size();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();  // float32 would lose digits at millimetre scale
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  for (std::size_t i = 0; i < n; ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), p.position[i].x(), p.position[i].y(), 0.0);
    const vtkIdType id = static_cast<vtkIdType>(i);
    vertices->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(vertices);

  vtkPointData* data = poly->GetPointData();
  vtkFieldData* field = poly->GetFieldData();
  addTimeValue(field, time);
  addScalarArray<vtkIntArray>(data, field, "id", "1", n, [&](std::size_t i) { return p.id[i]; });
  if (wants(fields, "velocity"))
    addVectorArray(data, field, "velocity", "m/s", n, [&](std::size_t i) { return p.velocity[i]; });
  if (wants(fields, "pressure"))
    addScalarArray<vtkDoubleArray>(data, field, "pressure", "Pa", n, [&](std::size_t i) { return p.pressure[i]; });
  if (wants(fields, "pnd")) {
    const std::vector<double>& values = pnd ? *pnd : p.pnd;
    addScalarArray<vtkDoubleArray>(data, field, "pnd", "1", n, [&](std::size_t i) { return values[i]; });
  }
  if (wants(fields, "kind")) {
    addScalarArray<vtkIntArray>(data, field, "kind", "1", n, [&](std::size_t i) { return int(p.kind[i]); });
    std::vector<std::string> names;
    for (int k = 0; k < kParticleKindCount; ++k) names.push_back(kindName(static_cast<ParticleKind>(k)));
    addFieldText(field, "kind_names", names);  // kind_names[k] names kind k
  }
  if (wants(fields, "fiber_id"))
    addScalarArray<vtkIntArray>(data, field, "fiber_id", "1", n, [&](std::size_t i) { return p.fiberId[i]; });
  if (wants(fields, "free_surface"))
    addScalarArray<vtkUnsignedCharArray>(data, field, "free_surface", "1", n,
                                         [&](std::size_t i) { return p.freeSurface[i]; });
  for (const NamedField& extraField : extra) {
    if (extraField.values.size() != n)
      throw std::runtime_error("field " + extraField.name + " has " + std::to_string(extraField.values.size()) +
                               " values for " + std::to_string(n) + " particles");
    addScalarArray<vtkDoubleArray>(data, field, extraField.name.c_str(), extraField.unit.c_str(), n,
                                   [&](std::size_t i) { return extraField.values[i]; });
  }

  writePolyDataFile(poly, path);
}

FrameWriter::FrameWriter(std::string outputDir, std::vector<std::string> fields)
    : series_(std::move(outputDir), "frames", "frame"), fields_(std::move(fields)) {}

void FrameWriter::write(const ParticleSet& particles, double time, const std::vector<NamedField>& extra,
                        const std::vector<double>* pnd) {
  writeParticlesVtp(particles, fields_, series_.nextPath(), time, extra, pnd);
  series_.added(time);
}

}  // namespace fibermps
