// Simulated vs measured creep curves: interpolation, time alignment by stage 1, per-stage errors.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "lab/curve_compare.hpp"
#include "lab_test_data.hpp"

namespace creepdem::lab {
namespace {

// A history.csv text whose strain is `factor` x the lab strain at the lab times, shifted by
// `offset` seconds, with the stage-0 row the creep protocol writes just before stage 1.
std::string history_text(const StagedCurve& lab, double factor, double offset, std::size_t keep_rows = 0) {
    std::string text = "step,time,physical_time,stage,axial_strain\n";
    const LabCurve& c = lab.curve;
    const std::size_t n = keep_rows ? keep_rows : c.size();
    std::size_t stage_index = 0;
    for (std::size_t r = 0; r < n; ++r) {
        int stage = 0;
        while (stage_index < lab.stages.size() && lab.stages[stage_index].last_row < r) ++stage_index;
        if (stage_index < lab.stages.size() && r >= lab.stages[stage_index].first_row) stage = lab.stages[stage_index].number;
        // Stage 1 is entered after the row at its start time, as in creep.cpp: the row at the stage-1
        // start carries stage 0; one more row at the same time then carries stage 1.
        if (r == lab.stages[0].first_row) {
            text += fmt::format("{},0,{:.17g},0,{:.17g}\n", r, c.time[r] + offset, 0.0);
        }
        text += fmt::format("{},0,{:.17g},{},{:.17g}\n", r, c.time[r] + offset, stage, factor * c.strain[r]);
    }
    return text;
}

TEST(CurveCompare, ThreePercentLargerSimulationGivesThreePercentEverywhere) {
    const StagedCurve lab = test::staged(test::three_stage_test(test::burgers_truth()));
    const SimCurve sim = parse_sim_history(history_text(lab, 1.03, 5000.0), "history.csv");
    EXPECT_DOUBLE_EQ(sim.stage1_start, lab.stages[0].start_time + 5000.0);
    const CompareResult res = compare_curves(sim, lab, Alignment::FirstStage);
    EXPECT_DOUBLE_EQ(res.time_shift, -5000.0);
    EXPECT_EQ(res.rows_outside, 0u);
    ASSERT_EQ(res.stages.size(), 3u);
    // Times coincide after the shift up to rounding of t + 5000 - 5000, so the interpolated strain
    // is 1.03 eps_lab to ~1e-12 (a rounding-size time offset times the strain rate).
    for (const auto& s : res.stages) {
        EXPECT_NEAR(s.stats.mean_relative, 0.03, 1e-10) << "stage " << s.stage;
        EXPECT_NEAR(s.stats.max_relative, 0.03, 1e-10);
    }
    EXPECT_NEAR(res.overall.mean_relative, 0.03, 1e-10);
}

TEST(CurveCompare, LabRowsDuringTheSimulationsLoadStepAreNotCompared) {
    // The simulation of the test above with an axial_stress column, and a load ramp over the first
    // `ramp` rows of each stage: stress and strain at half their held values there. Those rows are the
    // ramp, not the creep: skipped and counted; every other row still shows exactly the 3 %.
    const StagedCurve lab = test::staged(test::three_stage_test(test::burgers_truth()));
    const std::size_t ramp = 3;
    std::string text = "physical_time,stage,axial_stress,axial_strain\n";
    const LabCurve& c = lab.curve;
    text += fmt::format("{:.17g},0,0,0\n", c.time[lab.stages[0].first_row]);
    for (const LabStage& st : lab.stages)
        for (std::size_t r = st.first_row; r <= st.last_row; ++r) {
            const double f = r < st.first_row + ramp ? 0.5 : 1.0;
            text += fmt::format("{:.17g},{},{:.17g},{:.17g}\n", c.time[r], st.number, f * st.stress, f * 1.03 * c.strain[r]);
        }
    const SimCurve sim = parse_sim_history(text, "history.csv");
    ASSERT_EQ(sim.stage_loaded_time.size(), lab.stages.size());
    for (std::size_t k = 0; k < lab.stages.size(); ++k)
        EXPECT_EQ(sim.stage_loaded_time[k], c.time[lab.stages[k].first_row + ramp]) << k;
    const CompareResult res = compare_curves(sim, lab, Alignment::None);
    EXPECT_EQ(res.rows_in_load_steps, ramp * lab.stages.size());
    for (const auto& s : res.stages) EXPECT_NEAR(s.stats.max_relative, 0.03, 1e-12) << "stage " << s.stage;
    // Without the stress column the ramp rows are compared, and the first one shows 48.5 %.
    std::string no_stress;
    for (std::size_t a = 0, b; a < text.size(); a = b + 1) {
        b = text.find('\n', a);
        std::string line = text.substr(a, b - a);
        const std::size_t c1 = line.find(',', line.find(',') + 1), c2 = line.find(',', c1 + 1);
        no_stress += line.substr(0, c1) + line.substr(c2) + "\n";
    }
    const CompareResult all = compare_curves(parse_sim_history(no_stress, "h.csv"), lab, Alignment::None);
    EXPECT_EQ(all.rows_in_load_steps, 0u);
    EXPECT_NEAR(all.stages[0].stats.max_relative, 1.0 - 0.5 * 1.03, 1e-12);
}

TEST(CurveCompare, InterpolatesLinearlyBetweenSimulationSamples) {
    const std::vector<double> x = {0.0, 1.0, 3.0};
    const std::vector<double> y = {0.0, 2.0, 10.0};
    EXPECT_DOUBLE_EQ(interpolate(x, y, 0.5), 1.0);
    EXPECT_DOUBLE_EQ(interpolate(x, y, 2.0), 6.0);
    EXPECT_DOUBLE_EQ(interpolate(x, y, 3.0), 10.0);
    EXPECT_DOUBLE_EQ(interpolate(x, y, 0.0), 0.0);
}

TEST(CurveCompare, ASimulationThatEndedEarlyIsComparedOverItsSpan) {
    const StagedCurve lab = test::staged(test::three_stage_test(test::burgers_truth()));
    const std::size_t keep = lab.stages[1].first_row + 10;  // into stage 2
    const SimCurve sim = parse_sim_history(history_text(lab, 1.0, 0.0, keep), "history.csv");
    const CompareResult res = compare_curves(sim, lab, Alignment::None);
    ASSERT_EQ(res.stages.size(), 2u);
    EXPECT_EQ(res.stages[1].stats.count, 10u);
    EXPECT_EQ(res.rows_outside, lab.stages[1].rows() - 10 + lab.stages[2].rows());
    EXPECT_NEAR(res.overall.max_relative, 0.0, 1e-14);
}

TEST(CurveCompare, RejectsHistoriesItCannotUse) {
    EXPECT_THROW((void)parse_sim_history("time,axial_strain\n0,0\n1,1\n", "h.csv"), InputError);
    EXPECT_THROW((void)parse_sim_history("physical_time,axial_strain,stage\n0,0,0\n1,1,0\n", "h.csv"), InputError);
    EXPECT_THROW((void)parse_sim_history("physical_time,axial_strain\n1,0\n0,1\n", "h.csv"), InputError);
    const StagedCurve lab = test::staged(test::three_stage_test(test::burgers_truth()));
    // A simulation entirely before the lab test: nothing to compare.
    const SimCurve early = parse_sim_history("physical_time,axial_strain\n0,0\n1,1e-3\n", "h.csv");
    try {
        (void)compare_curves(early, lab, Alignment::None);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no stage row"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace creepdem::lab
