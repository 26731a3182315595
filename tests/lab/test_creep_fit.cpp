// Fitting the Burgers model and the BBM to synthetic multi-stage creep curves whose parameters are
// known: exact recovery without noise, recovery within the reported uncertainty with noise.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "lab/creep_fit.hpp"
#include "lab_test_data.hpp"

namespace creepdem::lab {
namespace {

Eigen::VectorXd truth_vector(const analytic::AnalyticModel& m) {
    if (const auto* b = std::get_if<analytic::BurgersParams>(&m)) {
        Eigen::VectorXd v(4);
        v << b->kelvin_modulus, b->kelvin_viscosity, b->maxwell_modulus, b->maxwell_viscosity;
        return v;
    }
    const auto& bbm = std::get<analytic::BbmParams>(m);
    Eigen::VectorXd v(5);
    v << bbm.burgers.kelvin_modulus, bbm.burgers.kelvin_viscosity, bbm.burgers.maxwell_modulus,
        bbm.burgers.maxwell_viscosity, bbm.bond_modulus;
    return v;
}

// Noise-free data: the least-squares optimum is the truth, so only the solver's stopping tolerance
// (xtol 1e-13 on ln p) and the 17-digit data separate them; 1e-6 relative is the bar.
void expect_exact_recovery(const analytic::AnalyticModel& model, ModelKind kind, int stage = 0) {
    const StagedCurve data = test::staged(test::three_stage_test(model));
    const FitResult fit = fit_creep_model(data, FitOptions{.model = kind, .stage = stage});
    const Eigen::VectorXd truth = truth_vector(model);
    ASSERT_EQ(fit.values.size(), truth.size());
    for (Eigen::Index i = 0; i < truth.size(); ++i) {
        EXPECT_NEAR(fit.values[i] / truth[i], 1.0, 1e-6) << fit.names[static_cast<std::size_t>(i)];
    }
    EXPECT_LT(fit.errors.mean_relative, 1e-8);
    EXPECT_TRUE(fit.identifiable);
    EXPECT_GE(fit.starts_at_best, 1u);
}

TEST(CreepFit, RecoversBurgersParametersFromNoiseFreeStages) {
    expect_exact_recovery(test::burgers_truth(), ModelKind::Burgers);
}

TEST(CreepFit, RecoversBbmParametersFromNoiseFreeStages) { expect_exact_recovery(test::bbm_truth(), ModelKind::Bbm); }

TEST(CreepFit, OneStageWithItsLoadHistoryRecoversTheParameters) {
    expect_exact_recovery(test::burgers_truth(), ModelKind::Burgers, 2);
    const StagedCurve data = test::staged(test::three_stage_test(test::burgers_truth()));
    const FitResult fit = fit_creep_model(data, FitOptions{.model = ModelKind::Burgers, .stage = 2});
    EXPECT_EQ(fit.rows.size(), data.stages[1].rows());
    EXPECT_FALSE(fit.stage_errors[0].fitted);
    EXPECT_TRUE(fit.stage_errors[1].fitted);
}

// With Gaussian noise of sd 2e-6: each parameter within ~3 standard errors of the truth. The bound
// is 3.5: with correct errors |z| > 3.5 has probability 5e-4 per parameter, and seed 7 happens to
// give |z| = 3.09 for E2 (test_lab_physics shows over 50 seeds that mean z^2 = 1.1, i.e. the errors
// are right, and that 3.09 is the largest of 200 z values). The seed is fixed, so this is
// deterministic. s estimates the noise sd (N - p = 141 degrees of freedom: the relative sd of s is
// 1/sqrt(2 * 141) = 6 %, so 20 % is > 3 sd).
void expect_noisy_recovery(const analytic::AnalyticModel& model, ModelKind kind) {
    constexpr double kNoise = 2e-6;
    const StagedCurve data = test::staged(test::three_stage_test(model, kNoise, 7));
    const FitResult fit = fit_creep_model(data, FitOptions{.model = kind});
    const Eigen::VectorXd truth = truth_vector(model);
    for (Eigen::Index i = 0; i < truth.size(); ++i) {
        const double z = (std::log(fit.values[i]) - std::log(truth[i])) / fit.log_standard_errors[i];
        EXPECT_LT(std::abs(z), 3.5) << fit.names[static_cast<std::size_t>(i)] << " fitted " << fit.values[i]
                                    << " truth " << truth[i] << " SE " << fit.standard_errors[i];
        // Delta method: SE(p) = p SE(ln p).
        EXPECT_DOUBLE_EQ(fit.standard_errors[i], fit.values[i] * fit.log_standard_errors[i]);
    }
    EXPECT_NEAR(fit.residual_sigma / kNoise, 1.0, 0.2);
}

TEST(CreepFit, BurgersWithNoiseLandsWithinThreeStandardErrors) {
    expect_noisy_recovery(test::burgers_truth(), ModelKind::Burgers);
}

TEST(CreepFit, BbmWithNoiseLandsWithinThreeStandardErrors) {
    expect_noisy_recovery(test::bbm_truth(), ModelKind::Bbm);
}

// Above max_solve_rows the solver works on an even subsample of each stage: noise-free, it still lands
// on the truth (1e-6), the errors are those of every row; with noise the standard errors are those of
// the subsample's estimate (each parameter within 3.5 of them, as above), and s estimates the noise
// from every row.
TEST(CreepFit, AnEvenSubsampleOfALargeFileRecoversTheParametersWithHonestErrors) {
    const StagedCurve exact = test::staged(test::three_stage_test(test::bbm_truth()));
    const FitResult fit = fit_creep_model(exact, FitOptions{.model = ModelKind::Bbm, .max_solve_rows = 30});
    std::size_t stage_rows = 0;
    for (const LabStage& st : exact.stages) stage_rows += st.rows();
    EXPECT_EQ(fit.rows.size(), stage_rows);  // every stage row is in the errors
    EXPECT_LE(fit.solved_rows, 33u);  // 10 of each stage's 48 rows, rounded
    EXPECT_GE(fit.solved_rows, 27u);
    const Eigen::VectorXd truth = truth_vector(test::bbm_truth());
    for (Eigen::Index i = 0; i < truth.size(); ++i) EXPECT_NEAR(fit.values[i] / truth[i], 1.0, 1e-6) << fit.names[static_cast<std::size_t>(i)];
    EXPECT_LT(fit.errors.mean_relative, 1e-8);

    constexpr double kNoise = 2e-6;
    SyntheticTest fine = test::three_stage_test(test::burgers_truth(), kNoise, 11);
    fine.interval = 60.0;  // 4,320 rows
    const StagedCurve noisy = test::staged(fine);
    const FitResult sub = fit_creep_model(noisy, FitOptions{.model = ModelKind::Burgers, .max_solve_rows = 300});
    ASSERT_LT(sub.solved_rows, 310u);
    const Eigen::VectorXd burgers = truth_vector(test::burgers_truth());
    for (Eigen::Index i = 0; i < burgers.size(); ++i) {
        const double z = (std::log(sub.values[i]) - std::log(burgers[i])) / sub.log_standard_errors[i];
        EXPECT_LT(std::abs(z), 3.5) << sub.names[static_cast<std::size_t>(i)];
    }
    EXPECT_NEAR(sub.residual_sigma / kNoise, 1.0, 0.05);  // 4,316 degrees of freedom: sd of s 1.1 %
}

TEST(CreepFit, ReportsErrorsPerStageAndOverall) {
    const StagedCurve data = test::staged(test::three_stage_test(test::burgers_truth(), 2e-6, 3));
    const FitResult fit = fit_creep_model(data, FitOptions{.model = ModelKind::Burgers});
    ASSERT_EQ(fit.stage_errors.size(), 3u);
    // Overall ARE is the row-weighted mean of the stage AREs (every stage row has eps_lab != 0).
    double weighted = 0.0;
    std::size_t rows = 0;
    for (const auto& e : fit.stage_errors) {
        weighted += e.stats.mean_relative * static_cast<double>(e.stats.relative_count);
        rows += e.stats.relative_count;
    }
    EXPECT_EQ(rows, fit.rows.size());
    EXPECT_NEAR(fit.errors.mean_relative, weighted / static_cast<double>(rows), 1e-15);
    // Noise 2e-6 on strains of 2.4e-3 to 1.3e-2: relative errors of order 1e-3 at most.
    EXPECT_LT(fit.errors.mean_relative, 1e-3);
    EXPECT_GT(fit.errors.mean_relative, 0.0);
}

TEST(CreepFit, RejectsUnknownStagesAndTooFewRows) {
    const StagedCurve data = test::staged(test::three_stage_test(test::burgers_truth()));
    try {
        (void)fit_creep_model(data, FitOptions{.model = ModelKind::Burgers, .stage = 4});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("stages 1 to 3"), std::string::npos) << e.what();
    }
    LabCurve c;
    c.source = "short.csv";
    for (int i = 0; i < 5; ++i) {
        c.time.push_back(i);
        c.stress.push_back(i == 0 ? 0.0 : 1e6);
        c.strain.push_back(i * 1e-3);
        c.line_numbers.push_back(static_cast<std::size_t>(i) + 2);
    }
    EXPECT_THROW((void)fit_creep_model(detect_stages(c), FitOptions{.model = ModelKind::Bbm}), InputError);
}

}  // namespace
}  // namespace creepdem::lab
