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
#include <vtkFieldData.h>
#include <vtkStringArray.h>
#include <regex>

#include "io/FiberFrameWriter.h"
#include "support/VtkFrames.h"
#include "io/FrameWriter.h"

namespace fibermps {
namespace {

using testing::readVtp;

std::string fieldText(vtkPolyData* poly, const std::string& name, int index = 0) {
  auto* text = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray(name.c_str()));
  return text && index < text->GetNumberOfValues() ? text->GetValue(index) : std::string("(none)");
}

double timeValue(vtkPolyData* poly) {
  auto* t = vtkDoubleArray::SafeDownCast(poly->GetFieldData()->GetArray("TimeValue"));
  return t && t->GetNumberOfTuples() == 1 ? t->GetValue(0) : -1.0;
}

// Every file of a series against its .pvd: each frame's TimeValue is the time listed.
void expectTimesMatchThePvd(const std::filesystem::path& dir, const std::string& name) {
  std::ifstream pvd(dir / (name + ".pvd"));
  std::stringstream text;
  text << pvd.rdbuf();
  const std::string xml = text.str();
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  int count = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), entry); it != std::sregex_iterator(); ++it, ++count)
    EXPECT_DOUBLE_EQ(timeValue(readVtp(dir / (*it)[2].str())), std::stod((*it)[1].str())) << (*it)[2].str();
  EXPECT_GT(count, 0);
}

}  // namespace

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
  // The field data: the time, every array's unit, the kinds' names.
  EXPECT_DOUBLE_EQ(timeValue(poly), 0.125);
  EXPECT_EQ(fieldText(poly, "TimeValue_unit"), "s");
  for (int a = 0; a < poly->GetPointData()->GetNumberOfArrays(); ++a)
    EXPECT_NE(fieldText(poly, std::string(poly->GetPointData()->GetArrayName(a)) + "_unit"), "(none)")
        << poly->GetPointData()->GetArrayName(a);
  EXPECT_EQ(fieldText(poly, "velocity_unit"), "m/s");
  EXPECT_EQ(fieldText(poly, "pressure_unit"), "Pa");
  for (int k = 0; k < kParticleKindCount; ++k)
    EXPECT_EQ(fieldText(poly, "kind_names", k), kindName(static_cast<ParticleKind>(k)));
  expectTimesMatchThePvd(dir, "frames");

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
  // The direction: a unit vector along the folded angle (for glyphs), and a11, a12 of it.
  auto* direction = vtkDoubleArray::SafeDownCast(poly->GetCellData()->GetArray("direction"));
  auto* a11 = vtkDoubleArray::SafeDownCast(poly->GetCellData()->GetArray("a11"));
  auto* a12 = vtkDoubleArray::SafeDownCast(poly->GetCellData()->GetArray("a12"));
  ASSERT_TRUE(direction && a11 && a12);
  ASSERT_EQ(direction->GetNumberOfComponents(), 3);
  for (int f = 0; f < 2; ++f) {
    double d[3];
    direction->GetTuple(f, d);
    EXPECT_NEAR(std::hypot(d[0], d[1]), 1.0, 1e-12);
    const double folded = angle->GetValue(f) * M_PI / 180;  // the same line, either way along it
    EXPECT_NEAR(std::abs(d[0] * std::sin(folded) - d[1] * std::cos(folded)), 0.0, 1e-12);
    EXPECT_NEAR(a11->GetValue(f), d[0] * d[0], 1e-12);
    EXPECT_NEAR(a12->GetValue(f), d[0] * d[1], 1e-12);
  }
  EXPECT_NEAR(a11->GetValue(1), 0.75, 1e-12);  // 30 degrees
  EXPECT_DOUBLE_EQ(timeValue(poly), 0.5);
  EXPECT_EQ(fieldText(poly, "angle_unit"), "deg");
  EXPECT_EQ(fieldText(poly, "angular_velocity_unit"), "rad/s");
  expectTimesMatchThePvd(dir, "fibers");
  std::filesystem::remove_all(dir);
}

// A fill starts without fibers: its first fiber frame still lists every array, with no
// tuples, so ParaView knows them from the first time step.
TEST(FiberFrameWriter, AFrameWithoutFibersHasEveryArray) {
  const auto dir = std::filesystem::temp_directory_path() / "fibermps_empty_fiber_frame_test";
  std::filesystem::remove_all(dir);
  FiberSet fibers;
  fibers.spacing = 0.25e-3;
  FiberFrameWriter writer(dir.string());
  writer.write(fibers, 0.0);
  vtkSmartPointer<vtkPolyData> poly = readVtp(dir / "fibers" / "fibers_000000.vtp");
  EXPECT_EQ(poly->GetNumberOfLines(), 0);
  for (const char* name : {"fiber_id", "angle", "direction", "a11", "a12", "angular_velocity", "contacts"}) {
    vtkDataArray* array = poly->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), 0) << name;
  }
  EXPECT_DOUBLE_EQ(timeValue(poly), 0.0);
  std::filesystem::remove_all(dir);
}

}  // namespace fibermps
