// The load change's predictor (protocols/implicit_creep.hpp, drop_escaped_grains): it copies the last
// elastic load change's move, so a grain that left the specimen in that load change (flung off a free
// side) would be flung again, and a bonded pair that spun apart would come back as a bond stretched by
// centimetres. Such grains start where they are; the specimen's own moves, up to the platen's and with
// any spread below 10 times it, are kept bit for bit.
#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "protocols/implicit_creep.hpp"

namespace creepdem {
namespace {

TEST(LoadPredictor, GrainsThatLeftTheSpecimenStartWhereTheyAre) {
    FireStart move;
    const std::size_t n = 1000;
    move.platen_dy = -5.7e-4;  // the paper's specimen at its second load
    for (std::size_t i = 0; i < n; ++i) {
        const double height = static_cast<double>(i) / static_cast<double>(n);  // a uniform strain: 0 at the base
        move.dx.push_back(4e-5 * (height - 0.5));  // the Poisson bulge
        move.dy.push_back(move.platen_dy * height);
        move.dtheta.push_back(1e-4);
    }
    const FireStart specimen = move;
    move.dx[17] = 0.176;  // flung off in the load it copies (measured: 0.19 m and 124 rad)
    move.dy[17] = 0.069;
    move.dtheta[17] = 123.8;
    move.dx[400] = 4.9e-3;  // 8.6 times the platen's move: still in the specimen's range
    EXPECT_EQ(drop_escaped_grains(move), 1u);
    EXPECT_EQ(move.dx[17], 0.0);
    EXPECT_EQ(move.dy[17], 0.0);
    EXPECT_EQ(move.dtheta[17], 0.0);
    EXPECT_EQ(move.dx[400], 4.9e-3);
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 17 || i == 400) continue;
        EXPECT_EQ(move.dx[i], specimen.dx[i]);
        EXPECT_EQ(move.dy[i], specimen.dy[i]);
    }
    EXPECT_EQ(move.platen_dy, specimen.platen_dy);
    FireStart still;  // a load that moved nothing predicts nothing and drops nothing
    still.dx.assign(10, 0.0);
    still.dy.assign(10, 0.0);
    still.dtheta.assign(10, 0.0);
    EXPECT_EQ(drop_escaped_grains(still), 0u);
}

}  // namespace
}  // namespace creepdem
