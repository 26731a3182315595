// `creepdem fit`: fit the Burgers model or the BBM to a laboratory creep CSV (src/lab/creep_fit.hpp),
// print the parameters with their standard errors, and write fit.json and fit.png to --out.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "core/error.hpp"
#include "lab/creep_fit.hpp"
#include "lab/fit_report.hpp"
#include "lab_options.hpp"
#include "number_checks.hpp"

namespace creepdem::cli {

namespace {

struct FitCliOptions {
    std::string model;
    std::string data;
    int stage = 0;
    bool all = false;
    std::filesystem::path out;
    LabReadOptions read;
};

int run_fit(const FitCliOptions& o) {
    const lab::StagedCurve staged = read_staged_lab_curve(o.data, o.read);
    lab::FitOptions options;
    options.model = o.model == "bbm" ? lab::ModelKind::Bbm : lab::ModelKind::Burgers;
    options.stage = o.stage;
    std::size_t rows = 0;
    for (const lab::LabStage& st : staged.stages)
        if (o.stage == 0 || st.number == o.stage) rows += st.rows();
    if (rows > options.max_solve_rows) {  // a large file: say what the solver does while it works
        std::fprintf(stderr, "creepdem fit: %zu rows; the solver works on an even subsample of %zu\n", rows,
                     options.max_solve_rows);
        options.on_start = [&](std::size_t done, std::size_t of, std::size_t evaluations) {
            std::fprintf(stderr, "creepdem fit: start %zu of %zu done (%zu evaluations%s)\n", done, of, evaluations,
                         evaluations >= options.max_evaluations ? ", the limit: a poorly determined parameter" : "");
        };
    }
    const lab::FitResult fit = lab::fit_creep_model(staged, options);
    std::fputs(lab::fit_table(staged, fit).c_str(), stdout);
    if (!o.out.empty()) {
        for (const auto& path : lab::write_fit_outputs(o.out, staged, fit)) std::printf("  wrote %s\n", path.string().c_str());
    }
    return kExitOk;
}

}  // namespace

void register_fit(CLI::App& app, Action& action) {
    auto o = std::make_shared<FitCliOptions>();
    CLI::App* cmd = app.add_subcommand(
        "fit",
        "Fit the Burgers model (E1, eta1, E2, eta2) or the BBM (and E3) to a laboratory creep CSV (time, axial stress, "
        "axial strain; stages found from the stress steps). Multi-stage loading by Boltzmann superposition; "
        "Levenberg-Marquardt on ln(parameters) from several starts; standard errors from the Jacobian. Labels: "
        "E1, eta1 Kelvin; E2, eta2 Maxwell; E3 parallel spring. See docs/calibration.md.");
    cmd->add_option("--model", o->model, "burgers or bbm")->required()->check(CLI::IsMember({"burgers", "bbm"}));
    cmd->add_option("data", o->data, "laboratory CSV, e.g. with header time_h,stress_MPa,strain_percent")
        ->required()
        ->check(CLI::ExistingFile);
    auto* stage = cmd->add_option("--stage", o->stage, "fit only stage N (1-based; earlier stages still enter the "
                                                       "stress history)")
                      ->check(whole_number(1));
    cmd->add_flag("--all", o->all, "fit all stages at once (the default)")->excludes(stage);
    cmd->add_option("--out", o->out, "directory for fit.json and fit.png (created if missing)");
    add_lab_read_options(cmd, o->read);
    cmd->callback([o, &action] { action = [o] { return run_fit(*o); }; });
}

}  // namespace creepdem::cli
