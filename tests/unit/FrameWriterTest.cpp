// A written frame reads back with VTK's own reader: point count, fields, values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <vtkCellData.h>

#include "io/FiberFrameWriter.h"
#include "io/FrameWriter.h"

namespace fibermps {

TEST(FrameWriter, FramesReadBackWithVtkAndSeriesListsThem) {
  const auto dir = std::filesystem::temp_directory_path() / "fibermps_frame_test";
  std::filesystem::remove_all(dir);
  ParticleSet p;
  for (int i = 0; i < 37; ++i)
    p.add(Vec2(1e-3 * i + 1.23456789e-4, -2e-4 * i), i % 3 ? ParticleKind::Fluid : ParticleKind::Wall,
          Vec2(0.1 * i, -0.2 * i), i % 5 == 0 ? i / 5 : -1);
  for (int i = 0; i < 37; ++i) p.pressure[i] = 10.0 * i;
  FrameWriter writer(dir.string(), {"velocity", "pressure", "pnd", "kind", "fiber_id", "free_surface"});
  writer.write(p, 0.0);
  writer.write(p, 0.125);
  EXPECT_EQ(writer.framesWritten(), 2);

  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName((dir / "frames/frame_000001.vtp").string().c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 37);
  double x[3];
  poly->GetPoint(36, x);
  EXPECT_DOUBLE_EQ(x[0], p.position[36].x());  // double-precision points
  auto* pressure = vtkDoubleArray::SafeDownCast(poly->GetPointData()->GetArray("pressure"));
  ASSERT_NE(pressure, nullptr);
  EXPECT_DOUBLE_EQ(pressure->GetValue(20), 200.0);
  auto* velocity = vtkDoubleArray::SafeDownCast(poly->GetPointData()->GetArray("velocity"));
  ASSERT_NE(velocity, nullptr);
  EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
  EXPECT_DOUBLE_EQ(velocity->GetComponent(10, 1), -2.0);
  auto* kind = vtkIntArray::SafeDownCast(poly->GetPointData()->GetArray("kind"));
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->GetValue(3), int(ParticleKind::Wall));
  auto* fiber = vtkIntArray::SafeDownCast(poly->GetPointData()->GetArray("fiber_id"));
  ASSERT_NE(fiber, nullptr);
  EXPECT_EQ(fiber->GetValue(10), 2);
  for (const char* name : {"pnd", "free_surface", "id"}) EXPECT_NE(poly->GetPointData()->GetArray(name), nullptr) << name;

  std::ifstream pvd(dir / "frames.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  EXPECT_NE(text.str().find("timestep=\"0.125\" group=\"\" part=\"0\" file=\"frames/frame_000001.vtp\""),
            std::string::npos);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "leftover " << entry.path();
  std::filesystem::remove_all(dir);
}

TEST(FiberFrameWriter, OneLinePerFiberWithItsAngleAndContacts) {
  const auto dir = std::filesystem::temp_directory_path() / "fibermps_fiber_frame_test";
  std::filesystem::remove_all(dir);
  FiberSet fibers;
  fibers.spacing = 0.25e-3;
  Fiber a;
  a.count = 4;
  a.centre = Vec2(1e-3, 2e-3);
  a.angle = -M_PI / 4;  // folds to 135 degrees
  a.angularVelocity = -12.5;
  a.contacts = 2;
  Fiber b = a;
  b.count = 10;
  b.angle = 2 * M_PI + M_PI / 6;  // 30 degrees
  b.contacts = 0;
  fibers.fibers = {a, b};
  FiberFrameWriter writer(dir.string());
  writer.write(fibers, 0.5);
  ASSERT_TRUE(std::filesystem::exists(dir / "fibers.pvd"));
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName((dir / "fibers" / "fibers_000000.vtp").string().c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfLines(), 2);
  ASSERT_EQ(poly->GetNumberOfPoints(), 4);
  // Fiber b spans its full length N l0 = 2.5 mm, end to end.
  double p0[3], p1[3];
  poly->GetPoint(2, p0);
  poly->GetPoint(3, p1);
  EXPECT_NEAR(std::hypot(p1[0] - p0[0], p1[1] - p0[1]), 2.5e-3, 1e-15);
  auto* angle = vtkDoubleArray::SafeDownCast(poly->GetCellData()->GetArray("angle"));
  auto* contacts = vtkIntArray::SafeDownCast(poly->GetCellData()->GetArray("contacts"));
  auto* omega = vtkDoubleArray::SafeDownCast(poly->GetCellData()->GetArray("angular_velocity"));
  ASSERT_TRUE(angle && contacts && omega && poly->GetCellData()->GetArray("fiber_id"));
  EXPECT_NEAR(angle->GetValue(0), 135.0, 1e-9);
  EXPECT_NEAR(angle->GetValue(1), 30.0, 1e-9);
  EXPECT_EQ(contacts->GetValue(0), 2);
  EXPECT_DOUBLE_EQ(omega->GetValue(0), -12.5);
  std::filesystem::remove_all(dir);
}

}  // namespace fibermps
