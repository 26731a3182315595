// Specimen side files (specimen/specimen.hpp): every value of the CSV and every field of the JSON is
// checked with a located InputError (an inf radius, a text where a count belongs); a CSV/JSON pair out
// of step (a run killed between the two writes) is detected by the JSON's hash of the CSV, and remade
// when the scenario has the genesis to do it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/text_file.hpp"
#include "scratch_dir.hpp"
#include "specimen/specimen.hpp"
#include "specimen/specimen_cache.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

Specimen three_grains() {
    Specimen s;
    s.thickness = 1.0;
    s.x_min = 0.0; s.y_min = 0.0; s.x_max = 0.003; s.y_max = 0.002;
    s.id = {0, 1, 2};
    s.x = {0.0005, 0.0015, 0.0025};
    s.y = {0.001, 0.001, 0.001};
    s.radius = {0.0005, 0.0005, 0.0005};
    s.density = {2600.0, 2600.0, 2600.0};
    s.group = {0, 0, 1};
    return s;
}

std::string load_error(const fs::path& csv) {
    try {
        load_specimen(csv);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

// Sets one field of the specimen's JSON.
void set_json(const fs::path& json, const std::string& key, const nlohmann::json& value) {
    auto j = nlohmann::json::parse(read_text_file(json));
    if (value.is_discarded()) j.erase(key);
    else j[key] = value;
    std::ofstream(json, std::ios::binary) << j.dump(2);
}

TEST(SpecimenFiles, BadValuesAreRefusedWithTheirPlace) {
    const test::ScratchDir dir("specimen");
    const fs::path csv = dir.path() / "s.csv", json = dir.path() / "s.json";
    save_specimen(three_grains(), csv);
    EXPECT_EQ(load_error(csv), "(no error)");
    EXPECT_EQ(load_specimen(csv).radius, three_grains().radius);

    // An inf radius: the CSV's line (the hash is taken off, as a hand-edited file has none).
    set_json(json, "particles_fnv1a", nlohmann::json(nlohmann::json::value_t::discarded));
    std::string rows = read_text_file(csv);
    rows = rows.substr(0, rows.find('\n') + 1) + "0,0.0005,0.001,inf,2600,0\n" + rows.substr(rows.find('\n', rows.find('\n') + 1) + 1);
    std::ofstream(csv, std::ios::binary) << rows;
    const std::string inf = load_error(csv);
    EXPECT_NE(inf.find("s.csv:2: invalid particle"), std::string::npos) << inf;

    save_specimen(three_grains(), csv);
    set_json(json, "particles", "three");
    const std::string text = load_error(csv);
    EXPECT_NE(text.find("s.json: particles: expected the number of particles"), std::string::npos) << text;

    save_specimen(three_grains(), csv);
    set_json(json, "thickness_m", -1.0);
    EXPECT_NE(load_error(csv).find("thickness_m: expected a finite number > 0"), std::string::npos);
}

TEST(SpecimenFiles, PairOutOfStepIsDetectedAndRemadeWhenGenesisIsGiven) {
    const test::ScratchDir dir("specimen");
    const fs::path csv = dir.path() / "s.csv";
    GenesisDef g;
    g.width = 0.006;
    g.height = 0.006;
    g.radius_min = 0.3e-3;
    g.radius_max = 0.5e-3;
    g.effective_modulus = 1.45e9;
    g.seed = 3;
    const Specimen made = obtain_specimen({csv, g, std::nullopt}, 1, false);
    // A kill between the two writes of another specimen: the new CSV beside the old JSON.
    const std::string json_before = read_text_file(fs::path(csv).replace_extension(".json"));
    save_specimen(three_grains(), csv);
    std::ofstream(fs::path(csv).replace_extension(".json"), std::ios::binary) << json_before;
    const std::string e = load_error(csv);
    EXPECT_NE(e.find("are out of step"), std::string::npos) << e;
    EXPECT_THROW(obtain_specimen({csv, std::nullopt, std::nullopt}, 1, false), SpecimenOutOfStep);  // nothing to remake it with
    const Specimen again = obtain_specimen({csv, g, std::nullopt}, 1, false);  // remade by genesis
    EXPECT_EQ(again.x, made.x);
    EXPECT_EQ(load_specimen(csv).size(), made.size());
}

}  // namespace
}  // namespace creepdem
