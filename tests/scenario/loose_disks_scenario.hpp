#pragma once
// A small settle scenario of loose disks (100 disks of 0.2-0.3 mm in a 10 mm x 15 mm box), the input
// the override and runnable-check tests change key by key.

#include <string>

namespace creepdem::test {

inline const std::string kLooseDisks = R"(name = "t"
[simulation]
timestep = "auto"
[box]
width = 0.01
height = 0.015
[particles]
generator = "random"
count = 100
radius_min = 0.2e-3
radius_max = 0.3e-3
[contacts.ball_ball]
model = "linear"
effective_modulus = 1e8
friction = 0.4
[protocol]
kind = "settle"
max_steps = 100
)";

}  // namespace creepdem::test
