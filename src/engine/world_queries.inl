// Queries of the World: contact counts, energies, unbalanced force, contact views, stiffness sums.
// Part of BasicWorld's implementation, included by engine/world_impl.hpp only.

namespace creepdem {


// ---- queries -------------------------------------------------------------------------------------

template <class Models>
std::size_t BasicWorld<Models>::contact_count() const {
    std::size_t total = 0;
    for_each_table(ball_tables_, [&](auto, const auto& t) { total += t.size(); });
    for_each_table(wall_tables_, [&](auto, const auto& t) { total += t.size(); });
    return total;
}

template <class Models>
std::size_t BasicWorld<Models>::active_contact_count() const {
    // The contacts for_each_contact shows (ContactsShown::loaded), counted without their geometry and
    // bond views: a history row samples this every time.
    std::size_t count = 0;
    auto count_loaded = [&](auto, const auto& t) {
        using M = typename std::remove_cvref_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k)
            if (normal_force_of<M>(t.state[k]) != 0.0 || shear_force_of<M>(t.state[k]) != 0.0) ++count;
    };
    for_each_table(ball_tables_, count_loaded);
    for_each_table(wall_tables_, count_loaded);
    return count;
}

template <class Models>
double BasicWorld<Models>::kinetic_energy() const {
    return deterministic_sum(p_.size(), threads_, [&](std::size_t i) {
        if (p_.inv_mass[i] == 0.0) return 0.0;
        const double rot = p_.inv_inertia[i] > 0.0 ? 0.5 * p_.omega[i] * p_.omega[i] / p_.inv_inertia[i] : 0.0;
        return 0.5 * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]) / p_.inv_mass[i] + rot;
    });
}

template <class Models>
EnergyBalance BasicWorld<Models>::energy() const {
    EnergyBalance e;
    e.kinetic = kinetic_energy();
    e.potential = deterministic_sum(p_.size(), threads_, [&](std::size_t i) {
        if (p_.inv_mass[i] == 0.0) return 0.0;
        return -(settings_.gravity.x * p_.x[i] + settings_.gravity.y * p_.y[i]) / p_.inv_mass[i];
    });
    e.local_damping = deterministic_sum(p_.size(), threads_, [&](std::size_t i) { return damping_work_[i]; });
    double strain = 0.0, dissipated = retired_dissipation_, friction = 0.0, fracture = retired_fracture_;
    for_each_table(ball_tables_, [&](auto, const auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const auto [i, j] = t.pair[k];
            // hypot, the outputs' rounding (pair_geometry_hypot): pair_geometry's sqrt moves the
            // summaries' energies (and so the recorded result hashes) in the last bits
            const double overlap = pair_geometry_hypot(p_.x[i], p_.y[i], p_.radius[i], p_.x[j], p_.y[j], p_.radius[j]).overlap;
            strain += M::strain_energy(t.state[k], overlap);
            friction += friction_energy_of<M>(t.state[k], t.cold[k]);
            fracture += fracture_energy_of<M>(t.state[k], t.cold[k]);
            dissipated += dissipated_energy_of<M>(t.state[k], t.cold[k]);
        }
    });
    for_each_table(wall_tables_, [&](auto, const auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const std::uint32_t i = t.pair[k].i;
            const Wall& w = walls_[t.pair[k].j];
            const Vec2 c{p_.x[i], p_.y[i]};
            const double overlap = p_.radius[i] - length(c - closest_point_on_segment(w.p0, w.p1, c));
            strain += M::strain_energy(t.state[k], overlap);
            friction += friction_energy_of<M>(t.state[k], t.cold[k]);
            fracture += fracture_energy_of<M>(t.state[k], t.cold[k]);
            dissipated += dissipated_energy_of<M>(t.state[k], t.cold[k]);
        }
    });
    e.strain = strain;
    e.friction = friction;
    e.fracture = fracture;
    e.viscous = dissipated - friction - fracture;
    for (const auto& w : walls_) e.boundary_work += w.work;
    return e;
}

template <class Models>
double BasicWorld<Models>::unbalanced_force_ratio() const {
    // PFC "mean ratio": mean |unbalanced force| over free particles / mean |contact force|.
    double unbalanced = 0.0, contact = 0.0;
    std::size_t n_free = 0, n_contacts = 0;
    std::vector<double> fx(p_.size(), 0.0), fy(p_.size(), 0.0);
    std::size_t slot = 0;
    for_each_table(ball_tables_, [&](auto, const auto& t) {
        for (const auto& pr : t.pair) {
            const ForceSlot& s = slots_[slot++];
            fx[pr.j] += s.fx; fy[pr.j] += s.fy; fx[pr.i] -= s.fx; fy[pr.i] -= s.fy;
            const double f = std::hypot(s.fx, s.fy);
            if (f > 0.0) { contact += f; ++n_contacts; }
        }
    });
    for_each_table(wall_tables_, [&](auto, const auto& t) {
        for (const auto& pr : t.pair) {
            const ForceSlot& s = slots_[slot++];
            fx[pr.i] += s.fx; fy[pr.i] += s.fy;
            const double f = std::hypot(s.fx, s.fy);
            if (f > 0.0) { contact += f; ++n_contacts; }
        }
    });
    for (std::size_t i = 0; i < p_.size(); ++i) {
        if (p_.inv_mass[i] == 0.0) continue;
        const double m = 1.0 / p_.inv_mass[i];
        unbalanced += std::hypot(fx[i] + m * settings_.gravity.x, fy[i] + m * settings_.gravity.y);
        ++n_free;
    }
    // No contact force at all: in equilibrium only if nothing is pushed either (free fall is not).
    if (n_contacts == 0 || contact == 0.0) return unbalanced > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
    return (unbalanced / static_cast<double>(std::max<std::size_t>(n_free, 1))) /
           (contact / static_cast<double>(n_contacts));
}

