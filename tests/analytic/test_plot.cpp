// io/plot.hpp: gnuplot rendering to PNG, its sidecar files, quoting, and failure modes.
// (Lives with the analytic tests because tests/io belongs to another module's suite.)

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "core/error.hpp"
#include "io/plot.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("creepdem_plot_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool has_temp_files(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
    }
    return false;
}

LinePlot sample_plot() {
    LinePlot plot;
    plot.title = "it's a \"title\" with_underscore^caret\nand a newline";
    plot.x_label = "time t [s]";
    plot.y_label = "strain ε [-]";
    plot.y2_label = "cracks [-]";
    Series a;
    a.label = "strain";
    a.x = {0.0, 1.0, 2.0};
    a.y = {0.0, 0.5, 0.7};
    Series b;
    b.label = "cracks 'y2'";
    b.x = {0.0, 1.0, 2.0};
    b.y = {0, 3, 10};
    b.on_y2 = true;
    b.style = SeriesStyle::LinesPoints;
    b.dash_type = 2;
    b.color = "#D55E00";
    plot.series = {a, b};
    plot.markers = {VerticalMarker{1.0, "unload", 0.9}};
    return plot;
}

TEST(GnuplotQuote, DoublesQuotesAndBlanksControlCharacters) {
    EXPECT_EQ(gnuplot_quote("plain"), "'plain'");
    EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
    EXPECT_EQ(gnuplot_quote("a\nb\tc"), "'a b c'");
    EXPECT_EQ(gnuplot_quote("ε [Pa·s]"), "'ε [Pa·s]'");
}

TEST(RenderPng, WritesPngScriptAndDataWithY2AndMarkers) {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
    const fs::path dir = fresh_dir("ok");
    const fs::path png = dir / "out.png";
    render_png(sample_plot(), png);
    const std::string bytes = read_all(png);
    ASSERT_GE(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    ASSERT_TRUE(fs::exists(dir / "out.gp"));
    ASSERT_TRUE(fs::exists(dir / "out.dat"));
    const std::string gp = read_all(dir / "out.gp");
    EXPECT_NE(gp.find("pngcairo size 1200,800"), std::string::npos);
    EXPECT_NE(gp.find("set y2tics"), std::string::npos);
    EXPECT_NE(gp.find("axes x1y2"), std::string::npos);
    EXPECT_NE(gp.find("'it''s a \"title\" with_underscore^caret and a newline'"), std::string::npos);
    EXPECT_NE(gp.find("set arrow 1 from first 1,"), std::string::npos);
    EXPECT_EQ(gp.find("set yrange"), std::string::npos);  // automatic unless y_max is given
    const std::string dat = read_all(dir / "out.dat");
    EXPECT_NE(dat.find("# index 1: cracks 'y2'"), std::string::npos);
    EXPECT_FALSE(has_temp_files(dir));
    // The kept script re-renders the picture on its own, from its directory.
    fs::remove(png);
    const std::string cmd = "cd '" + dir.string() + "' && gnuplot out.gp";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_TRUE(fs::exists(png));
    fs::remove_all(dir);
}

TEST(RenderPng, AxisTopsWhenGiven) {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
    const fs::path dir = fresh_dir("tops");
    LinePlot plot = sample_plot();
    plot.y_max = 0.6;  // cuts the last strain sample (0.7) off, as strain_time_plot does for a collapse
    plot.y2_max = 5.0;
    render_png(plot, dir / "out.png");
    const std::string gp = read_all(dir / "out.gp");
    EXPECT_NE(gp.find("set yrange [*:0.59999999999999998]"), std::string::npos) << gp;
    EXPECT_NE(gp.find("set y2range [*:5]"), std::string::npos) << gp;
    EXPECT_TRUE(fs::exists(dir / "out.png"));
    fs::remove_all(dir);
}

TEST(RenderPng, GnuplotFailureLeavesNoPng) {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
    const fs::path dir = fresh_dir("fail");
    LinePlot plot = sample_plot();
    plot.key_position = "nonsense_position_word";  // gnuplot rejects the script
    EXPECT_THROW(render_png(plot, dir / "bad.png"), SimulationError);
    EXPECT_FALSE(fs::exists(dir / "bad.png"));
    EXPECT_FALSE(has_temp_files(dir));
    fs::remove_all(dir);
}

TEST(RenderPng, MissingGnuplotIsAnInputErrorNamingSetup) {
    const fs::path dir = fresh_dir("missing");
    const char* old = std::getenv("PATH");
    const std::string saved = old ? old : "";
    ::setenv("PATH", "/nonexistent-creepdem-dir", 1);
    try {
        render_png(sample_plot(), dir / "x.png");
        ADD_FAILURE() << "no error without gnuplot";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("gnuplot not found"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("scripts/setup.sh"), std::string::npos) << e.what();
    }
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    fs::remove_all(dir);
}

TEST(RenderPng, RejectsUnusablePlots) {
    const fs::path dir = fresh_dir("reject");
    LinePlot empty;
    EXPECT_THROW(render_png(empty, dir / "e.png"), InputError);
    LinePlot mismatched = sample_plot();
    mismatched.series[0].y.pop_back();
    EXPECT_THROW(render_png(mismatched, dir / "m.png"), InputError);
    EXPECT_THROW(render_png(sample_plot(), dir / "wrong.jpg"), InputError);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace creepdem
