// The separation criterion's wave transit time (protocols/implicit_creep.hpp, wave_transit_time:
// height over the affine P-wave speed) against the wave itself: on the tiny bonded specimen at rest,
// without damping, the top platen starts to move down at a constant speed and the time at which the
// bottom platen feels it is measured in an explicit run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "protocols/implicit_creep.hpp"
#include "protocols/rock_setup.hpp"
#include "rock_scenario.hpp"

namespace creepdem {
namespace {

TEST(WaveTransit, TheBottomPlatenFeelsTheTopOneAfterTheEstimatedTransitTime) {
    const Scenario sc = parse_scenario(test::rock_scenario_head("wave", 30e6) + "[protocol]\nkind = \"uniaxial\"\n[output]\nvtk = false\n",
                                       "wave.toml");
    RockWorld rock = make_rock_world(sc, test::tiny_rock_specimen());
    World& world = rock.world;
    world.step();
    const double t_estimate = wave_transit_time(world, rock.h0, rock.area * rock.h0);
    ASSERT_TRUE(std::isfinite(t_estimate) && t_estimate > 0.0);
    world.set_local_damping(0.0);
    // The signal is the difference from the same world left alone (the relaxed specimen is not
    // exactly at rest: its residual vibration is not the wave).
    World still = world;
    world.walls()[rock.top].velocity = {0.0, -0.01};  // 1e-7 m per 1e-5 s: far below the overlaps
    const double t0 = world.time();
    double arrival = 0.0;
    while (world.time() - t0 < 20.0 * t_estimate) {
        world.step();
        still.step();
        const double bottom = std::abs(world.walls()[rock.bottom].force.y - still.walls()[rock.bottom].force.y);
        const double top = std::abs(world.walls()[rock.top].force.y - still.walls()[rock.top].force.y);
        // Half of the top's load change has reached the bottom (a wave doubles at a fixed wall, so this
        // is about a quarter of the front's height there: the middle of a dispersed front).
        if (top > 0.0 && bottom >= 0.5 * top) {
            arrival = world.time() - t0;
            break;
        }
    }
    std::printf("estimated transit %.3g s, measured arrival %.3g s (ratio %.3f)\n", t_estimate, arrival, arrival / t_estimate);
    ASSERT_GT(arrival, 0.0);
    // The affine modulus bounds the real one from above, so the wave cannot arrive much before the
    // estimate (0.9: the half-height pick of a front a few grain layers wide); a bonded packing is
    // close to affine, and the time of the old grain-scale estimate (H/d critical steps, 6x shorter
    // here) is far outside the upper bound.
    EXPECT_GE(arrival, 0.9 * t_estimate);
    EXPECT_LE(arrival, 1.4 * t_estimate);
}

}  // namespace
}  // namespace creepdem
