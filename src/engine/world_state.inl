// Checkpoints of the World: its whole state in one fixed order, for save and load alike
// (docs/checkpoints.md). Part of BasicWorld's implementation, included by engine/world_impl.hpp only.

namespace creepdem {

namespace detail {

// The crack log's model names point at each model's static name: written as the model's index.
template <class Models>
std::uint8_t model_index_of(std::string_view name) {
    std::uint8_t index = 0, found = 0xff;
    std::apply([&](auto... m) { ((decltype(m)::name == name ? (void)(found = index) : (void)0, ++index), ...); }, Models{});
    CREEPDEM_ASSERT(found != 0xff);
    return found;
}

template <class Models>
std::string_view model_name_at(std::uint8_t index) {
    std::string_view name;
    std::uint8_t k = 0;
    std::apply([&](auto... m) { ((k++ == index ? (void)(name = decltype(m)::name) : (void)0), ...); }, Models{});
    if (name.empty()) throw cereal::Exception("checkpoint: a crack names an unknown contact model");
    return name;
}

}  // namespace detail

template <class Models>
template <class Archive>
void BasicWorld<Models>::state_fields(Archive& a) {
    constexpr bool loading = Archive::is_loading::value;
    const int threads = settings_.threads;
    raw(a, settings_);
    if constexpr (loading) settings_.threads = threads;
    for (auto* v : {&p_.x, &p_.y, &p_.vx, &p_.vy, &p_.theta, &p_.omega, &p_.radius, &p_.inv_mass, &p_.inv_inertia,
                    &p_.fx, &p_.fy, &p_.moment, &p_.density})
        raw_vector(a, *v);
    raw_vector(a, p_.group);
    raw_vector(a, p_.id);

    std::uint64_t walls = walls_.size();
    a(walls);
    if constexpr (loading) walls_.resize(walls);
    for (Wall& w : walls_) {
        a(w.name);
        raw_all(a, w.p0, w.p1, w.velocity, w.force, w.displacement, w.work);
    }
    auto tables = [&](auto& set) {
        for_each_table(set, [&](auto, auto& table) {
            static_assert(RawBytes<typename std::remove_reference_t<decltype(table)>::State>);
            raw_vector(a, table.pair);
            raw_vector(a, table.state);
            raw_vector(a, table.cold);
        });
    };
    tables(ball_tables_);
    tables(wall_tables_);
    raw_vector(a, specs_);
    raw(a, ball_wall_spec_);

    raw_vector(a, x_ref_);
    raw_vector(a, y_ref_);
    raw_vector(a, wall_ref_);
    raw_all(a, skin_, max_disp_, wall_move_, needs_search_, bond_failure_, trial_step_, searches_);
    raw_vector(a, slots_);
    raw_vector(a, table_offset_);
    raw_vector(a, gather_start_);
    raw_vector(a, gather_entry_);
    raw(a, wall_slot_begin_);
    raw_all(a, dt_, critical_dt_, time_, steps_);
    raw_vector(a, damping_work_);
    raw_all(a, retired_dissipation_, retired_fracture_);

    std::uint64_t cracks = cracks_.size();
    a(cracks);
    if constexpr (loading) cracks_.resize(cracks);
    for (Crack& c : cracks_) {
        std::uint8_t model = loading ? 0 : detail::model_index_of<Models>(c.model);
        Crack bytes = c;
        bytes.model = {};  // the pointer itself means nothing in another process
        raw(a, bytes);
        raw(a, model);
        if constexpr (loading) {
            c = bytes;
            c.model = detail::model_name_at<Models>(model);
        }
    }
    raw(a, crack_counts_);
}

template <class Models>
void BasicWorld<Models>::save_state(cereal::BinaryOutputArchive& archive) const {
    const_cast<BasicWorld*>(this)->state_fields(archive);  // state_fields only reads when saving
}

template <class Models>
void BasicWorld<Models>::load_state(cereal::BinaryInputArchive& archive) {
    state_fields(archive);
}

template <class Models>
void BasicWorld<Models>::begin_new_test() {
    time_ = 0.0;
    steps_ = 0;
    cracks_.clear();
    crack_counts_ = {};
}

}  // namespace creepdem
