#pragma once
// Unconfined (uniaxial) compression of a bonded specimen between two platens at a constant axial strain
// rate (Potyondy & Cundall 2004, Sect. 4: the UCS test of the bonded-particle model).
//
// Set-up: the specimen's grains, two horizontal platens at the top and bottom of its genesis box (no
// side walls), bonds installed at the contacts within the bond gap tolerance, then cycling with the
// platens still until the unbalanced-force ratio is small (the locked-in genesis stress relaxes).
// Loading: the platens approach each other, each at v = rate * H0 / 2 (ramped in over ramp_steps).
// Measured (history, every [output].history_every steps):
//   axial_strain   = (H0 - H)/H0, H the platen gap
//   axial_stress   = (|F_top,y| + |F_bottom,y|)/2 / (W0 t)   (mean platen force per specimen section)
//   lateral_strain = (W0 - W)/W0 (compression positive, so bulging is negative), W the distance between the mean x of the grains that started within
//                    2 R_max of the left and of the right side
//   cracks by type, and the platen force imbalance |F_top - F_bottom| / mean (quasi-static check).
// Stop: post-peak stress below stop_fraction * peak, or max_strain, or max_steps.
// Results: UCS, strain at peak, Young's modulus (secant at 50 % of the peak, E50), Poisson's ratio
// (-lateral/axial strain at the same point), crack-initiation stress, crack totals, warnings.

#include <nlohmann/json.hpp>

#include "protocols/stages/relax.hpp"
#include "protocols/stages/strain_ramp.hpp"
#include "record/run_recorder.hpp"
#include "scenario/scenario.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

/// The test: relax (stages/relax.hpp), then a strain ramp to post-peak (stages/strain_ramp.hpp), then
/// the report, the pictures (initial, crack initiation, peak, final) and stress_strain.png.
int run_uniaxial(const Scenario& scenario, const Specimen& specimen, const RecorderOptions& options);

/// E50 and friends from a stress-strain record (pure function, tested alone).
struct UniaxialResults {
    double ucs = 0.0;                   ///< peak axial stress [Pa]
    double strain_at_peak = 0.0;        ///< [-]
    double young_modulus = 0.0;         ///< secant modulus at 50 % of the peak (E50) [Pa]
    double poisson_ratio = 0.0;         ///< -lateral/axial strain at 50 % of the peak [-]
    double crack_initiation_stress = 0.0;  ///< stress when the crack count first exceeds 1 % of the count at peak [Pa]
    std::size_t cracks_at_peak = 0;
};
/// summary.json's "results" of a uniaxial test composed of `relaxed` then `ramp` on `test` (the ramp's
/// rows after the relaxed state's row are analysed), with the crack-pattern analysis (written to the
/// test's directory) and the warnings.
struct UniaxialReport {
    nlohmann::json results;
    UniaxialResults analysis;
    std::vector<std::string> warnings;
};
UniaxialReport report_uniaxial(LabTest& test, const Scenario& scenario, const RelaxResult& relaxed,
                               const StrainRampResult& ramp, double strain_rate, double imbalance_warning);

/// Why results are not physical, if they are not (summary.json "suspect"): Poisson's ratio outside
/// [-1, 0.5], more than half the bonds broken before the peak, every bond broken.
std::vector<std::string> uniaxial_suspicions(const UniaxialResults& r, std::size_t bonds, std::size_t cracks);

UniaxialResults analyse_uniaxial(std::span<const double> axial_strain, std::span<const double> axial_stress,
                                 std::span<const double> lateral_strain, std::span<const double> cracks);

}  // namespace creepdem
