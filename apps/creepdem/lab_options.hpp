#pragma once
// Flags shared by `creepdem fit` and `creepdem compare` for reading a laboratory CSV
// (src/lab/lab_curve.hpp, load_stages.hpp).

#include <memory>

#include <CLI/CLI.hpp>

#include "lab/lab_curve.hpp"
#include "lab/load_stages.hpp"
#include "number_checks.hpp"

namespace creepdem::cli {

struct LabReadOptions {
    lab::LabUnits units;
    lab::StageDetection stages;
};

inline void add_lab_read_options(CLI::App* cmd, LabReadOptions& o) {
    cmd->add_option("--time-unit", o.units.time,
                    "unit of a bare 'time' column: s, min, h or d (a header like time_h states it instead)");
    cmd->add_option("--stress-unit", o.units.stress,
                    "unit of a bare 'stress' column: Pa, kPa, MPa or GPa (or name it stress_MPa ...)");
    cmd->add_option("--strain-unit", o.units.strain,
                    "unit of a bare 'strain' column: fraction, percent, permille or microstrain (or name it "
                    "strain_percent ...)");
    cmd->add_option("--stage-tolerance", o.stages.relative_tolerance,
                    "a new stage starts where the stress leaves the running mean of the current one by more than this "
                    "fraction of the largest |stress| in the file (default 0.05)");
    cmd->add_option("--stage-min-rows", o.stages.min_rows,
                    "runs of fewer rows at one stress level are load ramps, not stages (default 3)")
        ->check(whole_number(1));
}

inline lab::StagedCurve read_staged_lab_curve(const std::string& path, const LabReadOptions& o) {
    return lab::detect_stages(lab::read_lab_curve(path, o.units), o.stages);
}

}  // namespace creepdem::cli
