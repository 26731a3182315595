// One cycle of the World: forces per model table, crack log, law of motion, walls, timestep.
// Part of BasicWorld's implementation, included by engine/world_impl.hpp only.

namespace creepdem {


template <class Models>
void BasicWorld<Models>::log_pending_cracks() {
    for_each_table(ball_tables_, [&](auto, auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        if constexpr (ReportsCracks<M>) log_cracks(t);
    });
}

// Serial pass over one table after its force loop found a pending crack: table order, so the log is
// the same for any thread count. Positions are those the forces were computed from.
template <class Models>
template <class M>
void BasicWorld<Models>::log_cracks(ContactTable<M>& table) {
    for (std::size_t k = 0; k < table.size(); ++k) {
        if (!M::crack_pending(table.state[k])) continue;
        const CrackReport r = take_crack_of<M>(table.state[k], table.cold[k]);
        const auto [i, j] = table.pair[k];
        const PairGeometry g = pair_geometry(p_.x[i], p_.y[i], p_.radius[i], p_.x[j], p_.y[j], p_.radius[j]);
        Crack c;
        c.step = steps_;
        c.time = time_;
        c.x = p_.x[i] + g.arm1 * g.nx;  // the contact point of the forces that broke it
        c.y = p_.y[i] + g.arm1 * g.ny;
        c.angle_deg = crack_angle_deg(g.nx, g.ny);
        c.type = r.type;
        c.id1 = p_.id[i];
        c.id2 = p_.id[j];
        c.stress = r.stress;
        c.strength = r.strength;
        c.normal_stress = r.normal_stress;
        c.length = r.length;
        c.model = M::name;
        cracks_.push_back(c);
        crack_counts_.add(r.type, r.normal_stress);
    }
}

// Critical timestep (PFC "Timestep Determination"; docs/theory/time-integration.md §2): for each particle,
// dt_i = min(sqrt(m / k_tran), sqrt(I / k_rot)), k_tran = sum of (kn + ks) of its contacts,
// k_rot = sum of (ks R^2 + k_rot,model); dt = safety * min_i dt_i. Contacts within the skin count
// already, so the estimate covers contacts that form before the next search.
template <class Models>
void BasicWorld<Models>::grain_stiffness(std::vector<double>& k_tran, std::vector<double>& k_rot) const {
    const std::size_t n = p_.size();
    k_tran.assign(n, 0.0);
    k_rot.assign(n, 0.0);
    for_each_table(ball_tables_, [&](auto, const auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const auto& s = t.state[k];
            const auto [i, j] = t.pair[k];
            const double kt = M::translational_stiffness(s);
            k_tran[i] += kt;
            k_tran[j] += kt;
            k_rot[i] += kt * p_.radius[i] * p_.radius[i] + M::rotational_stiffness(s);
            k_rot[j] += kt * p_.radius[j] * p_.radius[j] + M::rotational_stiffness(s);
        }
    });
    for_each_table(wall_tables_, [&](auto, const auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const std::uint32_t i = t.pair[k].i;
            const double kt = M::translational_stiffness(t.state[k]);
            k_tran[i] += kt;
            k_rot[i] += kt * p_.radius[i] * p_.radius[i] + M::rotational_stiffness(t.state[k]);
        }
    });
}

