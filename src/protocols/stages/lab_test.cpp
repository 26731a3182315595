#include "protocols/stages/lab_test.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/seconds_clock.hpp"

namespace creepdem {

const std::vector<std::string>& LabTest::gauge_names() {
    static const std::vector<std::string> names = {"physical_time", "stage", "target_stress", "axial_strain",
                                                   "axial_stress", "lateral_strain", "stress_error", "platen_imbalance",
                                                   "cracks_tension", "cracks_shear", "cracks", "lateral_stress"};
    return names;
}

LabTest::LabTest(RockWorld& rock, const Scenario& scenario, RecorderOptions options, std::vector<std::string> columns,
                 Settings settings)
    : rock_(rock), name_(scenario.name), options_(options), recorder_(scenario, rock.world, std::move(options), columns), settings_(settings) {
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
    last_checkpoint_s_ = steady_seconds();
    if (options_.resume) {
        // The stages' journal and the index of the one that was running; the rest is restored by it.
        std::string state;
        std::uint64_t running = 0;
        reading_checkpoint([&] {
            std::istringstream in(*options_.resume, std::ios::binary);
            InArchive a(in);
            a(journal_, running, state);
        });
        resume_stage_ = running;
        resume_ = std::make_shared<const std::string>(std::move(state));
    }
}

// ---- checkpoints ---------------------------------------------------------------------------------

template <class Archive>
void LabTest::fields(Archive& a) {
    RockWorld& r = rock_;
    raw_all(a, r.bottom, r.top, r.bonds, r.creep_contacts, r.group2_grains, r.flaw_removed_grains, r.flaw_joint_contacts);
    raw_vector(a, r.left);
    raw_vector(a, r.right);
    raw_all(a, r.left_wall, r.right_wall, r.h0, r.w0, r.area);
    raw_vector(a, values_);
    raw_all(a, last_, stage_, target_, clock_held_, held_time_, progress_first_, progress_width_, frame_spacing_,
            next_frame_at_, confinement_);
    raw_vector(a, progress_frames_);
}

void LabTest::keep(std::function<void(OutArchive&)> save, std::function<void(InArchive&)> load) {
    kept_.push_back({std::move(save), std::move(load)});
}

bool LabTest::checkpoint_due() {
    const double every = options_.checkpoint->every_seconds;
    // One clock read (~20 ns) per boundary: a step of the smallest specimen costs 1000x more, and a
    // creep step in physical time, which may be the only boundary in minutes, is never skipped.
    return every > 0.0 && steady_seconds() - last_checkpoint_s_ >= every;
}

void LabTest::write_checkpoint(const std::string& stage_state) {
    std::ostringstream out(std::ios::binary);
    {
        OutArchive a(out);
        rock_.world.save_state(a);
        fields(a);
        recorder_.save_state(a);
        std::uint64_t kept = kept_.size();
        a(kept);
        for (const Kept& k : kept_) k.save(a);
        a(stage_state);
    }
    std::ostringstream test(std::ios::binary);
    {
        OutArchive a(test);
        std::uint64_t running = journal_.size();
        a(journal_, running, std::move(out).str());
    }
    std::ostringstream file(std::ios::binary);
    {
        OutArchive a(file);
        a(options_.checkpoint->run_header, std::move(test).str());
    }
    write_checkpoint_file(options_.checkpoint->file, {options_.checkpoint->layout, options_.checkpoint->scenario_hash},
                          std::move(file).str());
    last_checkpoint_s_ = steady_seconds();
}

std::string LabTest::restore(const std::string& state) {
    return reading_checkpoint([&] {
        std::istringstream in(state, std::ios::binary);
        InArchive a(in);
        rock_.world.load_state(a);
        fields(a);
        recorder_.load_state(a);
        std::uint64_t kept = 0;
        a(kept);
        if (kept != kept_.size())
            throw InputError(fmt::format("checkpoint: it keeps {} objects of the test, this test {}", kept, kept_.size()));
        for (const Kept& k : kept_) k.load(a);
        std::string stage_state;
        a(stage_state);
        return stage_state;
    });
}

void LabTest::unreadable_checkpoint(const std::exception& e) const {
    const std::string file = options_.checkpoint ? options_.checkpoint->file.string() : std::string("checkpoint");
    throw InputError(fmt::format("{}: corrupt, or written by another version of creepdem: its state does not read back "
                                 "({}); rerun the test",
                                 file, e.what()));
}

void LabTest::stop_here() {
    const std::uint64_t step = rock_.world.step_count();
    const std::string dir = options_.dir.string();
    recorder_.snapshot(rock_.world);
    recorder_.finish(rock_.world, "interrupted",
                     {{"checkpoint", options_.checkpoint->file.filename().string()},
                      {"resume", fmt::format("creepdem resume {}", dir)}},
                     fmt::format("stopped by a signal at step {}; the state is saved: continue with  creepdem resume {}",
                                 step, dir));
    throw Interrupted{step, {}};
}

RockGauges LabTest::sample() {
    if (replaying()) return last_.gauges;  // the checkpoint's stage restores the history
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
            case Column::LateralStress: v = lateral_stress(); break;
            case Column::Value: v = values_[s.value]; break;
        }
        row_.push_back(v);
    }
    recorder_.sample(rock_.world, row_);
    last_ = {rock_.world.step_count(), t, g, cracks.total()};
    if (sample_observer_) sample_observer_();
    if (interrupt_check_) interrupt_check_();
    return g;
}

