#include "protocols/load_ramp_locator.hpp"

#include <algorithm>
#include <tuple>

namespace creepdem {

void LoadRampLocator::forget_bracket() {
    above_ = 2.0;
    ratios_above_.clear();
    fell_short_ = false;
}

namespace {

auto bond_key(const BondRatio& b) { return std::tuple(b.model, b.with_wall, b.i, b.j); }

// The entries of `bonds` whose bond is (keep = true) or is not (false) in `keys`; both sorted by key,
// as bond_ratios gives them.
std::vector<BondRatio> filter_by_keys(const std::vector<BondRatio>& bonds, const std::vector<BondRatio>& keys, bool keep) {
    std::vector<BondRatio> out;
    std::size_t k = 0;
    for (const BondRatio& b : bonds) {
        while (k < keys.size() && bond_key(keys[k]) < bond_key(b)) ++k;
        const bool found = k < keys.size() && bond_key(keys[k]) == bond_key(b);
        if (found == keep) out.push_back(b);
    }
    return out;
}

}  // namespace

LoadRampLocator::Verdict LoadRampLocator::judge(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after,
                                                bool unlocated_broke) {
    ++trials_;
    // A bracket kept across a located break holds bonds that broke there or in its cascade: only the
    // intact ones bound the next break.
    if (above_ <= 1.0) ratios_above_ = filter_by_keys(ratios_above_, before, true);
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
    ++breaks_;
    const double start = done_;
    done_ = fraction;
    trial_ = 1.0;
    if (above_ <= 1.0 && above_ > fraction) {
        // The trial that bracketed this break (from the same committed state, to above_) says where the
        // next bond crosses, on its secant: aim the next trial just past it rather than at the stage
        // load, keeping the bracket (after the cascade the bond may cross a little earlier or later;
        // the bracket's rules take it from there).
        std::vector<BondRatio> rest = filter_by_keys(ratios_above_, due_bonds(before, after, d, tolerance_), false);
        const BondEventEstimate next = estimate_bond_events(before, rest, above_ - start);
        if (start + next.first_crossing > fraction + tolerance_ && start + next.first_crossing < above_) {
            ratios_above_ = std::move(rest);
            fell_short_ = false;
            trial_ = start + next.first_crossing + 0.5 * tolerance_;
            return Verdict::Break;
        }
    }
    forget_bracket();
    return Verdict::Break;
}

}  // namespace creepdem
