target_sources(creepdem_engine PRIVATE
  broad_phase.cpp
  crack.cpp
  fire.cpp
  thread_governor.cpp
  world.cpp
  models/bond_failure.cpp
  models/burgers.cpp
  models/linear.cpp
  models/parallel_bond.cpp
  models/smooth_joint.cpp
)
