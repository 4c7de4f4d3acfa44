#include "io/FiberFrameWriter.h"

#include "io/VtkArrays.h"

#include <cmath>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fibermps {
void writeFibersVtp(const FiberSet& fibers, const std::string& path, double time,
                    const std::vector<NamedField>& extra) {
  const std::size_t n = fibers.size();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(2 * n));
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (std::size_t f = 0; f < n; ++f) {
    const Fiber& fiber = fibers.fibers[f];
    const Vec2 half = (0.5 * fiber.count * fibers.spacing) * fibers.axis(fiber);
    const Vec2 a = fiber.centre - half, b = fiber.centre + half;
    const vtkIdType ends[2] = {static_cast<vtkIdType>(2 * f), static_cast<vtkIdType>(2 * f + 1)};
    points->SetPoint(ends[0], a.x(), a.y(), 0.0);
    points->SetPoint(ends[1], b.x(), b.y(), 0.0);
    lines->InsertNextCell(2, ends);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  vtkCellData* cells = poly->GetCellData();
  vtkFieldData* field = poly->GetFieldData();
  addTimeValue(field, time);
  const auto& f = fibers.fibers;
  addScalarArray<vtkIntArray>(cells, field, "fiber_id", "1", n, [](std::size_t k) { return static_cast<int>(k); });
  addScalarArray<vtkDoubleArray>(cells, field, "angle", "deg", n,
                                 [&](std::size_t k) { return foldedAngleDegrees(f[k].angle); });
  addVectorArray(cells, field, "direction", "1", n, [&](std::size_t k) { return fibers.axis(f[k]); });
  addScalarArray<vtkDoubleArray>(cells, field, "a11", "1", n,
                                 [&](std::size_t k) { return std::pow(std::cos(f[k].angle), 2); });
  addScalarArray<vtkDoubleArray>(cells, field, "a12", "1", n,
                                 [&](std::size_t k) { return std::cos(f[k].angle) * std::sin(f[k].angle); });
  addScalarArray<vtkDoubleArray>(cells, field, "angular_velocity", "rad/s", n,
                                 [&](std::size_t k) { return f[k].angularVelocity; });
  addScalarArray<vtkIntArray>(cells, field, "contacts", "1", n, [&](std::size_t k) { return f[k].contacts; });
  for (const NamedField& e : extra)
    addScalarArray<vtkDoubleArray>(cells, field, e.name.c_str(), e.unit.c_str(), n,
                                   [&](std::size_t k) { return e.values[k]; });
  writePolyDataFile(poly, path);
}

FiberFrameWriter::FiberFrameWriter(std::string outputDir) : series_(std::move(outputDir), "fibers", "fibers") {}

void FiberFrameWriter::write(const FiberSet& fibers, double time, const std::vector<NamedField>& extra) {
  writeFibersVtp(fibers, series_.nextPath(), time, extra);
  series_.added(time);
}

}  // namespace fibermps
