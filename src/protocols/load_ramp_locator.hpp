#pragma once
// Where the trials of a quasi-static load ramp go (the physical-time creep solver's load change,
// stages/physical_time_creep.cpp): the ramp runs from fraction 0 to 1 of a load increment in trial
// solves evaluated with bond failure suspended; a bond that would break on a trial is located on the
// ramp (secant on its failure ratio, linear in the load for an elastic response) to `tolerance` of
// the increment and broken there, and the ramp goes on from there.
//
// The location is bracketed: `above` is the smallest trial known to break a located bond, with the
// ratios there. A failure ratio that grows faster than linearly in the load puts every secant short of
// the break; after a short trial the next one is at least the bracket's midpoint, so the bracket halves
// at least every second trial. After a located break the bracket is kept (less the bonds that broke)
// and the next trial aims just past the next bond's crossing on its secant, not at the full load.
// Once the bracket is narrower than the tolerance the next trial goes to
// its top: the solves are path-dependent (friction follows each solve), so a break met by a long trial
// may never be met by the short ones that approach it, and halving alone would go on for ever (a ramp
// of the creep-group study that ran for 45 minutes at 2.136 of 4 MPa).
//
// Pure bookkeeping on the ratios (no World), so its termination is tested alone.

#include <cstdint>
#include <vector>

#include "core/archive.hpp"
#include "protocols/implicit_creep.hpp"

namespace creepdem {

class LoadRampLocator {
public:
    /// What the caller does after a trial solve.
    enum class Verdict {
        Reached,   ///< the trial's load is the new committed state
        Cascade,   ///< the same, but bonds of a model not located on the ramp broke in the solve: solve their cascade
        Retry,     ///< restore the state before the trial and solve to trial() again (a located break lies short of it)
        Break,     ///< break the bonds due (break_bonds_due over increment()), solve the cascade; the ramp goes on
    };

    explicit LoadRampLocator(double tolerance = 1e-3) : tolerance_(tolerance) {}

    [[nodiscard]] bool finished() const { return done_ >= 1.0; }
    [[nodiscard]] double done() const { return done_; }                       ///< committed fraction of the increment
    [[nodiscard]] double trial() const { return trial_ < 1.0 ? trial_ : 1.0; }  ///< the next trial's fraction
    [[nodiscard]] double increment() const { return trial() - done_; }        ///< of the next trial
    [[nodiscard]] double tolerance() const { return tolerance_; }
    [[nodiscard]] bool elastic() const { return elastic_; }                   ///< no bond broke on the ramp
    [[nodiscard]] std::uint64_t trials() const { return trials_; }
    [[nodiscard]] std::uint64_t retries() const { return retries_; }          ///< trials that located a break
    [[nodiscard]] std::uint64_t breaks() const { return breaks_; }            ///< located breaks

    /// Judges the trial solve from done() to trial() that took the ratios `before` to `after`
    /// (bond_ratios), `unlocated_broke` when bonds of other models broke in it; moves the ramp on.
    /// Take increment() before it: the length of the trial, over which Break's bonds are due.
    Verdict judge(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after, bool unlocated_broke);

    template <class Archive>
    void serialize(Archive& a) {
        raw_all(a, tolerance_, done_, trial_, above_, fell_short_, elastic_, trials_, retries_, breaks_);
        raw_vector(a, ratios_above_);
    }

private:
    void forget_bracket();

    double tolerance_;
    double done_ = 0.0, trial_ = 1.0;
    double above_ = 2.0;  // > 1: no break bracketed
    bool fell_short_ = false, elastic_ = true;
    std::uint64_t trials_ = 0, retries_ = 0, breaks_ = 0;
    std::vector<BondRatio> ratios_above_;
};

}  // namespace creepdem
