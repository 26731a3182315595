#include "protocols/stages/lab_test.hpp"

#include <algorithm>
#include <cmath>

namespace creepdem {

const std::vector<std::string>& LabTest::gauge_names() {
    static const std::vector<std::string> names = {"physical_time", "stage", "target_stress", "axial_strain",
                                                   "axial_stress", "lateral_strain", "stress_error", "platen_imbalance",
                                                   "cracks_tension", "cracks_shear", "cracks"};
    return names;
}

LabTest::LabTest(RockWorld& rock, const Scenario& scenario, RecorderOptions options, std::vector<std::string> columns,
                 Settings settings)
    : rock_(rock), options_(options), recorder_(scenario, rock.world, std::move(options), columns), settings_(settings) {
    const auto& gauges = gauge_names();
    for (const std::string& name : columns) {
        const auto g = std::find(gauges.begin(), gauges.end(), name);
        if (g != gauges.end()) {
            sources_.push_back({static_cast<Column>(g - gauges.begin())});
        } else {
            sources_.push_back({Column::Value, value_names_.size()});
            value_names_.push_back(name);
            values_.push_back(0.0);
        }
    }
}

RockGauges LabTest::sample() {
    const RockGauges g = read_gauges(rock_);
    const auto cracks = rock_.world.crack_counts();
    const double t = physical_time();
    row_.clear();
    for (const ColumnSource& s : sources_) {
        double v = 0.0;
        switch (s.column) {
            case Column::PhysicalTime: v = t; break;
            case Column::Stage: v = static_cast<double>(stage_); break;
            case Column::TargetStress: v = target_; break;
            case Column::AxialStrain: v = g.axial_strain; break;
            case Column::AxialStress: v = g.axial_stress; break;
            case Column::LateralStrain: v = g.lateral_strain; break;
            case Column::StressError: v = target_ > 0.0 ? (g.top_force / rock_.area - target_) / target_ : 0.0; break;
            case Column::PlatenImbalance: {
                const double mean = 0.5 * (g.top_force + g.bottom_force);
                v = mean > 0.0 ? std::abs(g.top_force - g.bottom_force) / mean : 0.0;
                break;
            }
            case Column::CracksTension: v = static_cast<double>(cracks.tension); break;
            case Column::CracksShear: v = static_cast<double>(cracks.shear); break;
            case Column::Cracks: v = static_cast<double>(cracks.total()); break;
            case Column::Value: v = values_[s.value]; break;
        }
        row_.push_back(v);
    }
    recorder_.sample(rock_.world, row_);
    last_ = {rock_.world.step_count(), t, g, cracks.total()};
    if (interrupt_check_) interrupt_check_();
    return g;
}

void LabTest::sample_if_new() {
    if (history().num_rows() == 0 || last_.step != rock_.world.step_count()) sample();
}

void LabTest::progress(double stage_fraction, const std::string& text) {
    recorder_.progress(std::clamp(progress_first_ + progress_width_ * stage_fraction, 0.0, 1.0), text);
}

void LabTest::set_value(std::string_view name, double value) {
    for (std::size_t k = 0; k < value_names_.size(); ++k)
        if (value_names_[k] == name) values_[k] = value;
}

void LabTest::begin_load_stage(double target_stress) {
    ++stage_;
    target_ = target_stress;
}

double LabTest::physical_time() const { return clock_held_ ? held_time_ : settings_.time_scale * rock_.world.time(); }

void LabTest::hold_clock(double physical_time) {
    clock_held_ = true;
    held_time_ = physical_time;
}

std::size_t LabTest::last_row() const { return history().num_rows() ? history().num_rows() - 1 : 0; }

}  // namespace creepdem