template <class Models>
void BasicWorld<Models>::estimate_timestep() {
    const std::size_t n = p_.size();
    std::vector<double> k_tran, k_rot;
    grain_stiffness(k_tran, k_rot);
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        if (p_.inv_mass[i] == 0.0) continue;
        if (k_tran[i] > 0.0) dt = std::min(dt, std::sqrt(1.0 / (p_.inv_mass[i] * k_tran[i])));
        if (k_rot[i] > 0.0) dt = std::min(dt, std::sqrt(1.0 / (p_.inv_inertia[i] * k_rot[i])));
    }
    if (!std::isfinite(dt)) {
        // No contact anywhere yet: bound dt by a virtual contact between the two smallest-mass
        // particles with the default ball-ball model, and by the wall model.
        double m_min = std::numeric_limits<double>::infinity(), r_min = m_min;
        for (std::size_t i = 0; i < n; ++i) {
            m_min = std::min(m_min, 1.0 / p_.inv_mass[i]);
            r_min = std::min(r_min, p_.radius[i]);
        }
        if (n > 0) {
            for (std::size_t spec : {std::size_t{0}, ball_wall_spec_}) {
                std::visit([&](const auto& params) {
                    using M = std::tuple_element_t<model_index_of_params<Models, std::decay_t<decltype(params)>>(), Models>;
                    const ContactGeometry g{r_min, r_min, 0.5 * m_min, settings_.thickness, spec != 0, 0.0};
                    const double kt = M::translational_stiffness(M::create(params, g));
                    if (kt > 0.0) dt = std::min(dt, std::sqrt(m_min / kt));
                }, specs_[spec]);
            }
        }
        if (!std::isfinite(dt)) dt = 1e-6;
    }
    if (!(dt > 0.0)) {
        // A stiffness that overflowed (k = inf gives dt = 0): the run would never advance its clock.
        throw InputError(fmt::format(
            "the critical timestep is {:g} s: a contact stiffness is not finite or a grain mass is zero (SI units: check "
            "the moduli, stiffnesses, densities and [simulation] thickness for values like 1e308)", dt));
    }
    critical_dt_ = dt;
    dt_ = settings_.timestep > 0.0 ? settings_.timestep : settings_.timestep_safety * dt;
}

template <class Models>
double BasicWorld<Models>::timestep() {
    if (needs_search_) search_contacts();
    return dt_;
}

// ---- force-displacement --------------------------------------------------------------------------

template <class Models>
void BasicWorld<Models>::compute_forces() {
    const double dt = dt_;
    const bool may_break = bond_failure_;
    const TrialStep trial = trial_step_;
    const double* px = p_.x.data();
    const double* py = p_.y.data();
    const double* pvx = p_.vx.data();
    const double* pvy = p_.vy.data();
    const double* pw = p_.omega.data();
    const double* pr = p_.radius.data();
    ForceSlot* slots = slots_.data();

    const GrainArrays grains{px, py, pvx, pvy, pw, pr};

    std::size_t table_index = 0;
    for_each_table(ball_tables_, [&](auto, auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        ForceSlot* out = slots + table_offset_[table_index++];
        const ContactPair* pairs = t.pair.data();
        auto* states = t.state.data();
        auto* colds = t.cold.data();  // touched only on a slip, a break or in a creep step (cold_state.hpp)
        const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(t.size());
        int broke = 0;  // any bond broken in this table (crack hook, crack.hpp)
        bool batched = false;
#if CREEPDEM_HAVE_AVX2_KERNELS
        // Four contacts at a time where the model has a batched kernel (ball_force_loop.hpp), with the
        // same bits.
        if constexpr (HasBatchKernel<M>) {
            if (batched_kernels_) {
                broke = batched_ball_force_loop<M>(count, pairs, states, colds, out, grains, dt, may_break, trial, threads_);
                batched = true;
            }
        }
#endif
        if (!batched) {
            // Each thread its own copy of the pointers and settings (firstprivate): shared, they are read
            // through the closure on every contact, since a model's byte-sized stores (flags) may alias them.
#pragma omp parallel for num_threads(threads_) schedule(static) if (count > kMinParallelItems) reduction(| : broke) \
    firstprivate(grains, pairs, states, colds, out, dt, may_break, trial)
            for (std::ptrdiff_t k = 0; k < count; ++k) {
                prefetch_lines(states, k + kStatePrefetchDistance);
                broke |= ball_contact_force<M>(k, pairs, states, colds, out, grains, dt, may_break, trial) ? 1 : 0;
            }
        }
        if constexpr (ReportsCracks<M>) {
            if (broke) log_cracks(t);
        }
    });
    for_each_table(wall_tables_, [&](auto, auto& t) {
        using M = typename std::remove_reference_t<decltype(t)>::ModelType;
        ForceSlot* out = slots + table_offset_[table_index++];
        const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(t.size());
#pragma omp parallel for num_threads(threads_) schedule(static) if (count > kMinParallelItems)
        for (std::ptrdiff_t k = 0; k < count; ++k) {
            const std::uint32_t i = t.pair[k].i;
            const Wall& w = walls_[t.pair[k].j];
            const Vec2 q = closest_point_on_segment(w.p0, w.p1, Vec2{px[i], py[i]});
            const WallGeometry g = wall_geometry(px[i], py[i], pr[i], q.x, q.y);
            const double nx = g.nx, ny = g.ny;  // wall -> ball
            const double aj = g.arm;
            const double dvx = pvx[i] - w.velocity.x, dvy = pvy[i] - w.velocity.y;
            ContactKinematics kin;
            kin.nx = nx;
            kin.ny = ny;
            kin.overlap = g.overlap;
            kin.vn = dvx * nx + dvy * ny;
            kin.vs = -dvx * ny + dvy * nx - pw[i] * aj;
            kin.dun = -kin.vn * dt;
            kin.dus = kin.vs * dt;
            kin.dtheta = pw[i] * dt;
            kin.bonds_may_break = may_break;
            kin.trial = trial;
            const ContactForce f = update_contact<M>(t.state[k], t.cold[k], kin, dt);
            out[k] = {f.fn * nx - f.fs * ny, f.fn * ny + f.fs * nx, {0.0, -aj * f.fs + f.moment}};
        }
    });
}

