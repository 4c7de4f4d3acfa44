include(GoogleTest)

# Tests read the ready-made scenes from the source tree and may run the CLI binary.
set(FIBERMPS_TEST_DEFINITIONS
  FIBERMPS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  FIBERMPS_BINARY="$<TARGET_FILE:fibermps>"
  FIBERMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(fibermps_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${FIBERMPS_TEST_DEFINITIONS})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  # ctest runs tests side by side (-j2): one thread each, or their OpenMP threads would
  # outnumber the cores and wait for each other at every barrier (ctest: 165 s -> 742 s).
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} ENVIRONMENT OMP_NUM_THREADS=1
                       DISCOVERY_TIMEOUT 30)
endfunction()

fibermps_test(core_test LABEL unit
  SOURCES unit/KernelTest.cpp unit/CellGridTest.cpp unit/JefferyTest.cpp LIBS fibermps_core)
fibermps_test(mps_test LABEL unit
  SOURCES unit/OperatorsTest.cpp unit/PressurePoissonTest.cpp unit/InflowEmitterTest.cpp unit/WallMotionTest.cpp
          unit/FreeSurfaceTest.cpp unit/ViscosityImplicitTest.cpp unit/DirectSolverTest.cpp unit/AutoSolverTest.cpp
          unit/SparseAssemblyTest.cpp unit/VelocityGradientTest.cpp unit/FiberAmbientFlowTest.cpp unit/ViscousTermTest.cpp
          unit/ParticleShiftingTest.cpp unit/UnknownSetTest.cpp
  LIBS fibermps_mps)
fibermps_test(scene_test LABEL unit
  SOURCES unit/SceneLoaderTest.cpp unit/SceneKeysTest.cpp unit/GeometryTest.cpp unit/FiberPlacementTest.cpp
  LIBS fibermps_scene)
fibermps_test(io_test LABEL unit
  SOURCES unit/FrameWriterTest.cpp LIBS fibermps_io ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS io_test MODULES ${VTK_LIBRARIES})
fibermps_test(rigid_test LABEL unit
  SOURCES unit/BulletWorld2DTest.cpp unit/FiberCouplerTest.cpp LIBS fibermps_rigid)
fibermps_test(analysis_test LABEL unit
  SOURCES unit/OrientationStatsTest.cpp unit/JefferyOrbitTest.cpp unit/FillMonitorTest.cpp
          unit/OrientationDistributionTest.cpp unit/OrientationTensorTest.cpp unit/InteractionFitTest.cpp
  LIBS fibermps_analysis)
fibermps_test(cli_test LABEL unit
  SOURCES unit/CliTest.cpp LIBS fibermps_core)
add_dependencies(cli_test fibermps)

fibermps_test(hydrostatic_test LABEL validation TIMEOUT 600
  SOURCES validation/HydrostaticTest.cpp LIBS fibermps_app_lib)
fibermps_test(dam_break_test LABEL validation TIMEOUT 900
  SOURCES validation/DamBreakTest.cpp LIBS fibermps_app_lib)
fibermps_test(couette_test LABEL validation TIMEOUT 600
  SOURCES validation/CouetteTest.cpp LIBS fibermps_app_lib)
fibermps_test(progress_test LABEL unit
  SOURCES unit/ProgressLineTest.cpp LIBS fibermps_app_lib)
fibermps_test(domain_exit_test LABEL validation TIMEOUT 300
  SOURCES validation/DomainExitTest.cpp LIBS fibermps_app_lib)
fibermps_test(inflow_test LABEL validation TIMEOUT 300
  SOURCES validation/InflowTest.cpp LIBS fibermps_app_lib)

# Benchmarks: built with the tests, run by hand (not part of ctest).
function(fibermps_bench name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fibermps_app_lib)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${FIBERMPS_TEST_DEFINITIONS})
endfunction()
fibermps_bench(bench_straight_path bench/StraightPathBench.cpp)
fibermps_bench(bench_fibers bench/FiberBench.cpp)
fibermps_bench(bench_t_bifurcation bench/TBifurcationBench.cpp)
fibermps_bench(bench_stability bench/StabilityBench.cpp)
fibermps_bench(bench_sweep bench/SweepBench.cpp)
fibermps_bench(bench_kernels bench/KernelsBench.cpp)
fibermps_bench(bench_fit_ci bench/InteractionFitBench.cpp)
add_dependencies(bench_fit_ci fibermps)
fibermps_bench(bench_scale bench/ScaleBench.cpp)
add_dependencies(bench_scale fibermps)
target_link_libraries(bench_kernels PRIVATE benchmark::benchmark)
fibermps_test(straight_path_test LABEL validation TIMEOUT 600
  SOURCES validation/StraightPathTest.cpp LIBS fibermps_app_lib)
fibermps_test(inflow_fibers_test LABEL validation TIMEOUT 300
  SOURCES validation/InflowFibersTest.cpp LIBS fibermps_app_lib)
fibermps_test(skin_core_test LABEL validation TIMEOUT 900
  SOURCES validation/SkinCoreTest.cpp LIBS fibermps_app_lib)
fibermps_test(t_bifurcation_test LABEL validation TIMEOUT 600
  SOURCES validation/TBifurcationTest.cpp LIBS fibermps_app_lib)
fibermps_test(stability_test LABEL validation TIMEOUT 300
  SOURCES validation/StabilityTest.cpp LIBS fibermps_app_lib)
fibermps_test(orientation_model_test LABEL validation TIMEOUT 300
  SOURCES validation/OrientationModelTest.cpp LIBS fibermps_app_lib)
add_dependencies(orientation_model_test fibermps)
fibermps_test(stages_test LABEL validation TIMEOUT 120
  SOURCES validation/StagesTest.cpp LIBS fibermps_app_lib)
fibermps_test(threads_test LABEL validation TIMEOUT 300
  SOURCES validation/ThreadsTest.cpp LIBS fibermps_app_lib)
fibermps_test(checkpoint_test LABEL validation TIMEOUT 300
  SOURCES validation/CheckpointTest.cpp LIBS fibermps_app_lib)
fibermps_test(fill_test LABEL validation TIMEOUT 300
  SOURCES validation/FillTest.cpp LIBS fibermps_app_lib)
fibermps_test(ensemble_test LABEL validation TIMEOUT 300
  SOURCES validation/EnsembleTest.cpp LIBS fibermps_analysis)
add_dependencies(ensemble_test fibermps)
if(FIBERMPS_HAVE_MPI AND MPIEXEC_EXECUTABLE)  # the MPI case runs `mpirun -np 2 fibermps ensemble`
  target_compile_definitions(ensemble_test PRIVATE FIBERMPS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
fibermps_test(output_test LABEL validation TIMEOUT 300
  SOURCES validation/OutputTest.cpp LIBS fibermps_app_lib ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS output_test MODULES ${VTK_LIBRARIES})
fibermps_test(jeffery_test LABEL validation TIMEOUT 900
  SOURCES validation/JefferyTest.cpp LIBS fibermps_app_lib)
fibermps_test(fiber_contact_test LABEL validation TIMEOUT 900
  SOURCES validation/FiberContactTest.cpp LIBS fibermps_app_lib)
