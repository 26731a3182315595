#include "record/run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include <fmt/format.h>

#include "core/archive.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "engine/crack.hpp"
#include "record/build_commit.hpp"
#include "io/json_summary.hpp"
#include "io/seconds_clock.hpp"
#include "record/world_snapshot.hpp"

namespace creepdem {

namespace {
/// When the run finished, as UTC in ISO 8601 ("2026-12-25T01:07:33Z"): a kept result says when it was made.
std::string utc_now_iso8601() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}
}  // namespace

RunRecorder::RunRecorder(const Scenario& scenario, const World& world, RecorderOptions options,
                         std::vector<std::string> protocol_columns)
    : scenario_(scenario),
      options_(std::move(options)),
      history_(joined(world_history_columns(world), protocol_columns)),
      flusher_(options_.flush_seconds),
      start_s_(steady_seconds()) {
    prepare_output_directory(options_.dir);
    if (options_.vtk) prepare_output_directory(options_.dir / "vtk");
    if (options_.progress) {
        ProgressOptions po;
        po.show_rate = false;  // the work is a fraction of the test: a rate of it per second says nothing
        po.count_unit = "steps";  // the World's steps (in physical time: the solver's cycles)
        progress_ = std::make_unique<ProgressReporter>(scenario.name, 1.0, stderr, po);
    }
}

double RunRecorder::elapsed_seconds() const { return steady_seconds() - start_s_; }

void RunRecorder::sample(const World& world, const std::vector<double>& protocol_values) {
    row_.clear();
    append_world_history(world, row_);
    row_.insert(row_.end(), protocol_values.begin(), protocol_values.end());
    // Run-time guard: an energy, force or gauge that overflowed ends the run here, with the reason,
    // not as "completed" with inf in the history.
    // (The unbalanced-force ratio is +inf by definition while gravity pushes grains that touch nothing.)
    for (std::size_t c = 0; c < row_.size() && !overflowed_; ++c) {
        const bool may_be_infinite = history_.column_names()[c] == "unbalanced_ratio" && std::isinf(row_[c]);
        if (!std::isfinite(row_[c]) && !may_be_infinite) {
            overflowed_ = true;  // once: the failure report samples the state again
            history_.add_row(row_);
            throw SimulationError(fmt::format(
                "{} is {} at step {} (t = {:g} s): the run overflowed. Look for a value far out of scale in the scenario "
                "(gravity, a velocity, a modulus, a density; SI units) or a timestep above the critical one",
                history_.column_names()[c], row_[c], world.step_count(), world.time()));
        }
    }
    history_.add_row(row_);
    flusher_.flush_if_due(history_, options_.dir / "history.csv");
}

void RunRecorder::snapshot(const World& world) {
    if (!options_.vtk) return;
    if (x_first_.size() != world.particles().size()) {  // displacements from the first snapshot
        x_first_ = world.particles().x;
        y_first_ = world.particles().y;
    }
    const auto files = write_world_vtk(world, options_.dir / "vtk", snapshots_++, x_first_, y_first_);
    particles_pvd_.add(world.time(), std::filesystem::path("vtk") / files.particles);
    contacts_pvd_.add(world.time(), std::filesystem::path("vtk") / files.contacts);
    walls_pvd_.add(world.time(), std::filesystem::path("vtk") / files.walls);
    cracks_pvd_.add(world.time(), std::filesystem::path("vtk") / files.cracks);
    write_series();  // rewritten with each snapshot: they always list complete files only
}

void RunRecorder::write_series() const {
    particles_pvd_.write(options_.dir / "particles.pvd");
    contacts_pvd_.write(options_.dir / "contacts.pvd");
    walls_pvd_.write(options_.dir / "walls.pvd");
    cracks_pvd_.write(options_.dir / "cracks.pvd");
}

