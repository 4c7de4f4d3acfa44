// What a ParaView user opens: the T-bifurcation's first 0.004 s (inflow, fibers entering
// with it). Every frame states its time and units; the number density written is the one
// the particles have at the frame's positions, inserted particles too; the fiber frames
// carry unit direction vectors along their angle, the first one (no fibers yet) every
// array. And the render script, where pvpython is installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include "support/RunScene.h"
#include "support/VtkFrames.h"

namespace fibermps {
namespace {

using testing::readVtp;

std::filesystem::path lastFile(const std::filesystem::path& folder) {
  std::filesystem::path last;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().extension() == ".vtp" && e.path() > last) last = e.path();
  return last;
}

class Output : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const RunSummary s = testing::runSceneFile(testing::sceneFile("t_bifurcation.json"),
                                               {"time.end=0.004", "output.every=0.002"}, dir_);
    ASSERT_EQ(s.status, "ok") << s.message;
    // summary.json counts the particles at the start and at the end: the inflow added resin.
    EXPECT_EQ(s.particleCountsAtEnd[2], s.particleCounts[2]);  // dummy walls stay
    EXPECT_GT(s.particleCountsAtEnd[0], s.particleCounts[0] + 100);
    EXPECT_GT(s.particleCountsAtEnd[3], 0u);  // fibers came in with it
    std::ifstream json(dir_ / "summary.json");
    const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\"particles_at_end\": {\n    \"fluid\": " + std::to_string(s.particleCountsAtEnd[0])),
              std::string::npos) << text.substr(0, 400);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::filesystem::path dir_;
};
std::filesystem::path Output::dir_;

TEST_F(Output, ParticleFramesCarryTheirTimeUnitsAndTrueNumberDensity) {
  for (const char* name : {"frame_000000.vtp", "frame_000002.vtp"}) {
    const vtkSmartPointer<vtkPolyData> poly = readVtp(dir_ / "frames" / name);
    vtkFieldData* field = poly->GetFieldData();
    ASSERT_NE(field->GetArray("TimeValue"), nullptr) << name;
    vtkPointData* data = poly->GetPointData();
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
      EXPECT_NE(field->GetAbstractArray((std::string(data->GetArrayName(a)) + "_unit").c_str()), nullptr)
          << name << ": " << data->GetArrayName(a);
    auto* kinds = vtkStringArray::SafeDownCast(field->GetAbstractArray("kind_names"));
    ASSERT_NE(kinds, nullptr);
    EXPECT_EQ(kinds->GetValue(0), "fluid");
    EXPECT_EQ(kinds->GetValue(3), "fiber");
    // Every resin particle has neighbours, so a number density well above 0, including
    // the columns the inflow inserted since the last step and the first frame's.
    auto* pnd = vtkDoubleArray::SafeDownCast(data->GetArray("pnd"));
    auto* kind = vtkIntArray::SafeDownCast(data->GetArray("kind"));
    ASSERT_TRUE(pnd && kind);
    double lowest = 1e300;
    for (vtkIdType i = 0; i < pnd->GetNumberOfTuples(); ++i)
      if (kind->GetValue(i) == 0) lowest = std::min(lowest, pnd->GetValue(i));
    EXPECT_GT(lowest, 1.0) << name;  // n0 is 6.54; a particle with one neighbour has >= 0.05
  }
  const vtkSmartPointer<vtkPolyData> last = readVtp(dir_ / "frames" / "frame_000002.vtp");
  auto* time = vtkDoubleArray::SafeDownCast(last->GetFieldData()->GetArray("TimeValue"));
  ASSERT_NE(time, nullptr);
  EXPECT_NEAR(time->GetValue(0), 0.004, 1e-12);
}

TEST_F(Output, FiberFramesHaveEveryArrayAndUnitDirections) {
  const vtkSmartPointer<vtkPolyData> first = readVtp(dir_ / "fibers" / "fibers_000000.vtp");
  EXPECT_EQ(first->GetNumberOfLines(), 0);  // the fill starts without fibers
  for (const char* name : {"fiber_id", "angle", "direction", "a11", "a12", "angular_velocity", "contacts",
                           "flow_shear_rate", "flow_vorticity", "flow_fitted"})
    EXPECT_NE(first->GetCellData()->GetArray(name), nullptr) << name;
  const vtkSmartPointer<vtkPolyData> last = readVtp(lastFile(dir_ / "fibers"));
  ASSERT_GT(last->GetNumberOfLines(), 0);
  auto* direction = vtkDoubleArray::SafeDownCast(last->GetCellData()->GetArray("direction"));
  auto* angle = vtkDoubleArray::SafeDownCast(last->GetCellData()->GetArray("angle"));
  ASSERT_TRUE(direction && angle);
  for (vtkIdType f = 0; f < direction->GetNumberOfTuples(); ++f) {
    double d[3];
    direction->GetTuple(f, d);
    EXPECT_NEAR(std::hypot(d[0], d[1]), 1.0, 1e-12);
    const double folded = angle->GetValue(f) * M_PI / 180;
    EXPECT_NEAR(d[0] * std::sin(folded) - d[1] * std::cos(folded), 0.0, 1e-9) << "fiber " << f;
  }
}

