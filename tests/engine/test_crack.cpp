// Crack records: the crack-line angle convention and the cracks.csv text.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/crack.hpp"

namespace creepdem {
namespace {

TEST(Crack, AngleIsTheContactPlaneFromHorizontalIn0To180) {
    // The crack lies perpendicular to the contact normal. Exact for the axis cases; 1e-12 deg
    // (atan2 and the degree conversion are correct to a few ulp) otherwise.
    EXPECT_DOUBLE_EQ(crack_angle_deg(1, 0), 90.0);   // grains side by side -> vertical crack
    EXPECT_DOUBLE_EQ(crack_angle_deg(-1, 0), 90.0);  // the normal's sense does not matter
    EXPECT_DOUBLE_EQ(crack_angle_deg(0, 1), 0.0);    // grains stacked -> horizontal crack
    EXPECT_DOUBLE_EQ(crack_angle_deg(0, -1), 0.0);
    const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    EXPECT_NEAR(crack_angle_deg(c, s), 120.0, 1e-12);    // normal at 30 deg
    EXPECT_NEAR(crack_angle_deg(-c, -s), 120.0, 1e-12);  // same line
    EXPECT_NEAR(crack_angle_deg(c, -s), 60.0, 1e-12);    // normal at -30 deg
    for (int k = 0; k < 720; ++k) {
        const double a = crack_angle_deg(std::cos(k * 0.01), std::sin(k * 0.01));
        EXPECT_GE(a, 0.0);
        EXPECT_LT(a, 180.0);
    }
}

TEST(Crack, CsvHasAHeaderAndOneRoundTrippingRowPerCrack) {
    std::vector<Crack> cracks(2);
    cracks[0] = {.step = 12, .time = 1.2e-6, .x = 0.001, .y = -2.5e-4, .angle_deg = 120.0,
                 .type = CrackType::Tension, .id1 = 3, .id2 = 7, .stress = 3.0000001e7, .strength = 3e7,
                 .normal_stress = -1.5e6, .length = 8e-4, .model = "parallel_bond"};
    cracks[1] = cracks[0];
    cracks[1].type = CrackType::Shear;
    cracks[1].x = 0.1 + 0.2;  // 0.30000000000000004: needs 17 digits to round-trip
    const std::string csv = cracks_csv(cracks);
    EXPECT_EQ(csv,
              "step,time,x,y,angle_deg,type,id1,id2,stress,strength,normal_stress,length,model\n"
              "12,1.2e-06,0.001,-0.00025,120,tension,3,7,30000001,30000000,-1500000,0.0008,parallel_bond\n"
              "12,1.2e-06,0.30000000000000004,-0.00025,120,shear,3,7,30000001,30000000,-1500000,0.0008,parallel_bond\n");
    EXPECT_EQ(cracks_csv({}), "step,time,x,y,angle_deg,type,id1,id2,stress,strength,normal_stress,length,model\n");
}

TEST(Crack, CountsSplitEachCriterionByTheSignOfTheNormalStress) {
    CrackCounts c;
    c.add(CrackType::Tension, 31e6);  // pulled apart
    c.add(CrackType::Tension, -2e6);  // bent while pressed: tension at the periphery only
    c.add(CrackType::Shear, 19e6);    // beyond the Mohr-Coulomb apex
    c.add(CrackType::Shear, -5e6);
    c.add(CrackType::Shear, 0.0);     // zero counts as compression
    EXPECT_EQ(c.tension, 2u);
    EXPECT_EQ(c.shear, 3u);
    EXPECT_EQ(c.total(), 5u);
    EXPECT_EQ(c.tension_under_tension, 1u);
    EXPECT_EQ(c.shear_under_tension, 1u);
    EXPECT_EQ(c.under_tension(), 2u);
    EXPECT_EQ(c.under_compression(), 3u);
}

}  // namespace
}  // namespace creepdem
