#pragma once
// Step control's memory of the equilibrium solves that failed (docs/creep-physical-time.md, "The
// algorithm", step 2): after a trial step of h whose FIRE solve did not converge, later steps may not
// grow past 0.7 h (between the halved step that follows and the one that failed). The cap is lifted
// by 1.5 after `patience` accepted steps and the patience doubles at every failure, so a step length
// that keeps failing is tried ever more rarely (exponential back-off), while a flow that slows down
// still lets the step grow again. Without it, a specimen that flows by friction grew its step back to
// the length that had just failed after every accepted step: a 200,000-cycle failed solve for every
// 1,000-cycle accepted one (the small specimen, E3 split, 0.45 mm, seed 3, at 2 MPa).
// This is the cut-back memory of the automatic increments of implicit finite-element codes, which
// limit the growth after a cut-back (Abaqus Analysis User's Guide, "Convergence criteria for
// nonlinear problems", time incrementation), written here because no library does it for FIRE.

#include <algorithm>
#include <cstdint>
#include <limits>

namespace creepdem {

struct FailedStepMemory {
    static constexpr double kCapFactor = 0.7;     ///< the cap after a failure, x the failed step
    static constexpr double kLiftFactor = 1.5;    ///< the cap's growth after `patience` accepted steps
    static constexpr std::uint32_t kFirstPatience = 8;
    static constexpr std::uint32_t kMaxPatience = 1u << 12;

    double cap = std::numeric_limits<double>::infinity();  ///< the longest step allowed now [s]
    std::uint32_t patience = 0;  ///< accepted steps before the cap is lifted (0: no failure yet)
    std::uint32_t accepted = 0;  ///< accepted steps since the cap was set or last lifted

    /// A trial of h [s] whose equilibrium solve did not converge.
    void failed(double h) {
        cap = kCapFactor * h;
        patience = patience == 0 ? kFirstPatience : std::min(2 * patience, kMaxPatience);
        accepted = 0;
    }
    /// An accepted step: the cap is lifted after `patience` of them.
    void accept() {
        if (patience == 0) return;
        if (++accepted >= patience) {
            cap *= kLiftFactor;
            accepted = 0;
        }
    }
    /// The next step's length: h, not past the cap [s].
    [[nodiscard]] double limit(double h) const { return std::min(h, cap); }
};

}  // namespace creepdem
