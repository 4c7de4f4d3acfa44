add_library(fibermps_mps
  CholmodSolver.cpp
  CollisionGuard.cpp
  ConjugateGradientSolver.cpp
  FluidSolver.cpp
  FreeSurface.cpp
  InflowEmitter.cpp
  Operators.cpp
  PressureCorrection.cpp
  PressurePoisson.cpp
  StabilityCheck.cpp
  StokesPressure.cpp
  TimeStep.cpp
  ViscosityExplicit.cpp
  ViscosityImplicit.cpp
  ViscosityImplicitFibers.cpp
  WallMotion.cpp)
target_link_libraries(fibermps_mps PUBLIC fibermps_core PRIVATE CHOLMOD::CHOLMOD)