void RunRecorder::drop_snapshots(const std::vector<std::size_t>& numbers) {
    if (!options_.vtk || numbers.empty()) return;
    std::vector<std::string> tags;  // write_world_vtk names a snapshot's files <series>_NNNNNN.vtp
    for (const std::size_t n : numbers) tags.push_back(fmt::format("_{:06}.", n));
    const auto dropped = [&](const std::filesystem::path& file) {
        const std::string name = file.filename().string();
        return std::any_of(tags.begin(), tags.end(), [&](const std::string& t) { return name.find(t) != std::string::npos; });
    };
    for (PvdSeries* s : {&particles_pvd_, &contacts_pvd_, &walls_pvd_, &cracks_pvd_}) {
        std::vector<PvdSeries::Entry> kept;
        for (const auto& e : s->entries()) {
            if (!dropped(e.file)) {
                kept.push_back(e);
                continue;
            }
            std::error_code ignored;  // already gone: a resumed run thins again what it had thinned
            std::filesystem::remove(options_.dir / e.file, ignored);
        }
        s->replace_entries(std::move(kept));
    }
    write_series();
}

void RunRecorder::save_state(OutArchive& a) const {
    std::vector<std::vector<double>> columns;
    for (std::size_t c = 0; c < history_.num_columns(); ++c) {
        const auto col = history_.column(c);
        columns.emplace_back(col.begin(), col.end());
    }
    a(history_.column_names());
    for (auto& c : columns) raw_vector(a, c);
    std::uint64_t snapshots = snapshots_;
    a(snapshots);
    a(x_first_, y_first_);
    for (const PvdSeries* s : {&particles_pvd_, &contacts_pvd_, &walls_pvd_, &cracks_pvd_}) {
        std::uint64_t n = s->size();
        a(n);
        for (const auto& e : s->entries()) a(e.time, e.file.generic_string());
    }
}

void RunRecorder::load_state(InArchive& a) {
    std::vector<std::string> names;
    a(names);
    if (names != history_.column_names()) throw cereal::Exception("checkpoint: the history has other columns");
    std::vector<std::vector<double>> columns(names.size());
    for (auto& c : columns) raw_vector(a, c);
    history_.replace_rows(std::move(columns));
    std::uint64_t snapshots = 0;
    a(snapshots);
    snapshots_ = snapshots;
    a(x_first_, y_first_);
    for (PvdSeries* s : {&particles_pvd_, &contacts_pvd_, &walls_pvd_, &cracks_pvd_}) {
        std::uint64_t n = 0;
        a(n);
        std::vector<PvdSeries::Entry> entries(n);
        for (auto& e : entries) {
            std::string file;
            a(e.time, file);
            e.file = file;
        }
        s->replace_entries(std::move(entries));
    }
}

void RunRecorder::mark_suspect(const std::string& reason) {
    suspect_.push_back(reason);
    std::fprintf(stderr, "warning: suspect result: %s\n", reason.c_str());
}

void RunRecorder::flush_history() { flusher_.flush(history_, options_.dir / "history.csv"); }

void RunRecorder::progress(double fraction, const std::string& text, bool eta_known, std::optional<std::uint64_t> steps) {
    if (progress_)
        progress_->update(fraction, text, eta_known, steps ? std::optional<double>(static_cast<double>(*steps)) : std::nullopt);
}

