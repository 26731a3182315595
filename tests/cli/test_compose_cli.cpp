// `creepdem compose` on two small real runs (a 6 mm x 12 mm bonded specimen, ~150 grains, broken at a
// high strain rate so the test stays fast): the composed plot holds both curves point for point, the
// side-by-side picture has the size the layout rule gives, figures.csv repeats each run's summary, and
// the run's own crack-pattern outputs agree with its crack log, and `creepdem crack-pattern` reproduces
// them from the run's files. Bad input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/csv_reader.hpp"
#include "io/text_file.hpp"
#include "protocols/rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

struct Result {
    int code;
    std::string err;
};

Result creepdem(const std::string& args, const fs::path& scratch) {
    const fs::path err = scratch / "stderr.txt";
    const std::string cmd = std::string(CREEPDEM_BINARY) + " " + args + " 2> " + err.string() + " > /dev/null";
    const int status = std::system(cmd.c_str());
    return {WEXITSTATUS(status), read_text_file(err)};
}

std::string tiny_scenario(const fs::path& specimen) {
    return R"(name = "tiny"
[simulation]
local_damping = 0.7
timestep = "auto"
seed = 7
threads = 1
[specimen]
file = ")" + specimen.string() + R"("
[specimen.genesis]
width = 0.006
height = 0.012
radius_min = 0.2e-3
radius_max = 0.5e-3
porosity = 0.16
density = 2600.0
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.5
[contacts]
bond_gap_tolerance = 1e-6
)" + creepdem::test::table7_contact_tables(11e6) + R"([protocol]
kind = "uniaxial"
strain_rate = 10.0
stop_fraction = 0.7
[output]
history_every = 50
vtk = false
)";
}

struct PngSize {
    int width = 0, height = 0;
};
PngSize png_size(const fs::path& p) {
    cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
    const PngSize size = cairo_surface_status(s) == CAIRO_STATUS_SUCCESS
                             ? PngSize{cairo_image_surface_get_width(s), cairo_image_surface_get_height(s)}
                             : PngSize{};
    cairo_surface_destroy(s);
    return size;
}

std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::istringstream l(line);
        for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
        rows.push_back(cells);
    }
    return rows;
}

class ComposeCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scratch_ = new test::ScratchDir("cli-compose");
        const fs::path toml = *scratch_ / "tiny.toml";
        std::ofstream(toml) << tiny_scenario(*scratch_ / "specimen.csv");
        // A run to the post-peak stop (cracks, a crack pattern) and a short one stopped in the elastic stage.
        full_ = creepdem("run " + toml.string() + " --quiet --out " + (*scratch_ / "full").string(), scratch_->path());
        short_ = creepdem("run " + toml.string() + " --quiet --max-steps 3000 --out " + (*scratch_ / "short").string(),
                          scratch_->path());
    }
    static void TearDownTestSuite() {
        delete scratch_;
        scratch_ = nullptr;
    }
    void SetUp() override {
        ASSERT_EQ(full_.code, 0) << full_.err;
        ASSERT_EQ(short_.code, 0) << short_.err;
    }
    static fs::path dir(const char* name) { return *scratch_ / name; }

    static inline test::ScratchDir* scratch_ = nullptr;
    static inline Result full_, short_;
};

TEST_F(ComposeCli, RunsHaveACrackPatternThatMatchesTheirCrackLog) {
    const auto s = nlohmann::json::parse(read_text_file(dir("full") / "summary.json"));
    const auto& p = s["results"]["crack_pattern"];
    // cracks.csv (text columns: read by hand): header, then one row per crack with its type in column 6.
    const auto log = csv_cells(read_text_file(dir("full") / "cracks.csv"));
    ASSERT_GT(log.size(), 6u);
    const std::size_t n_cracks = log.size() - 1;
    std::size_t n_tension = 0;
    for (std::size_t k = 1; k < log.size(); ++k) n_tension += log[k].at(5) == "tension" ? 1 : 0;
    EXPECT_EQ(p["cracks"]["total"].get<std::size_t>(), n_cracks);
    EXPECT_EQ(p["cracks"]["tension"].get<std::size_t>(), n_tension);
    EXPECT_EQ(p["cracks"]["tension"], s["cracks"]["tension"]);
    const CsvTable clusters = read_csv(dir("full") / "clusters.csv");
    EXPECT_EQ(p["clusters"]["count"].get<std::size_t>(), clusters.num_rows());
    double total = 0.0;  // every crack in exactly one cluster
    for (double n : clusters.column("cracks")) total += n;
    EXPECT_EQ(total, static_cast<double>(n_cracks));
    // The final stage repeats the last history row's counts.
    const CsvTable h = read_csv(dir("full") / "history.csv");
    const auto& final_stage = p["counts_by_stage"].back();
    EXPECT_EQ(final_stage["stage"], "final");
    EXPECT_EQ(final_stage["shear"].get<double>(), h.column("cracks_shear")[h.num_rows() - 1]);
    EXPECT_TRUE(fs::exists(dir("full") / "crack_rose.png"));
}

