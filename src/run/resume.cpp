#include "run/resume.hpp"

#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "engine/fire.hpp"
#include "io/fnv1a.hpp"
#include "protocols/creep_report.hpp"
#include "protocols/failed_step_memory.hpp"
#include "protocols/implicit_creep.hpp"
#include "protocols/stages/consolidate.hpp"
#include "protocols/stages/lab_test.hpp"
#include "protocols/stages/physical_time_creep.hpp"
#include "protocols/stages/relax.hpp"
#include "protocols/stages/strain_hold.hpp"
#include "protocols/stages/strain_ramp.hpp"
#include "protocols/stages/unload.hpp"
#include "record/checkpoint_file.hpp"
#include "run/run_header.hpp"

namespace creepdem {

std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir) { return out_dir / "checkpoint.bin"; }

std::uint64_t checkpoint_layout() {
    // The sizes of everything a checkpoint holds as raw bytes; a change in any is another layout.
    std::string sizes = fmt::format("format {}", kCheckpointFormat);
    auto add = [&](const char* name, std::size_t size) { sizes += fmt::format(" {}={}", name, size); };
    std::apply([&](auto... m) {
        (add(decltype(m)::name.data(), sizeof(typename decltype(m)::State)), ...);
        (add(decltype(m)::name.data(), sizeof(ColdStateOf<decltype(m)>)), ...);
        (add(decltype(m)::name.data(), sizeof(typename decltype(m)::Params)), ...);
    }, ModelList{});
    add("ModelSpec", sizeof(ModelSpec));
    add("WorldSettings", sizeof(WorldSettings));
    add("Crack", sizeof(Crack));
    add("CrackCounts", sizeof(CrackCounts));
    add("ForceSlot", sizeof(ForceSlot));
    add("ContactPair", sizeof(ContactPair));
    add("Vec2", sizeof(Vec2));
    add("LastSample", sizeof(LabTest::LastSample));
    add("Confinement", sizeof(std::optional<Confinement>));
    add("CreepStageRecord", sizeof(CreepStageRecord));
    add("RelaxResult", sizeof(RelaxResult));
    add("StrainRampResult", sizeof(StrainRampResult));
    add("ConsolidateResult", sizeof(ConsolidateResult));
    add("StrainHoldResult", sizeof(StrainHoldResult));
    add("UnloadResult", sizeof(UnloadResult));
    add("FireSettings", sizeof(FireSettings));
    add("FailedStepMemory", sizeof(FailedStepMemory));
    add("FireSideWall", sizeof(FireSideWall));
    add("PhysicalTimeSettings", sizeof(PhysicalTimeSettings));
    add("ViscousSample", sizeof(ViscousSample));
    return fnv1a_64(sizes);
}

RunFile read_run_file(const std::filesystem::path& file) {
    const CheckpointContents contents = read_checkpoint_file(file, checkpoint_layout());
    RunFile f{contents.scenario_hash, {}, std::make_shared<std::string>()};
    try {
        std::pair<std::string, std::string> parts;
        from_bytes(contents.state, parts);
        from_bytes(parts.first, f.header);
        *f.rest = std::move(parts.second);
    } catch (const cereal::Exception& e) {
        throw InputError(fmt::format("{}: corrupt: its state does not read back ({})", file.string(), e.what()));
    }
    return f;
}

int resume_run(const std::filesystem::path& out_dir, const RunOverrides& overrides) {
    const std::filesystem::path file = checkpoint_path(out_dir);
    RunFile run = read_run_file(file);
    RunHeader& header = run.header;
    std::shared_ptr<std::string> test_state = std::move(run.rest);
    Scenario scenario = parse_scenario(header.text, header.file, header.overrides);
    if (scenario_identity(scenario) != run.scenario_hash)
        throw InputError(fmt::format("{}: its scenario record does not match its header", file.string()));
    RunOverrides o = overrides;
    o.out_dir = out_dir;
    if (header.max_steps) o.max_steps = header.max_steps;
    o.pictures = header.pictures;
    if (header.vtk_frames) o.vtk_frames = header.vtk_frames;
    o.resume = std::move(test_state);
    o.specimen = std::make_shared<const Specimen>(std::move(header.specimen));
    return run_scenario(std::move(scenario), o);
}

}  // namespace creepdem
