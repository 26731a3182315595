// Set-up and particle bookkeeping of the World: particles, walls, model rules, removal, spatial sort.
// Part of BasicWorld's implementation, included by engine/world_impl.hpp only.

namespace creepdem {

template <class Models>
BasicWorld<Models>::BasicWorld(WorldSettings settings) : settings_(settings) {
    set_threads(settings_.threads);
    specs_.push_back(typename std::tuple_element_t<0, Models>::Params{});
    specs_.push_back(typename std::tuple_element_t<0, Models>::Params{});
    ball_wall_spec_ = 1;
    rule_ = [](const ParticleStore&, std::uint32_t, std::uint32_t) { return std::size_t{0}; };
}

template <class Models>
void BasicWorld<Models>::set_threads(int threads) {
    settings_.threads = threads;
    if (threads > 0) {
        threads_ = threads;
    } else {
        governor_.governor = ThreadGovernor(omp_get_max_threads());
        threads_ = governor_.governor.threads();
    }
}

template <class Models>
std::uint32_t BasicWorld<Models>::add_particle(double x, double y, double radius, double density, std::uint32_t group) {
    CREEPDEM_ASSERT(radius > 0.0 && density > 0.0);
    const double mass = density * std::numbers::pi * radius * radius * settings_.thickness;
    const double inertia = 0.5 * mass * radius * radius;  // solid disk
    // A mass or inertia that over- or underflows would read as a fixed grain (1/m = 0) or as none.
    const bool usable = [](double m) { return std::isfinite(m) && m > 0.0 && std::isfinite(1.0 / m) && 1.0 / m > 0.0; }(mass) &&
                        std::isfinite(1.0 / inertia) && 1.0 / inertia > 0.0 && std::isfinite(inertia);
    if (!usable) {
        throw InputError(fmt::format(
            "a grain of radius {:g} m and density {:g} kg/m^3 in a thickness of {:g} m has mass {:g} kg and inertia {:g} "
            "kg m^2: not usable numbers (SI units: check the density, the radii and [simulation] thickness)",
            radius, density, settings_.thickness, mass, inertia));
    }
    const auto index = static_cast<std::uint32_t>(p_.size());
    p_.x.push_back(x);
    p_.y.push_back(y);
    p_.vx.push_back(0.0);
    p_.vy.push_back(0.0);
    p_.theta.push_back(0.0);
    p_.omega.push_back(0.0);
    p_.radius.push_back(radius);
    p_.inv_mass.push_back(1.0 / mass);
    p_.inv_inertia.push_back(1.0 / inertia);
    p_.fx.push_back(0.0);
    p_.fy.push_back(0.0);
    p_.moment.push_back(0.0);
    p_.density.push_back(density);
    p_.group.push_back(group);
    p_.id.push_back(index);
    damping_work_.push_back(0.0);
    needs_search_ = true;
    return index;
}

template <class Models>
void BasicWorld<Models>::set_radius(std::uint32_t i, double radius) {
    CREEPDEM_ASSERT(i < p_.size() && radius > 0.0);
    const double mass = p_.density[i] * std::numbers::pi * radius * radius * settings_.thickness;
    p_.radius[i] = radius;
    p_.inv_mass[i] = 1.0 / mass;
    p_.inv_inertia[i] = 1.0 / (0.5 * mass * radius * radius);
    needs_search_ = true;
}

template <class Models>
std::uint32_t BasicWorld<Models>::add_wall(const Wall& wall) {
    walls_.push_back(wall);
    needs_search_ = true;
    return static_cast<std::uint32_t>(walls_.size() - 1);
}

template <class Models>
void BasicWorld<Models>::set_default_models(const Spec& ball_ball, const Spec& ball_wall) {
    specs_ = {ball_ball, ball_wall};
    ball_wall_spec_ = 1;
    rule_ = [](const ParticleStore&, std::uint32_t, std::uint32_t) { return std::size_t{0}; };
    needs_search_ = true;
}

template <class Models>
void BasicWorld<Models>::set_contact_rule(std::vector<Spec> specs, ContactRule rule) {
    CREEPDEM_ASSERT(!specs.empty());
    const ModelSpec wall_spec = specs_[ball_wall_spec_];
    specs_ = std::move(specs);
    specs_.push_back(wall_spec);
    ball_wall_spec_ = specs_.size() - 1;
    rule_ = std::move(rule);
}

template <class Models>
ContactGeometry BasicWorld<Models>::geometry(std::uint32_t i, std::uint32_t j, bool with_wall) const {
    ContactGeometry g{};
    g.thickness = settings_.thickness;
    g.with_wall = with_wall;
    if (with_wall) {
        g.radius1 = kInfiniteRadius;
        g.radius2 = p_.radius[i];
        g.mass_eff = 1.0 / p_.inv_mass[i];
        const Wall& w = walls_[j];
        const Vec2 q = closest_point_on_segment(w.p0, w.p1, Vec2{p_.x[i], p_.y[i]});
        g.gap = -wall_geometry(p_.x[i], p_.y[i], p_.radius[i], q.x, q.y).overlap;
    } else {
        g.radius1 = p_.radius[i];
        g.radius2 = p_.radius[j];
        g.mass_eff = 1.0 / (p_.inv_mass[i] + p_.inv_mass[j]);
        // hypot and this order of operations: the rounding every recorded bonded specimen was made with
        // (install_bonds compares the gap with bond_gap_tolerance)
        g.gap = std::hypot(p_.x[j] - p_.x[i], p_.y[j] - p_.y[i]) - p_.radius[i] - p_.radius[j];
    }
    return g;
}

// ---- particle bookkeeping ------------------------------------------------------------------------

template <class Models>
void BasicWorld<Models>::remove_particles(const std::vector<bool>& remove) {
    CREEPDEM_ASSERT(remove.size() == p_.size());
    std::vector<std::uint32_t> new_index(p_.size(), UINT32_MAX);
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < p_.size(); ++i)
        if (!remove[i]) new_index[i] = next++;
    auto compact = [&](auto& v) {
        std::size_t k = 0;
        for (std::size_t i = 0; i < v.size(); ++i)
            if (!remove[i]) v[k++] = v[i];
        v.resize(k);
    };
    compact(p_.x); compact(p_.y); compact(p_.vx); compact(p_.vy); compact(p_.theta); compact(p_.omega);
    compact(p_.radius); compact(p_.inv_mass); compact(p_.inv_inertia); compact(p_.density);
    compact(p_.fx); compact(p_.fy); compact(p_.moment);
    compact(p_.group); compact(p_.id); compact(damping_work_);
    // The map is monotone, so tables stay sorted after renumbering.
    auto remap = [&](auto& tables, bool with_wall) {
        for_each_table(tables, [&](auto, auto& t) {
            using M = typename std::remove_reference_t<decltype(t)>::ModelType;
            std::size_t keep = 0;
            for (std::size_t k = 0; k < t.size(); ++k) {
                const auto [i, j] = t.pair[k];
                if (new_index[i] == UINT32_MAX || (!with_wall && new_index[j] == UINT32_MAX)) {
                    retired_dissipation_ += dissipated_energy_of<M>(t.state[k], t.cold[k]);
                    retired_fracture_ += fracture_energy_of<M>(t.state[k], t.cold[k]);
                    continue;
                }
                t.copy_row(k, keep);
                t.pair[keep] = {new_index[i], with_wall ? j : new_index[j]};
                ++keep;
            }
            t.resize(keep);
        });
    };
    remap(ball_tables_, false);
    remap(wall_tables_, true);
    needs_search_ = true;
}