// The flow each fiber turned in (the fit around it, mps/FiberAmbientFlow.h) is in the
// fiber frames: in the 500 1/s shear box of jeffery_ar4 it reads 500 1/s of shear and
// -500 1/s of vorticity within 2 % in every frame after the first (measured: 0.03-1.1 %);
// a transposed or unfitted gradient fails. The paper's particle fit fits no flow and
// writes none.
TEST(FiberFrames, CarryTheFlowEachFiberTurnedIn) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "fibermps_fiber_flow_frames";
  const RunSummary s = testing::runSceneFile(testing::sceneFile("jeffery_ar4.json"), {"time.end=0.006"}, dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  for (int k = 0; k <= 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "fibers_%06d.vtp", k);
    const vtkSmartPointer<vtkPolyData> frame = readVtp(dir / "fibers" / name);
    auto* shear = vtkDoubleArray::SafeDownCast(frame->GetCellData()->GetArray("flow_shear_rate"));
    auto* vorticity = vtkDoubleArray::SafeDownCast(frame->GetCellData()->GetArray("flow_vorticity"));
    auto* fitted = vtkDoubleArray::SafeDownCast(frame->GetCellData()->GetArray("flow_fitted"));
    ASSERT_TRUE(shear && vorticity && fitted) << name;
    ASSERT_EQ(shear->GetNumberOfTuples(), 1) << name;
    EXPECT_NE(frame->GetFieldData()->GetAbstractArray("flow_shear_rate_unit"), nullptr);
    if (k == 0) {  // no step yet, no flow
      EXPECT_EQ(fitted->GetValue(0), 0.0);
      continue;
    }
    EXPECT_EQ(fitted->GetValue(0), 1.0) << name;
    EXPECT_NEAR(shear->GetValue(0), 500.0, 10.0) << name;
    EXPECT_NEAR(vorticity->GetValue(0), -500.0, 10.0) << name;
  }
  const RunSummary fit = testing::runSceneFile(
      testing::sceneFile("jeffery_ar4.json"),
      {"time.end=0.0012", "fibers.rotation=\"particle_fit\"", "fibers.equivalent_aspect_ratio=\"infinite\""}, dir);
  ASSERT_EQ(fit.status, "ok") << fit.message;
  const vtkSmartPointer<vtkPolyData> frame = readVtp(dir / "fibers" / "fibers_000001.vtp");
  EXPECT_EQ(frame->GetCellData()->GetArray("flow_shear_rate"), nullptr);
  EXPECT_NE(frame->GetCellData()->GetArray("angular_velocity"), nullptr);
  std::filesystem::remove_all(dir);
}

// tools/paraview/render.py under xvfb-run with Debian's pvpython. Debian 12's
// python3-paraview conflicts with python3-vtk9, which the build needs, so on a build
// machine this is skipped; where ParaView is installed it renders this run.
TEST_F(Output, RenderScriptWritesImages) {
  if (std::system("command -v pvpython >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "pvpython or xvfb-run not installed (apt-get install paraview python3-paraview xvfb; "
                    "on Debian 12 it cannot sit beside libvtk9-dev): render.py not tested";
  const std::string script = std::string(FIBERMPS_SOURCE_DIR) + "/tools/paraview/render.py";
  const std::string command = "xvfb-run -a pvpython " + script + " " + dir_.string() + " --array pressure > " +
                              (dir_ / "render.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << (dir_ / "render.log");
  bool image = false;
  for (const auto& e : std::filesystem::directory_iterator(dir_ / "images"))
    image = image || (e.path().extension() == ".png" && std::filesystem::file_size(e.path()) > 10000);
  EXPECT_TRUE(image);
}

}  // namespace
}  // namespace fibermps
