// Reading cracks.csv back (analysis/crack_log_csv.hpp): what cracks_csv writes reads back to the same
// doubles, a log from before normal_stress was a column still reads, and a broken file is named.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../scratch_dir.hpp"
#include "analysis/crack_log_csv.hpp"
#include "core/error.hpp"

namespace creepdem {
namespace {

TEST(CrackLogCsv, WhatTheWorldWritesReadsBackExactly) {
    test::ScratchDir dir("crack-log");
    std::vector<Crack> cracks(2);
    cracks[0] = {.step = 12, .time = 1.2e-6, .x = 0.1 + 0.2, .y = -2.5e-4, .angle_deg = 120.0,
                 .type = CrackType::Tension, .id1 = 3, .id2 = 7, .stress = 3.0000001e7, .strength = 3e7,
                 .normal_stress = -1.0 / 3.0 * 1e6, .length = 8e-4, .model = "parallel_bond"};
    cracks[1] = cracks[0];
    cracks[1].type = CrackType::Shear;
    cracks[1].normal_stress = 19.05e6;
    std::ofstream(dir.path() / "cracks.csv") << cracks_csv(cracks);
    std::vector<Crack> back = analysis::read_cracks_csv(dir.path() / "cracks.csv");
    ASSERT_EQ(back.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        back[k].model = cracks[k].model;  // the reader does not keep the name
        EXPECT_EQ(back[k], cracks[k]);
    }
}

TEST(CrackLogCsv, ALogWithoutTheNormalStressColumnReadsWithNaN) {
    test::ScratchDir dir("crack-log");
    std::ofstream(dir.path() / "cracks.csv") << "step,time,x,y,angle_deg,type,id1,id2,stress,strength,length,model\n"
                                                "12,1.2e-06,0.001,-0.00025,120,shear,3,7,30000001,30000000,0.0008,parallel_bond\n";
    const std::vector<Crack> back = analysis::read_cracks_csv(dir.path() / "cracks.csv");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].type, CrackType::Shear);
    EXPECT_EQ(back[0].length, 8e-4);
    EXPECT_TRUE(std::isnan(back[0].normal_stress));
    // A row with the new column count under the old header is named by its line.
    std::ofstream(dir.path() / "cracks.csv", std::ios::app)
        << "13,1.2e-06,0.001,-0.00025,120,shear,3,7,30000001,30000000,-5,0.0008,parallel_bond\n";
    try {
        analysis::read_cracks_csv(dir.path() / "cracks.csv");
        ADD_FAILURE() << "accepted a row of 13 fields under a 12-column header";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cracks.csv:3: expected 12 fields, got 13"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace creepdem