// ---- law of motion -------------------------------------------------------------------------------
//
// PFC central differences with local damping (docs/theory/time-integration.md §1-2):
//   F_d = -alpha |F| sign(v) per component, v(t+dt/2) = v(t-dt/2) + dt (F + F_d)/m, x += dt v.

template <class Models>
void BasicWorld<Models>::integrate() {
    const double dt = dt_;
    const double alpha = settings_.local_damping;
    const double gx = settings_.gravity.x, gy = settings_.gravity.y;
    const bool gravity = gx != 0.0 || gy != 0.0;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
    const ForceSlot* slots = slots_.data();
    const std::uint32_t* start = gather_start_.data();
    const std::uint32_t* entry = gather_entry_.data();
    double* x = p_.x.data();
    double* y = p_.y.data();
    double* vx = p_.vx.data();
    double* vy = p_.vy.data();
    double* th = p_.theta.data();
    double* w = p_.omega.data();
    double* fx_out = p_.fx.data();
    double* fy_out = p_.fy.data();
    double* mz_out = p_.moment.data();
    const double* im = p_.inv_mass.data();
    const double* ii = p_.inv_inertia.data();
    const double* xr = x_ref_.data();
    const double* yr = y_ref_.data();
    double* dwork = damping_work_.data();
    // Branch-free sign: velocity signs are random in a dense assembly, so a branch mispredicts half the time.
    auto sign = [](double v) { return static_cast<double>(static_cast<int>(v > 0.0) - static_cast<int>(v < 0.0)); };

    double max_d2 = 0.0;
    int bad = 0;
#pragma omp parallel for num_threads(threads_) schedule(static) if (n > kMinParallelItems) reduction(max : max_d2) reduction(| : bad)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const bool fixed = im[i] == 0.0;
        // Gravity m g; without gravity 0 (the bits of m * 0), and no division per grain and step.
        const double m = fixed || !gravity ? 0.0 : 1.0 / im[i];
        // Body 2 adds the slot force, body 1 subtracts it: the pair (fx, fy) with its sign bits flipped,
        // so f + (-s.f) has the bits of f - s.f. Two lanes at a time and without a branch on purpose:
        // the body bit follows no pattern the predictor learns, and a multiplication by +/-1 the
        // compiler turns back into one (it cost half the law of motion's branch misses).
        ForcePair f = {m * gx, m * gy};  // a fixed particle: its contacts only
        double mz = 0.0;
        for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) {
            const std::uint32_t body2 = entry[e] & 1u;
            const ForceSlot& s = slots[entry[e] >> 1];
            f += flip_unless_body2(s, body2);
            mz += s.moment[body2];
        }
        const double fx = f[0], fy = f[1];
        fx_out[i] = fx;
        fy_out[i] = fy;
        mz_out[i] = mz;
        if (fixed) continue;
        const double dfx = -alpha * std::abs(fx) * sign(vx[i]);
        const double dfy = -alpha * std::abs(fy) * sign(vy[i]);
        const double dmz = -alpha * std::abs(mz) * sign(w[i]);
        vx[i] += dt * (fx + dfx) * im[i];
        vy[i] += dt * (fy + dfy) * im[i];
        w[i] += dt * (mz + dmz) * ii[i];
        // Damping work with the new mid-step velocities (always <= 0 on the particle).
        dwork[i] -= (dfx * vx[i] + dfy * vy[i] + dmz * w[i]) * dt;
        x[i] += dt * vx[i];
        y[i] += dt * vy[i];
        th[i] += dt * w[i];
        const double ddx = x[i] - xr[i], ddy = y[i] - yr[i];
        max_d2 = std::max(max_d2, ddx * ddx + ddy * ddy);
        bad |= !std::isfinite(vx[i] + vy[i] + w[i]) ? 1 : 0;
    }
    if (bad) {
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (!std::isfinite(vx[i] + vy[i] + w[i])) {
                throw BlowUpError(fmt::format(
                    "particle {} has a non-finite velocity at step {} (t = {:g} s): the assembly blew up. "
                    "The timestep {:g} s is probably too large for the contact stiffness (critical estimate "
                    "{:g} s): use timestep = \"auto\" or lower timestep_safety, or check for huge overlaps "
                    "in the initial state.",
                    p_.id[i], steps_, time_, dt_, critical_dt_), static_cast<long long>(p_.id[i]));
            }
        }
    }
    max_disp_ = std::sqrt(max_d2);
}