TEST_F(ComposeCli, ComposesCurvesPicturesAndFigures) {
    const fs::path out = dir("composed");
    const auto r = creepdem("compose " + dir("full").string() + " " + dir("short").string() + " --labels full,short --out " +
                                out.string(), scratch_->path());
    ASSERT_EQ(r.code, 0) << r.err;
    // side_by_side.hpp: width = sum of panel widths + 3 margins (20 px), height = max height + title band (48) + 2 margins.
    const PngSize a = png_size(dir("full") / "pictures/final_cracks.png"), b = png_size(dir("short") / "pictures/final_cracks.png");
    const PngSize c = png_size(out / "final_cracks.png");
    ASSERT_GT(a.width, 0);
    EXPECT_EQ(c.width, a.width + b.width + 3 * 20);
    EXPECT_EQ(c.height, std::max(a.height, b.height) + 48 + 2 * 20);
    EXPECT_GT(png_size(out / "crack_rose.png").width, 0);
    EXPECT_GT(png_size(out / "stress_strain.png").width, 0);
    // Fig. 10's other stages, where both runs drew them: the same layout rule.
    for (const char* moment : {"initiation_cracks.png", "peak_cracks.png"}) {
        if (!fs::exists(dir("full") / "pictures" / moment) || !fs::exists(dir("short") / "pictures" / moment)) {
            EXPECT_FALSE(fs::exists(out / moment)) << moment;
            continue;
        }
        const PngSize m = png_size(out / moment);
        EXPECT_EQ(m.width, png_size(dir("full") / "pictures" / moment).width +
                               png_size(dir("short") / "pictures" / moment).width + 3 * 20) << moment;
    }
    EXPECT_TRUE(fs::exists(out / "peak_cracks.png"));  // both runs passed their peak
    // The plot's data file holds both histories, one data line per row.
    std::size_t data_lines = 0;
    for (const auto& row : csv_cells(read_text_file(out / "stress_strain.dat"))) {
        if (!row.empty() && !row[0].empty() && row[0][0] != '#') ++data_lines;
    }
    const std::size_t rows = read_csv(dir("full") / "history.csv").num_rows() + read_csv(dir("short") / "history.csv").num_rows();
    EXPECT_EQ(data_lines, rows);
    // figures.csv: one row per run with its summary's numbers (shortest round-trip form: exact).
    const auto cells = csv_cells(read_text_file(out / "figures.csv"));
    ASSERT_EQ(cells.size(), 3u);
    EXPECT_EQ(cells[0][2], "ucs_Pa");
    EXPECT_EQ(cells[1][1], "full");
    const auto s = nlohmann::json::parse(read_text_file(dir("full") / "summary.json"));
    EXPECT_EQ(std::stod(cells[1][2]), s["results"]["ucs_Pa"].get<double>());
    EXPECT_EQ(std::stod(cells[1][7]), s["results"]["crack_pattern"]["clusters"]["main"][0]["cracks"].get<double>());
    EXPECT_EQ(cells[1][12], "nan");  // no flaw: no coalescence
}

TEST_F(ComposeCli, AnalysisAgainReplacesTheRunsOwnInTheComposition) {
    fs::copy(dir("full"), dir("again_in_run"), fs::copy_options::recursive);
    auto r = creepdem("crack-pattern " + dir("again_in_run").string() + " --link-distance 5e-3", scratch_->path());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto again = nlohmann::json::parse(read_text_file(dir("again_in_run") / "crack_pattern/crack_pattern.json"));
    r = creepdem("compose " + dir("again_in_run").string() + " --out " + dir("composed_again").string(), scratch_->path());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto cells = csv_cells(read_text_file(dir("composed_again") / "figures.csv"));
    ASSERT_EQ(cells.size(), 2u);
    EXPECT_EQ(std::stod(cells[1][7]), again["clusters"]["main"][0]["cracks"].get<double>());
    EXPECT_EQ(std::stod(cells[1][9]), again["clusters"]["main"][0]["angle_from_horizontal_deg"].get<double>());
}

