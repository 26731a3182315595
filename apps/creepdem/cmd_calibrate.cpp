// `creepdem calibrate`: scale a UCS scenario's moduli and bond strengths until its E50 and UCS hit
// the targets (src/calibrate/ucs_calibration.hpp).

#include <cstdint>
#include <memory>
#include <string>

#include "calibrate/calibration_ranks.hpp"
#include "calibrate/creep_calibration.hpp"
#include "calibrate/ucs_calibration.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/mpi_launch.hpp"
#include "lab_options.hpp"
#include "number_checks.hpp"

namespace creepdem::cli {

void register_calibrate(CLI::App& app, Action& action) {
    auto o = std::make_shared<calibrate::UcsCalibrationOptions>();
    CLI::App* cmd = app.add_subcommand(
        "calibrate",
        "Find DEM micro-parameters for target macro properties: repeats the scenario's uniaxial compression test, "
        "scaling every contact and bond modulus by one factor and the bond strengths by another, by a Broyden secant "
        "iteration on their logarithms, until E50 and UCS are within --tolerance of the targets. Reports every run; "
        "writes <out>/run_<k>/ and <out>/calibration.json. Exit 0 when converged, 1 when not. See "
        "docs/calibration.md.");
    cmd->add_option("scenario", o->scenario, "a kind = \"uniaxial\" scenario with a parallel bond (e.g. "
                                             "examples/ucs_small.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--target-E", o->targets.young_modulus, "target Young's modulus E50 [Pa]")->required();
    cmd->add_option("--target-ucs", o->targets.ucs, "target uniaxial compressive strength [Pa]")->required();
    cmd->add_option("--tolerance", o->targets.tolerance, "relative tolerance for both targets (default 0.02)");
    cmd->add_option("--max-runs", o->targets.max_runs, "UCS runs at most, the first included (default 8)");
    cmd->add_option("--threads", o->threads, "OpenMP threads per run (default 1)")->check(whole_number(1));
    cmd->add_option("--out", o->out, "output directory")->required();
    cmd->callback([o, &action] {
        action = [o] {
            if (started_by_mpirun()) {
                throw InputError("calibrate: its runs form a chain (each run's factors come from the runs before it), so more "
                                 "ranks cannot run them at once; run it without mpirun, with --threads N for a faster run "
                                 "(calibrate-creep runs its Jacobian runs over the ranks)");
            }
            return calibrate::run_ucs_calibration(*o);
        };
    });

    // The creep part (docs/calibration.md section 9.2), registered here beside the UCS part.
    auto c = std::make_shared<calibrate::CreepCalibrationOptions>();
    auto jacobian = std::make_shared<std::string>("analytic");
    CLI::App* creep = app.add_subcommand(
        "calibrate-creep",
        "Find the DEM Burgers-contact and bond parameters whose creep matches fitted BBM parameters (fit.json of "
        "`creepdem fit --model bbm`): maps E1, eta1, E2, eta2, E3 onto the contacts, then repeats the scenario's "
        "first creep stage, scaling all moduli and viscosities by one factor and the viscosities by another (Broyden "
        "on their logarithms), until the instantaneous and the creep strain of the stage are within --tolerance of "
        "the fitted BBM's. Reports every run; writes <out>/run_<k>/ and <out>/calibration.json. Exit 0 when "
        "converged, 1 when not. See docs/calibration.md.");
    creep->add_option("scenario", c->scenario, "a kind = \"creep\" scenario with a parallel bond and a burgers "
                                               "[contacts.creep] (e.g. examples/calibration/creep_tiny.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    creep->add_option("--fit", c->fit, "fit.json of `creepdem fit --model bbm`")->required()->check(CLI::ExistingFile);
    creep->add_option("--tolerance", c->targets.tolerance, "relative tolerance for both strains (default 0.05)");
    creep->add_option("--max-iterations", c->targets.max_iterations, "Broyden iterations at most (default 6)");
    creep->add_option("--jacobian", *jacobian,
                      "first Jacobian: analytic (from the fitted BBM, default) or runs (two extra runs at the start, "
                      "run at the same time as the first)")
        ->check(CLI::IsMember({"analytic", "runs"}));
    creep->add_option("--jobs", c->targets.jobs, "runs at the same time, one thread each (default 2)")
        ->check(whole_number(1));
    creep->add_option("--threads", c->threads, "OpenMP threads per run (default 1)")->check(whole_number(1));
    creep->add_option("--out", c->out, "output directory")->required();
    auto lab_file = std::make_shared<std::string>();
    auto lab_read = std::make_shared<LabReadOptions>();
    CLI::Option* lab_option =
        creep->add_option("--lab", *lab_file,
                          "laboratory CSV (as for creepdem fit): after the iteration, run the best parameters once over "
                          "all the stages found in it (<out>/verify/), compare that run with it as `creepdem compare` "
                          "does (per-stage and overall errors, <out>/compare.json, <out>/compare.png) and say per stage "
                          "whether it matches")
            ->check(CLI::ExistingFile);
    creep->add_flag("--no-verify", [c](std::int64_t) { c->verify = false; },
                    "with --lab: no verification run; compare the best calibration run (first stage only) instead")
        ->needs(lab_option);
    creep->add_option("--match-tolerance", c->match_tolerance,
                      "with --lab: a verified stage matches when its DEM-vs-laboratory average relative error is at "
                      "most this fraction (default 0.03, the paper's 3 %)")
        ->needs(lab_option);
    add_lab_read_options(creep, *lab_read);
    creep->callback([c, jacobian, lab_file, lab_read, &action] {
        c->targets.jacobian = *jacobian == "runs" ? calibrate::InitialJacobian::Runs : calibrate::InitialJacobian::Analytic;
        action = [c, lab_file, lab_read] {
            if (!lab_file->empty()) c->lab = read_staged_lab_curve(*lab_file, *lab_read);  // before any run
            const calibrate::RankSession ranks;  // under mpirun: the runs of each batch over the ranks
            return calibrate::run_creep_calibration(*c);
        };
    });
}

}  // namespace creepdem::cli
