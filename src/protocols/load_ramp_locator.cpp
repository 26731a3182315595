#include "protocols/load_ramp_locator.hpp"

#include <algorithm>

namespace creepdem {

void LoadRampLocator::forget_bracket() {
    above_ = 2.0;
    ratios_above_.clear();
    fell_short_ = false;
}

LoadRampLocator::Verdict LoadRampLocator::judge(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after,
                                                bool unlocated_broke) {
    ++trials_;
    const double fraction = trial();
    const double d = fraction - done_;
    const BondEventEstimate e = estimate_bond_events(before, after, d);
    if (e.first_crossing > d) {  // no located bond reached its strength
        done_ = fraction;
        trial_ = 1.0;
        if (unlocated_broke) {
            elastic_ = false;
            forget_bracket();
            return Verdict::Cascade;
        }
        if (above_ <= 1.0) {  // short of a bracketed break
            const double gap = above_ - done_;
            if (gap <= tolerance_) {  // narrower than the tolerance: to its top (see the header)
                trial_ = above_;
                forget_bracket();
            } else {  // the secant to it, or the midpoint after a short trial
                const BondEventEstimate to_above = estimate_bond_events(after, ratios_above_, gap);
                trial_ = done_ + std::min(to_above.first_crossing + 0.5 * tolerance_, gap);
                if (fell_short_) trial_ = std::max(trial_, done_ + 0.5 * gap);
                fell_short_ = true;
            }
        }
        return Verdict::Reached;
    }
    elastic_ = false;
    if (d - e.first_crossing > tolerance_) {  // retry to just past the first break
        ++retries_;
        above_ = fraction;
        ratios_above_ = after;
        fell_short_ = false;
        trial_ = done_ + e.first_crossing + 0.5 * tolerance_;
        return Verdict::Retry;
    }
    forget_bracket();
    ++breaks_;
    done_ = fraction;
    trial_ = 1.0;
    return Verdict::Break;
}

}  // namespace creepdem
