// Contact search of the World: the broad phase merged into the sorted tables, force slots, bonds.
// Part of BasicWorld's implementation, included by engine/world_impl.hpp only.

namespace creepdem {


// ---- contact search ----------------------------------------------------------------------------
//
// Contacts are kept across searches: an existing contact survives if its pair is still within the
// skin, or if its model says it must persist (a bond). New pairs get a model from the rule. Tables
// stay sorted by pair, so the merge is a linear walk and the result does not depend on threads.

template <class Models>
void BasicWorld<Models>::search_contacts() {
    if (skin_ <= 0.0) {
        double rmin = std::numeric_limits<double>::infinity();
        for (double r : p_.radius) rmin = std::min(rmin, r);
        skin_ = settings_.search_skin > 0.0 ? settings_.search_skin : (p_.size() ? 0.2 * rmin : 1e-3);
    }
    grid_.find_pairs(p_, skin_, threads_, candidates_);
    find_wall_pairs(p_, walls_, skin_, threads_, wall_candidates_);

    auto merge_into = [&](auto& tables, const std::vector<ContactPair>& cands, bool with_wall) {
        std::vector<std::uint8_t> used(cands.size(), 0);
        for_each_table(tables, [&](auto, auto& table) {
            using M = typename std::remove_reference_t<decltype(table)>::ModelType;
            std::size_t ci = 0, keep = 0;
            for (std::size_t k = 0; k < table.size(); ++k) {
                const ContactPair pr = table.pair[k];
                while (ci < cands.size() && cands[ci] < pr) ++ci;
                const bool found = ci < cands.size() && cands[ci] == pr;
                if (found) used[ci] = 1;
                if (found || M::persists(table.state[k])) {
                    table.copy_row(k, keep);
                    ++keep;
                } else {
                    retired_dissipation_ += dissipated_energy_of<M>(table.state[k], table.cold[k]);
                    retired_fracture_ += fracture_energy_of<M>(table.state[k], table.cold[k]);
                }
            }
            table.resize(keep);
        });
        // New contacts, in candidate order (sorted), appended per table and merged in.
        std::array<std::vector<std::size_t>, std::tuple_size_v<Models>> added_from;  // candidate indices per model
        std::vector<std::size_t> spec_of(cands.size(), 0);
        for (std::size_t c = 0; c < cands.size(); ++c) {
            if (used[c]) continue;
            const std::size_t spec = with_wall ? ball_wall_spec_ : rule_(p_, cands[c].i, cands[c].j);
            CREEPDEM_ASSERT(spec < specs_.size());
            spec_of[c] = spec;
            added_from[specs_[spec].index()].push_back(c);
        }
        for_each_table(tables, [&](auto model_index, auto& table) {
            using M = typename std::remove_reference_t<decltype(table)>::ModelType;
            const auto& added = added_from[model_index];
            if (added.empty()) return;
            ContactTable<M> merged;
            merged.reserve(table.size() + added.size());
            std::size_t a = 0, b = 0;
            while (a < table.size() || b < added.size()) {
                const bool take_old = b == added.size() || (a < table.size() && table.pair[a] < cands[added[b]]);
                if (take_old) {
                    merged.push_back(table.pair[a], table.state[a], table.cold[a]);
                    ++a;
                } else {
                    const ContactPair pr = cands[added[b]];
                    const auto& params = std::get<typename M::Params>(specs_[spec_of[added[b]]]);
                    merged.push_back(pr, M::create(params, geometry(pr.i, pr.j, with_wall)));
                    ++b;
                }
            }
            table = std::move(merged);
        });
    };
    merge_into(ball_tables_, candidates_, false);
    merge_into(wall_tables_, wall_candidates_, true);
    build_slots();

    x_ref_ = p_.x;
    y_ref_ = p_.y;
    wall_ref_.resize(walls_.size());
    for (std::size_t w = 0; w < walls_.size(); ++w) wall_ref_[w] = walls_[w].displacement;
    max_disp_ = 0.0;
    needs_search_ = false;
    ++searches_;
    estimate_timestep();
}

template <class Models>
void BasicWorld<Models>::build_slots() {
    // Force slots: ball tables first, then wall tables; and the per-particle gather lists.
    table_offset_.clear();
    std::size_t total = 0;
    for_each_table(ball_tables_, [&](auto, auto& t) { table_offset_.push_back(total); total += t.size(); });
    wall_slot_begin_ = total;
    for_each_table(wall_tables_, [&](auto, auto& t) { table_offset_.push_back(total); total += t.size(); });
    slots_.assign(total, ForceSlot{0, 0, {0, 0}});

    const std::size_t n = p_.size();
    gather_start_.assign(n + 1, 0);
    for_each_table(ball_tables_, [&](auto, auto& t) {
        for (const auto& pr : t.pair) {
            ++gather_start_[pr.i + 1];
            ++gather_start_[pr.j + 1];
        }
    });
    for_each_table(wall_tables_, [&](auto, auto& t) {
        for (const auto& pr : t.pair) ++gather_start_[pr.i + 1];
    });
    for (std::size_t i = 0; i < n; ++i) gather_start_[i + 1] += gather_start_[i];
    gather_entry_.resize(gather_start_[n]);
    std::vector<std::uint32_t> fill(gather_start_.begin(), gather_start_.end() - 1);
    std::size_t slot = 0;
    for_each_table(ball_tables_, [&](auto, auto& t) {
        for (const auto& pr : t.pair) {
            const auto s = static_cast<std::uint32_t>(slot++);
            gather_entry_[fill[pr.i]++] = s << 1;
            gather_entry_[fill[pr.j]++] = (s << 1) | 1u;
        }
    });
    for_each_table(wall_tables_, [&](auto, auto& t) {
        for (const auto& pr : t.pair) gather_entry_[fill[pr.i]++] = (static_cast<std::uint32_t>(slot++) << 1) | 1u;
    });
    CREEPDEM_ASSERT(slot < (1u << 31));
}

// ---- bonds ---------------------------------------------------------------------------------------
//
// install_bonds converts contacts in place: a search first brings the tables up to date (with a skin
// widened to the tolerance if needed, so no pair within the tolerance is missed), then each table is
// walked in order; converted rows leave their table and are merged, sorted, into the bond model's
// table. The result depends only on the particle data.

template <class Models>
std::size_t BasicWorld<Models>::install_bonds(const Spec& bond, double gap_tolerance, const PairFilter& accept) {
    CREEPDEM_ASSERT(std::isfinite(gap_tolerance));
    if (needs_search_ || skin_ <= 0.0) search_contacts();
    const double skin = skin_;
    const bool widen = gap_tolerance >= skin_;
    if (widen) {  // the broad phase finds gaps < skin, strictly
        skin_ = gap_tolerance + std::max(1e-9 * std::abs(gap_tolerance), 1e-300);
        search_contacts();
    }
    std::size_t installed = 0;
    std::visit([&](const auto& params) {
        using B = std::tuple_element_t<model_index_of_params<Models, std::decay_t<decltype(params)>>(), Models>;
        using BState = typename B::State;
        if constexpr (!BondedModel<B>) {
            throw InputError(fmt::format("cannot install bonds with the contact model '{}': it has no bonds", B::name));
        } else {
            std::vector<std::pair<ContactPair, BState>> moved;  // rows leaving other tables
            for_each_table(ball_tables_, [&](auto, auto& t) {
                using M = typename std::remove_reference_t<decltype(t)>::ModelType;
                std::size_t keep = 0;
                for (std::size_t k = 0; k < t.size(); ++k) {
                    const auto [i, j] = t.pair[k];
                    const ContactGeometry g = geometry(i, j, false);
                    bool convert = g.gap <= gap_tolerance && (!accept || accept(p_, i, j));
                    if constexpr (std::is_same_v<M, B>) convert = convert && !B::persists(t.state[k]);
                    if (!convert) {
                        if constexpr (!std::is_same_v<M, B>) {
                            t.copy_row(k, keep);
                            ++keep;
                        }
                        continue;
                    }
                    BState s = B::create_bonded(params, g, p_.id[i], p_.id[j]);
                    if constexpr (requires { s.linear.fs; }) s.linear.fs = shear_force_of<M>(t.state[k]);
                    retired_dissipation_ += dissipated_energy_of<M>(t.state[k], t.cold[k]);
                    retired_fracture_ += fracture_energy_of<M>(t.state[k], t.cold[k]);
                    ++installed;
                    if constexpr (std::is_same_v<M, B>) {
                        t.state[k] = s;  // an unbonded contact of the bond model: bonded in place
                        t.cold[k] = {};  // its history retired above
                    } else {
                        moved.emplace_back(t.pair[k], s);
                    }
                }
                if constexpr (!std::is_same_v<M, B>) t.resize(keep);
            });
            if (!moved.empty()) {
                std::sort(moved.begin(), moved.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
                auto& table = std::get<ContactTable<B>>(ball_tables_);
                ContactTable<B> merged;
                merged.reserve(table.size() + moved.size());
                std::size_t a = 0, b = 0;
                while (a < table.size() || b < moved.size()) {
                    if (b == moved.size() || (a < table.size() && table.pair[a] < moved[b].first)) {
                        merged.push_back(table.pair[a], table.state[a], table.cold[a]);
                        ++a;
                    } else {
                        merged.push_back(moved[b].first, moved[b].second);
                        ++b;
                    }
                }
                table = std::move(merged);
            }
        }
    }, bond);
    build_slots();
    estimate_timestep();
    if (widen) {  // back to the normal skin: the extra unbonded contacts go at the next search
        skin_ = skin;
        needs_search_ = true;
    }
    return installed;
}

}  // namespace creepdem
