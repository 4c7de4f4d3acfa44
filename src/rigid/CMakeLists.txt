add_library(fibermps_rigid BulletWorld2D.cpp FiberCoupler.cpp)
target_link_libraries(fibermps_rigid PUBLIC fibermps_core PRIVATE Bullet::Bullet)
