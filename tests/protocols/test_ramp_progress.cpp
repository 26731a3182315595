// The progress of a strain ramp towards its stop (stages/strain_ramp.hpp, ramp_progress): before the
// peak is behind it a ramp that stops after its peak cannot know its end (the fraction of max_strain,
// end unknown); past it, the post-peak drop extrapolated linearly in strain gives the end; a ramp
// without a post-peak stop ends at max_strain. Closed forms of straight lines: exact to rounding.
#include <gtest/gtest.h>

#include "protocols/stages/strain_ramp.hpp"

namespace creepdem {
namespace {

TEST(RampProgress, UnknownBeforeThePeakThenTheLinearExtrapolationOfTheDrop) {
    StrainRamp stage;
    stage.max_strain = 0.05;
    stage.stop_fraction = 0.7;
    StrainRampResult r;
    r.peak_stress = 20e6;
    r.strain_at_peak = 0.01;
    // At the peak (and just past it, a drop under 5 %): the fraction of max_strain, end unknown.
    RampProgress p = ramp_progress(stage, r, 0.01, 20e6);
    EXPECT_FALSE(p.end_known);
    EXPECT_DOUBLE_EQ(p.fraction, 0.01 / 0.05);
    EXPECT_FALSE(ramp_progress(stage, r, 0.0101, 19.9e6).end_known);
    // Half-way down to 0.7 x peak (20 -> 17 MPa: a drop of 3 of the 6 MPa) at strain 0.011:
    // the stop is expected at 0.01 + 0.001 / 0.5 = 0.012.
    p = ramp_progress(stage, r, 0.011, 17e6);
    EXPECT_TRUE(p.end_known);
    EXPECT_NEAR(p.fraction, 0.011 / 0.012, 1e-12);
    // At the stop stress: done; an extrapolated end beyond max_strain is max_strain.
    EXPECT_DOUBLE_EQ(ramp_progress(stage, r, 0.012, 14e6).fraction, 1.0);
    p = ramp_progress(stage, r, 0.04, 19e6);  // a slow drop: 0.01 + 0.03 / (1/6) = 0.19 > 0.05
    EXPECT_TRUE(p.end_known);
    EXPECT_DOUBLE_EQ(p.fraction, 0.04 / 0.05);
    // No post-peak stop: max_strain is the end, known from the start.
    stage.stop_fraction = 0.0;
    p = ramp_progress(stage, r, 0.01, 20e6);
    EXPECT_TRUE(p.end_known);
    EXPECT_DOUBLE_EQ(p.fraction, 0.2);
}

}  // namespace
}  // namespace creepdem