template <class Models>
void BasicWorld<Models>::update_walls() {
    if (walls_.empty()) return;
    for (auto& w : walls_) w.force = {0.0, 0.0};
    std::size_t slot = wall_slot_begin_;
    for_each_table(wall_tables_, [&](auto, auto& t) {
        for (const auto& pr : t.pair) {
            const ForceSlot& s = slots_[slot++];
            walls_[pr.j].force.x -= s.fx;  // the particle pushes the wall back
            walls_[pr.j].force.y -= s.fy;
        }
    });
    double wall_move = 0.0;
    for (std::size_t k = 0; k < walls_.size(); ++k) {
        Wall& w = walls_[k];
        const Vec2 d = dt_ * w.velocity;
        w.work -= dot(w.force, d);
        w.p0 = w.p0 + d;
        w.p1 = w.p1 + d;
        w.displacement = w.displacement + d;
        wall_move = std::max(wall_move, length(w.displacement - wall_ref_[k]));
    }
    wall_move_ = wall_move;
}

template <class Models>
void BasicWorld<Models>::step() {
    // The governor's count (after an assignment of another World, threads_ is that World's).
    if (threads_auto()) threads_ = governor_.governor.threads();
    if (needs_search_) search_contacts();
    compute_forces();
    integrate();
    update_walls();
    // A pair gap shrinks by at most the sum of the two bodies' displacements since the search: a
    // ball-ball pair by 2 max_disp, a ball-wall pair by max_disp + wall_move. Search again before
    // either can exceed the skin, so no contact is ever missed.
    if (std::max(2.0 * max_disp_, max_disp_ + wall_move_) >= skin_) needs_search_ = true;
    time_ += dt_;
    ++steps_;
    if (threads_auto() && governor_.governor.wants_clock()) {
        const auto now = std::chrono::steady_clock::now().time_since_epoch();
        governor_.governor.step_done(std::chrono::duration<double>(now).count());
    }
}

}  // namespace creepdem