template <class Models>
void BasicWorld<Models>::sort_particles_spatially() {
    CREEPDEM_ASSERT(contact_count() == 0);
    const std::size_t n = p_.size();
    if (n == 0) return;
    double xmin = p_.x[0], ymin = p_.y[0], rmax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        xmin = std::min(xmin, p_.x[i]);
        ymin = std::min(ymin, p_.y[i]);
        rmax = std::max(rmax, p_.radius[i]);
    }
    const double cell = 2.0 * rmax;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> key(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto cx = static_cast<std::uint64_t>((p_.x[i] - xmin) / cell);
        const auto cy = static_cast<std::uint64_t>((p_.y[i] - ymin) / cell);
        key[i] = {(cy << 32) | cx, static_cast<std::uint32_t>(i)};
    }
    std::sort(key.begin(), key.end());
    auto permute = [&](auto& v) {
        auto copy = v;
        for (std::size_t k = 0; k < n; ++k) v[k] = copy[key[k].second];
    };
    permute(p_.x); permute(p_.y); permute(p_.vx); permute(p_.vy); permute(p_.theta); permute(p_.omega);
    permute(p_.radius); permute(p_.inv_mass); permute(p_.inv_inertia); permute(p_.density);
    permute(p_.fx); permute(p_.fy); permute(p_.moment);
    permute(p_.group); permute(p_.id); permute(damping_work_);
    needs_search_ = true;
}

}  // namespace creepdem
