#pragma once
// The displacement field of a creep hold: every grain's displacement from the hold's instantaneous
// state (the end of its load change) to the end of the hold. Xia et al. (2021, Fig. 7b) show it to
// argue that the BBM specimen creeps by "grain dislocation" and the pure parallel-bond one does not.
// Most of a creep displacement is the specimen's uniform creep strain; what the grains do relative to
// their neighbourhood is its non-affine part, the field less its best uniform-strain fit
// u = b + G x (least squares over the grains; the D2min idea of Falk & Langer 1998, taken over the
// whole specimen). docs/pictures.md#creep-displacement.
//
// A creep run with pictures writes, for each hold that ran to its end,
//   RUN/creep_displacement/stage<k>.csv            x, y, radius (at the hold's end), ux, uy [m]
//   RUN/pictures/stage<k>_creep_displacement.png   the grains coloured by |u|, with arrows
// and `creepdem compose` on creep runs lays several runs' fields side by side on one colour scale.

#include <filesystem>
#include <string>
#include <vector>

namespace creepdem::analysis {

struct DisplacementField {
    std::vector<double> x, y, radius;  ///< grain centres and radii [m]
    std::vector<double> ux, uy;        ///< displacement [m]
};

/// The best uniform-strain fit of a field and what it leaves.
struct AffineFit {
    double bx = 0.0, by = 0.0;  ///< the fit's displacement at the origin [m]
    double gxx = 0.0, gxy = 0.0, gyx = 0.0, gyy = 0.0;  ///< displacement gradient du_a/dx_b [-]
    DisplacementField nonaffine;  ///< the field less the fit (same grains)
};

/// Least squares over the grains, one component at a time (centred coordinates, a 2 x 2 normal
/// system). Fewer than three grains, or grains on one line: InputError.
AffineFit fit_affine(const DisplacementField& field);

/// The field as CSV text (header x,y,radius,ux,uy; every number round-trips exactly).
std::string displacement_csv(const DisplacementField& field);
/// Reads displacement_csv's file; InputError naming the file and the column when it is not one.
DisplacementField read_displacement_csv(const std::filesystem::path& path);

/// A creep run's outputs of hold `stage` (1-based) that ended by its duration: the CSV and the
/// picture named above, under `run_dir`. `title` heads the picture.
void write_creep_displacement(const DisplacementField& field, const std::filesystem::path& run_dir, int stage,
                              const std::string& title);

/// The CSV of hold `stage` of a run.
std::filesystem::path creep_displacement_csv(const std::filesystem::path& run_dir, int stage);

struct CreepComposeOptions {
    std::vector<std::string> labels;  ///< one per run, or empty: the runs' scenario names
    int stage = 0;                    ///< 1-based; 0: the last stage every run held to its end
    int panel_width_px = 1100;        ///< each run's panel [px]; its height keeps the pictures' 11:14
};

/// Several creep runs' hold-`stage` fields side by side, every panel on one colour scale and one
/// arrow scale (the 99.5th percentile of |u| over all their grains; the few grains above it, loose
/// ones, saturate): OUT/creep_displacement.png (the field) and OUT/creep_displacement_nonaffine.png (its
/// non-affine part, on its own common scale), and OUT/creep_displacement.csv (per run: the stage,
/// the fit's strains, the largest and the rms displacement of both). Returns the files written.
/// InputError for no runs, labels that do not match, a run without the stage's CSV.
std::vector<std::filesystem::path> compose_creep_displacements(const std::vector<std::filesystem::path>& run_dirs,
                                                               const std::filesystem::path& out,
                                                               const CreepComposeOptions& options);

}  // namespace creepdem::analysis