void RunRecorder::finish(const World& world, const std::string& status, const nlohmann::json& results,
                         const std::string& message) {
    if (progress_) progress_->finish();
    history_.write(options_.dir / "history.csv");
    write_file_atomically(options_.dir / "cracks.csv", cracks_csv(world.cracks()));
    const double seconds = elapsed_seconds();
    const EnergyBalance e = world.energy();
    nlohmann::json s;
    s["creepdem_version"] = CREEPDEM_VERSION;
    s["creepdem_commit"] = build_commit();  // the code that made these results
    s["finished_utc"] = utc_now_iso8601();
    s["name"] = scenario_.name;
    s["status"] = status;
    if (!message.empty()) s["message"] = message;
    s["scenario"] = input_file_record(scenario_.file, scenario_.text);
    if (!scenario_.overrides.empty()) s["overrides"] = scenario_.overrides;
    if (!scenario_.warnings.empty()) s["input_warnings"] = scenario_.warnings;
    if (!suspect_.empty()) {
        s["suspect"] = true;
        s["suspect_reasons"] = suspect_;
    }
    s["particles"] = world.particles().size();
    s["walls"] = world.walls().size();
    s["contacts"] = world.active_contact_count();
    s["steps"] = world.step_count();
    s["simulated_time_s"] = json_number(world.time());
    s["timestep_s"] = json_number(world.current_timestep());
    s["critical_timestep_s"] = json_number(world.critical_timestep());
    if (world.threads_auto()) {
        // Chosen by measurement as the run went (engine/thread_governor.hpp): the steps run on each count.
        const ThreadGovernor& g = world.thread_governor();
        s["threads"] = "auto";
        nlohmann::json share = nlohmann::json::object();
        for (std::size_t k = 0; k < g.candidates().size(); ++k)
            share[std::to_string(g.candidates()[k])] = g.steps_per_candidate()[k];
        s["steps_by_thread_count"] = share;
    } else {
        s["threads"] = world.threads();
    }
    s["contact_searches"] = world.search_count();
    s["wall_clock_s"] = json_number(seconds);
    s["particle_steps_per_s"] =
        json_number(seconds > 0 ? static_cast<double>(world.particles().size() * world.step_count()) / seconds : 0.0);
    s["energy_J"] = {{"kinetic", json_number(e.kinetic)},
                     {"strain", json_number(e.strain)},
                     {"potential", json_number(e.potential)},
                     {"friction_dissipated", json_number(e.friction)},
                     {"viscous_dissipated", json_number(e.viscous)},
                     {"damping_dissipated", json_number(e.local_damping)},
                     {"fracture_released", json_number(e.fracture)},
                     {"boundary_work", json_number(e.boundary_work)},
                     // What the terms above do not account for (docs/output-files.md): the integration
                     // error of an explicit run; in physical time also the kinetic energy that the
                     // equilibrium solves damp away (a residual, not a measurement).
                     {"unaccounted", json_number(-e.total())}};
    s["results"] = results;
    s["outputs"] = {{"history", "history.csv"}, {"history_rows", history_.num_rows()}, {"cracks", "cracks.csv"}};
    const CrackCounts cracks = world.crack_counts();
    s["cracks"] = {{"tension", cracks.tension},
                   {"shear", cracks.shear},
                   {"under_tension", cracks.under_tension()},
                   {"under_compression", cracks.under_compression()}};
    if (options_.vtk) {
        s["outputs"]["vtk_series"] = {"particles.pvd", "contacts.pvd", "walls.pvd", "cracks.pvd"};
        s["outputs"]["vtk_snapshots"] = particles_pvd_.size();
    }
    if (status == "completed" && options_.checkpoint && options_.checkpoint->final_state) {
        std::ostringstream state(std::ios::binary);
        {
            OutArchive a(state);
            world.save_state(a);
        }
        std::ostringstream file(std::ios::binary);
        {
            OutArchive a(file);
            a(options_.checkpoint->run_header, std::move(state).str());
        }
        write_checkpoint_file(options_.dir / "final_state.bin", {options_.checkpoint->layout, options_.checkpoint->scenario_hash},
                              std::move(file).str());
        s["outputs"]["final_state"] = "final_state.bin";
    }
    write_json_atomically(options_.dir / "summary.json", s);
}

void add_crack_counts(nlohmann::json& results, const CrackCounts& c) {
    results["cracks_tension"] = c.tension;
    results["cracks_shear"] = c.shear;
    results["cracks_under_tension"] = c.under_tension();
    results["cracks_under_compression"] = c.under_compression();
    results["tension_cracks_under_compression"] = c.tension - c.tension_under_tension;
    results["shear_cracks_under_tension"] = c.shear_under_tension;
}

}  // namespace creepdem