TEST_F(ComposeCli, BadInputExitsTwoNamingTheProblemAndWritesNothing) {
    const fs::path out = dir("not_written");
    auto r = creepdem("compose " + dir("full").string() + " " + dir("missing").string() + " --out " + out.string(),
                      scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("missing: not a run directory"), std::string::npos) << r.err;
    r = creepdem("compose " + dir("full").string() + " --labels a,b --out " + out.string(), scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--labels has 2 entries but 1 run"), std::string::npos) << r.err;
    fs::copy(dir("short"), dir("no_pictures"), fs::copy_options::recursive);
    fs::remove(dir("no_pictures") / "pictures/final_cracks.png");
    r = creepdem("compose " + dir("no_pictures").string() + " --out " + out.string(), scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no pictures/final_cracks.png"), std::string::npos) << r.err;
    EXPECT_EQ(creepdem("compose --out " + out.string(), scratch_->path()).code, 2);  // no run directory
    // A creep run (its summary names the protocol) without the displacement of a finished hold, a
    // mix of protocols, and --stage for uniaxial runs.
    fs::create_directories(dir("creep"));
    std::ofstream(dir("creep") / "summary.json") << R"({"name": "c", "results": {"protocol": "creep"}})";
    r = creepdem("compose " + dir("creep").string() + " --out " + out.string(), scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no creep_displacement/stage1.csv"), std::string::npos) << r.err;
    r = creepdem("compose " + dir("full").string() + " " + dir("creep").string() + " --out " + out.string(), scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("is a creep run; compose runs of one protocol"), std::string::npos) << r.err;
    r = creepdem("compose " + dir("full").string() + " --stage 2 --out " + out.string(), scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--stage and --panel-width are for creep runs"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(ComposeCli, CrackPatternAgainFromTheRunFilesReproducesTheRunsOwn) {
    const fs::path out = dir("again");
    auto r = creepdem("crack-pattern " + dir("full").string() + " --out " + out.string(), scratch_->path());
    ASSERT_EQ(r.code, 0) << r.err;
    auto own = nlohmann::json::parse(read_text_file(dir("full") / "summary.json"))["results"]["crack_pattern"];
    auto again = nlohmann::json::parse(read_text_file(out / "crack_pattern.json"));
    // cracks.csv holds every number in its shortest exact form, so everything from the crack log is
    // identical; the stage strains and stresses come from history.csv (10 significant digits).
    ASSERT_EQ(own["counts_by_stage"].size(), again["counts_by_stage"].size());
    for (std::size_t k = 0; k < own["counts_by_stage"].size(); ++k) {
        auto& a = own["counts_by_stage"][k];
        auto& b = again["counts_by_stage"][k];
        EXPECT_EQ(a["stage"], b["stage"]);
        EXPECT_EQ(a["tension"], b["tension"]);
        EXPECT_EQ(a["shear"], b["shear"]);
        EXPECT_NEAR(a["axial_strain"].get<double>(), b["axial_strain"].get<double>(), 1e-9 * a["axial_strain"].get<double>());
        EXPECT_NEAR(a["axial_stress_Pa"].get<double>(), b["axial_stress_Pa"].get<double>(), 1e-9 * a["axial_stress_Pa"].get<double>());
    }
    own.erase("counts_by_stage");
    again.erase("counts_by_stage");
    EXPECT_EQ(own, again);
    EXPECT_EQ(read_text_file(out / "clusters.csv"), read_text_file(dir("full") / "clusters.csv"));
    // Single linkage only merges as the link distance grows: never more clusters.
    r = creepdem("crack-pattern " + dir("full").string() + " --link-distance 3e-3 --out " + (out / "d3").string(),
                 scratch_->path());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto wide = nlohmann::json::parse(read_text_file(out / "d3/crack_pattern.json"));
    EXPECT_LE(wide["clusters"]["count"].get<int>(), own["clusters"]["count"].get<int>());
    EXPECT_EQ(wide["link_distance_m"].get<double>(), 3e-3);
    // A directory that is not a run, and a crack log with a bad line.
    r = creepdem("crack-pattern " + dir("missing").string(), scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("missing: not a run directory"), std::string::npos) << r.err;
    fs::copy(dir("full"), dir("bad_log"), fs::copy_options::recursive);
    std::ofstream(dir("bad_log") / "cracks.csv", std::ios::app) << "1,0,abc,0,0,tension,1,2,0,0,0,0,parallel_bond\n";
    r = creepdem("crack-pattern " + dir("bad_log").string(), scratch_->path());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("column 'x': expected a number, got 'abc'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace creepdem
