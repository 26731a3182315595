// The creep displacement field (analysis/creep_displacement.hpp): the uniform-strain fit recovers an
// affine field exactly (to rounding, 1e-12 of its size), its non-affine part is what least squares
// leaves (orthogonal to 1, x and y, and the fit of the fluctuation alone), grains on one line are
// refused, and the CSV round-trips every bit and names the file and line of a bad row.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "analysis/creep_displacement.hpp"
#include "core/error.hpp"
#include "scratch_dir.hpp"

namespace creepdem::analysis {
namespace {

DisplacementField grid_field() {
    DisplacementField f;
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 11; ++j) {
            f.x.push_back(1e-3 * i + 3e-4 * std::sin(1.3 * j));
            f.y.push_back(1e-3 * j + 2e-4 * std::cos(0.7 * i));
            f.radius.push_back(4e-4);
        }
    f.ux.assign(f.x.size(), 0.0);
    f.uy.assign(f.x.size(), 0.0);
    return f;
}

TEST(CreepDisplacement, TheUniformStrainFitRecoversAnAffineFieldAndLeavesWhatLeastSquaresLeaves) {
    DisplacementField f = grid_field();
    const double bx = 2e-6, by = -5e-6, gxx = 3e-4, gxy = -1e-4, gyx = 2e-5, gyy = -9e-4;
    for (std::size_t i = 0; i < f.x.size(); ++i) {
        f.ux[i] = bx + gxx * f.x[i] + gxy * f.y[i];
        f.uy[i] = by + gyx * f.x[i] + gyy * f.y[i];
    }
    const AffineFit a = fit_affine(f);
    EXPECT_NEAR(a.gxx, gxx, 1e-12 * 1e-3);
    EXPECT_NEAR(a.gxy, gxy, 1e-12 * 1e-3);
    EXPECT_NEAR(a.gyx, gyx, 1e-12 * 1e-3);
    EXPECT_NEAR(a.gyy, gyy, 1e-12 * 1e-3);
    EXPECT_NEAR(a.bx, bx, 1e-12 * 1e-5);
    EXPECT_NEAR(a.by, by, 1e-12 * 1e-5);
    for (std::size_t i = 0; i < f.x.size(); ++i) {
        EXPECT_NEAR(a.nonaffine.ux[i], 0.0, 1e-12 * 1e-5);
        EXPECT_NEAR(a.nonaffine.uy[i], 0.0, 1e-12 * 1e-5);
    }
    // Add a fluctuation: the residual is orthogonal to 1, x, y (the normal equations), and the fit is
    // the affine field plus the fit of the fluctuation alone (least squares is linear).
    DisplacementField wobble = grid_field();
    for (std::size_t i = 0; i < f.x.size(); ++i) {
        wobble.ux[i] = 1e-6 * std::sin(17.0 * static_cast<double>(i));
        wobble.uy[i] = 1e-6 * std::cos(29.0 * static_cast<double>(i));
        f.ux[i] += wobble.ux[i];
        f.uy[i] += wobble.uy[i];
    }
    const AffineFit b = fit_affine(f), w = fit_affine(wobble);
    double s[3][2] = {};
    for (std::size_t i = 0; i < f.x.size(); ++i) {
        const double basis[3] = {1.0, f.x[i] / 1e-3, f.y[i] / 1e-3};
        for (int k = 0; k < 3; ++k) {
            s[k][0] += basis[k] * b.nonaffine.ux[i];
            s[k][1] += basis[k] * b.nonaffine.uy[i];
        }
        EXPECT_NEAR(b.nonaffine.ux[i], w.nonaffine.ux[i], 1e-12 * 1e-6);
        EXPECT_NEAR(b.nonaffine.uy[i], w.nonaffine.uy[i], 1e-12 * 1e-6);
    }
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(s[k][0], 0.0, 1e-12 * 1e-6 * 77 * 10) << k;
        EXPECT_NEAR(s[k][1], 0.0, 1e-12 * 1e-6 * 77 * 10) << k;
    }
    EXPECT_NEAR(b.gyy, gyy + w.gyy, 1e-12 * 1e-3);
    EXPECT_GT(std::abs(w.gyy), 0.0);  // the fluctuation is not orthogonal to x and y by itself
}

TEST(CreepDisplacement, GrainsOnOneLineHaveNoUniformStrain) {
    DisplacementField f{{0.0, 1e-3, 2e-3, 3e-3}, {0.0, 0.0, 0.0, 0.0}, {1e-4, 1e-4, 1e-4, 1e-4}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    EXPECT_THROW(fit_affine(f), InputError);
    f.x.resize(2), f.y.resize(2), f.radius.resize(2), f.ux.resize(2), f.uy.resize(2);
    EXPECT_THROW(fit_affine(f), InputError);
}

TEST(CreepDisplacement, TheCsvRoundTripsEveryBitAndNamesABadRow) {
    DisplacementField f = grid_field();
    for (std::size_t i = 0; i < f.x.size(); ++i) f.ux[i] = std::nextafter(1e-7 / 3.0 * static_cast<double>(i), 1.0);
    const test::ScratchDir dir("analysis");
    const auto path = dir / "field.csv";
    std::ofstream(path) << displacement_csv(f);
    const DisplacementField g = read_displacement_csv(path);
    EXPECT_EQ(g.x, f.x);
    EXPECT_EQ(g.y, f.y);
    EXPECT_EQ(g.radius, f.radius);
    EXPECT_EQ(g.ux, f.ux);
    EXPECT_EQ(g.uy, f.uy);
    std::ofstream(dir / "bad.csv") << "x,y,radius,ux,uy\n0,0,1e-4,0,0\n0,1,-1e-4,0,0\n";
    try {
        (void)read_displacement_csv(dir / "bad.csv");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
    }
    std::ofstream(dir / "short.csv") << "x,y,radius,ux\n0,0,1e-4,0\n";
    try {
        (void)read_displacement_csv(dir / "short.csv");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("uy"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace creepdem::analysis
