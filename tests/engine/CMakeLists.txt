creepdem_add_tests(creepdem_tests_engine unit
  test_batched_kernels.cpp
  test_broad_phase.cpp
  test_burgers.cpp
  test_burgers_exponential.cpp
  test_burgers_solve_friction.cpp
  test_crack.cpp
  test_linear_model.cpp
  test_parallel_bond.cpp
  test_smooth_joint.cpp
  test_world.cpp
  test_toy_model.cpp
  test_thread_governor.cpp
)
creepdem_add_tests(creepdem_tests_engine_physics physics
  test_bbm_assembly.cpp
  test_burgers_world.cpp
  test_collision.cpp
  test_gravity_wall.cpp
  test_energy.cpp
  test_determinism.cpp
  test_fire.cpp
  test_parallel_bond_world.cpp
  test_smooth_joint_world.cpp
  test_world_state.cpp
)