namespace {

// The side walls' normal stresses on the grains [Pa] (compression > 0): the left wall is pushed
// towards -x, the right one towards +x; the loaded side is the platen gap x the thickness.
struct SideStresses {
    double left, right, area;
};
SideStresses side_stresses(const RockWorld& rock) {
    const auto walls = rock.world.walls();
    const double gap = walls[rock.top].p0.y - walls[rock.bottom].p0.y;
    const double area = gap * rock.world.settings().thickness;
    return {-walls[*rock.left_wall].force.x / area, walls[*rock.right_wall].force.x / area, area};
}

}  // namespace

void LabTest::set_confinement(const Confinement& c) {
    if (!rock_.left_wall || !rock_.right_wall)
        throw InputError("LabTest: a confining stress needs the specimen's side walls (add_confining_walls)");
    if (!(c.stress > 0.0)) throw InputError("confining_stress: expected a positive stress [Pa]");
    confinement_ = c;
}

void LabTest::release_confinement() {
    confinement_.reset();
    if (rock_.left_wall) rock_.world.walls()[*rock_.left_wall].velocity = {0.0, 0.0};
    if (rock_.right_wall) rock_.world.walls()[*rock_.right_wall].velocity = {0.0, 0.0};
}

double LabTest::lateral_stress() const {
    if (!rock_.left_wall) return 0.0;
    const SideStresses s = side_stresses(rock_);
    return 0.5 * (s.left + s.right);
}

void LabTest::step() {
    World& w = rock_.world;
    if (confinement_) {
        // The servo law of the platens (engine/servo.hpp) on each side wall; closing = towards the grains.
        const double dt = w.timestep();
        const SideStresses s = side_stresses(rock_);
        const std::uint32_t left = *rock_.left_wall, right = *rock_.right_wall;
        const double vl = servo_velocity(confinement_->stress, s.left, s.area,
                                         w.wall_stiffness(left, World::WallContacts::loaded), dt, confinement_->servo);
        const double vr = servo_velocity(confinement_->stress, s.right, s.area,
                                         w.wall_stiffness(right, World::WallContacts::loaded), dt, confinement_->servo);
        w.walls()[left].velocity = {vl, 0.0};
        w.walls()[right].velocity = {-vr, 0.0};
    }
    w.step();
}

void LabTest::servo_top_platen(double stress, const ServoSettings& servo) {
    World& w = rock_.world;
    const double dt = w.timestep();
    Wall& top = w.walls()[rock_.top];
    const double v = servo_velocity(stress, top.force.y / rock_.area, rock_.area,
                                    w.wall_stiffness(rock_.top, World::WallContacts::loaded), dt, servo);
    top.velocity = {0.0, -v};  // closing = moving down
}

void LabTest::sample_if_new() {
    if (replaying()) return;
    if (history().num_rows() == 0 || last_.step != rock_.world.step_count()) sample();
}

void LabTest::progress(double stage_fraction, const std::string& text, bool eta_known) {
    if (replaying()) return;
    const double fraction = std::clamp(progress_first_ + progress_width_ * stage_fraction, 0.0, 1.0);
    recorder_.progress(fraction, text, eta_known, rock_.world.step_count());
    write_progress_frame(fraction);
}

// The frames between the first and the last, evenly spaced in the progress over whatever part of it
// the test goes through: a loading test's progress before its peak is the strain over max_strain and
// jumps when its end becomes known, so a spacing fixed in advance would leave it 3 frames. They start
// dense (1/8 of the final spacing of a test that reaches the end), and when there are twice the
// wanted number every other one is dropped and the spacing doubles: the test ends with between
// frames - 2 and 2 (frames - 2) of them, whatever its length (the thinning of a time series of
// unknown length).
void LabTest::write_progress_frame(double fraction) {
    if (settings_.frames <= 2) return;
    const std::size_t wanted = settings_.frames - 2;
    if (frame_spacing_ == 0.0) {
        frame_spacing_ = 1.0 / (8.0 * static_cast<double>(settings_.frames - 1));
        next_frame_at_ = frame_spacing_;
    }
    if (!(fraction >= next_frame_at_) || fraction >= 1.0) return;  // the last state is the protocol's frame
    const std::size_t before = recorder_.snapshots_written();
    snapshot();
    if (recorder_.snapshots_written() == before) return;  // vtk = false
    progress_frames_.push_back(before);
    if (progress_frames_.size() >= 2 * wanted) {
        std::vector<std::size_t> drop;
        std::vector<std::uint64_t> keep;
        for (std::size_t k = 0; k < progress_frames_.size(); ++k) {  // keep those at 2, 4, 6 ... spacings
            if (k % 2 == 0) drop.push_back(progress_frames_[k]);
            else keep.push_back(progress_frames_[k]);
        }
        recorder_.drop_snapshots(drop);
        progress_frames_ = std::move(keep);
        frame_spacing_ *= 2.0;
    }
    next_frame_at_ = (std::floor(fraction / frame_spacing_) + 1.0) * frame_spacing_;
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
