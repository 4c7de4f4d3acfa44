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

void writeParticlesVtp(const ParticleSet& p, const std::vector<std::string>& fields,
                       const std::string& path, const std::vector<NamedField>& extra) {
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
  addScalarArray<vtkIntArray>(data, "id", n, [&](std::size_t i) { return p.id[i]; });
  if (wants(fields, "velocity")) {
    auto v = vtkSmartPointer<vtkDoubleArray>::New();
    v->SetName("velocity");
    v->SetNumberOfComponents(3);  // 3 components so ParaView glyphs work directly
    v->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i)
      v->SetTuple3(static_cast<vtkIdType>(i), p.velocity[i].x(), p.velocity[i].y(), 0.0);
    poly->GetPointData()->AddArray(v);
  }
  if (wants(fields, "pressure"))
    addScalarArray<vtkDoubleArray>(data, "pressure", n, [&](std::size_t i) { return p.pressure[i]; });
  if (wants(fields, "pnd"))
    addScalarArray<vtkDoubleArray>(data, "pnd", n, [&](std::size_t i) { return p.pnd[i]; });
  if (wants(fields, "kind"))
    addScalarArray<vtkIntArray>(data, "kind", n, [&](std::size_t i) { return int(p.kind[i]); });
  if (wants(fields, "fiber_id"))
    addScalarArray<vtkIntArray>(data, "fiber_id", n, [&](std::size_t i) { return p.fiberId[i]; });
  if (wants(fields, "free_surface"))
    addScalarArray<vtkUnsignedCharArray>(data, "free_surface", n,
                                    [&](std::size_t i) { return p.freeSurface[i]; });
  for (const NamedField& field : extra) {
    if (field.values.size() != n)
      throw std::runtime_error("field " + field.name + " has " + std::to_string(field.values.size()) +
                               " values for " + std::to_string(n) + " particles");
    addScalarArray<vtkDoubleArray>(data, field.name.c_str(), n, [&](std::size_t i) { return field.values[i]; });
  }

  writePolyDataFile(poly, path);
}

FrameWriter::FrameWriter(std::string outputDir, std::vector<std::string> fields)
    : series_(std::move(outputDir), "frames", "frame"), fields_(std::move(fields)) {}

void FrameWriter::write(const ParticleSet& particles, double time, const std::vector<NamedField>& extra) {
  writeParticlesVtp(particles, fields_, series_.nextPath(), extra);
  series_.added(time);
}

}  // namespace fibermps
