#include "io/FiberFrameWriter.h"

#include "io/VtkArrays.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fibermps {
void writeFibersVtp(const FiberSet& fibers, const std::string& path) {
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
  addScalarArray<vtkIntArray>(cells, "fiber_id", n, [](std::size_t f) { return static_cast<int>(f); });
  addScalarArray<vtkDoubleArray>(cells, "angle", n,
                                [&](std::size_t f) { return foldedAngleDegrees(fibers.fibers[f].angle); });
  addScalarArray<vtkDoubleArray>(cells, "angular_velocity", n,
                                [&](std::size_t f) { return fibers.fibers[f].angularVelocity; });
  addScalarArray<vtkIntArray>(cells, "contacts", n, [&](std::size_t f) { return fibers.fibers[f].contacts; });
  writePolyDataFile(poly, path);
}

FiberFrameWriter::FiberFrameWriter(std::string outputDir) : series_(std::move(outputDir), "fibers", "fibers") {}

void FiberFrameWriter::write(const FiberSet& fibers, double time) {
  writeFibersVtp(fibers, series_.nextPath());
  series_.added(time);
}

}  // namespace fibermps