template <class Models>
double BasicWorld<Models>::mean_contact_force() const {
    // Summed in fixed blocks (deterministic_sum.hpp), force and count in one pass: FIRE's convergence
    // check calls it every 10 cycles, and serial it held the other threads at the next barrier.
    struct ForceCount {
        double force = 0.0, count = 0.0;
        ForceCount& operator+=(const ForceCount& o) {
            force += o.force;
            count += o.count;
            return *this;
        }
    };
    ForceCount total;
    auto add = [&](auto, const auto& t) {
        using M = typename std::remove_cvref_t<decltype(t)>::ModelType;
        const auto& state = t.state;
        total += deterministic_sum<ForceCount>(state.size(), threads_, [&](std::size_t k) {
            const double fn = normal_force_of<M>(state[k]), fs = shear_force_of<M>(state[k]);
            if (fn == 0.0 && fs == 0.0) return ForceCount{};
            return ForceCount{std::sqrt(fn * fn + fs * fs), 1.0};  // not hypot: slow
        });
    };
    for_each_table(ball_tables_, add);
    for_each_table(wall_tables_, add);
    return total.count > 0.0 ? total.force / total.count : 0.0;
}

namespace detail {
// A contact's bond as ContactView shows it (the optional model hooks of contact_model.hpp).
template <class M>
void describe_bond(const typename M::State& s, ContactView& v) {
    if constexpr (HasBondState<M>) {
        v.bond = M::bond_intact(s) ? BondStatus::Intact : BondStatus::Broken;
        if constexpr (LocatesBondFailure<M>)
            if (v.bond == BondStatus::Intact) v.failure_ratio = M::failure_ratio(s);
        if constexpr (HasBondMoment<M>)
            if (v.bond == BondStatus::Intact) v.bond_moment = M::bond_moment(s);
    }
}
}  // namespace detail

template <class Models>
void BasicWorld<Models>::for_each_contact(const std::function<void(const ContactView&)>& f, ContactsShown shown) const {
    for_each_table(ball_tables_, [&](auto model, const auto& t) {
        using M = typename std::remove_cvref_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const auto [i, j] = t.pair[k];
            const auto& s = t.state[k];
            const bool bond = shown == ContactsShown::loaded_and_bonds && M::persists(s);
            const double fn = normal_force_of<M>(s), fs = shear_force_of<M>(s);
            if (fn == 0.0 && fs == 0.0 && !bond) continue;
            const PairGeometry g = pair_geometry_hypot(p_.x[i], p_.y[i], p_.radius[i], p_.x[j], p_.y[j], p_.radius[j]);
            ContactView v{i, j, false, model, g.nx, g.ny, g.overlap, fn, fs, p_.x[i] + g.arm1 * g.nx, p_.y[i] + g.arm1 * g.ny};
            detail::describe_bond<M>(s, v);
            f(v);
        }
    });
    for_each_table(wall_tables_, [&](auto model, const auto& t) {
        using M = typename std::remove_cvref_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const auto [i, wi] = t.pair[k];
            const auto& s = t.state[k];
            const double fn = normal_force_of<M>(s), fs = shear_force_of<M>(s);
            if (fn == 0.0 && fs == 0.0) continue;
            const Wall& w = walls_[wi];
            const Vec2 q = closest_point_on_segment(w.p0, w.p1, Vec2{p_.x[i], p_.y[i]});
            const WallGeometry g = wall_geometry(p_.x[i], p_.y[i], p_.radius[i], q.x, q.y);
            ContactView v{i, wi, true, model, g.nx, g.ny, g.overlap, fn, fs, q.x, q.y};
            detail::describe_bond<M>(s, v);
            f(v);
        }
    });
}

template <class Models>
double BasicWorld<Models>::affine_p_wave_modulus(double volume) const {
    double sum = 0.0;  // sequential: a set-up query, the same bits at any thread count
    for_each_table(ball_tables_, [&](auto, const auto& t) {
        using M = typename std::remove_cvref_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const auto& s = t.state[k];
            if (normal_force_of<M>(s) == 0.0 && shear_force_of<M>(s) == 0.0 && !M::persists(s)) continue;
            const auto [i, j] = t.pair[k];
            const double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i];
            const double l2 = dx * dx + dy * dy;
            if (l2 == 0.0) continue;
            const double ny2 = dy * dy / l2, nx2 = dx * dx / l2;
            const double kn = M::normal_stiffness(s), ks = M::translational_stiffness(s) - kn;
            sum += l2 * (kn * ny2 * ny2 + ks * nx2 * ny2);
        }
    });
    return sum / volume;
}

template <class Models>
double BasicWorld<Models>::wall_stiffness(std::uint32_t wall, WallContacts which) const {
    double k = 0.0;
    for_each_table(wall_tables_, [&](auto, const auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        for (std::size_t c = 0; c < t.size(); ++c)
            if (t.pair[c].j == wall && (which == WallContacts::all || normal_force_of<M>(t.state[c]) != 0.0))
                k += M::translational_stiffness(t.state[c]);
    });
    return k;
}

}  // namespace creepdem
