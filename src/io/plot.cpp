#include "io/plot.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include <fmt/format.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace creepdem {

namespace {

// Searching PATH ourselves lets "not installed" be told apart from "gnuplot failed": after fork, a
// failed exec can only report itself through an exit status that gnuplot could also return.
std::filesystem::path find_on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return {};
    std::string_view rest(path);
    while (true) {
        const auto colon = rest.find(':');
        const std::string dir(rest.substr(0, colon));
        const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
        if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) return candidate;
        if (colon == std::string_view::npos) return {};
        rest.remove_prefix(colon + 1);
    }
}

const char* style_keyword(SeriesStyle style) {
    switch (style) {
        case SeriesStyle::Lines: return "lines";
        case SeriesStyle::Points: return "points";
        case SeriesStyle::LinesPoints: return "linespoints";
    }
    return "lines";
}

std::string data_text(const LinePlot& plot) {
    std::string out = "# data for the gnuplot script of the same name; one block (index i) per series\n";
    auto sink = std::back_inserter(out);
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
        const Series& s = plot.series[i];
        if (i > 0) out += "\n\n";  // two blank lines separate gnuplot data blocks
        std::string label = s.label;
        for (char& c : label) {
            if (c == '\n' || c == '\r') c = ' ';
        }
        fmt::format_to(sink, "# index {}: {}\n", i, label);
        for (std::size_t k = 0; k < s.x.size(); ++k) fmt::format_to(sink, "{:.17g} {:.17g}\n", s.x[k], s.y[k]);
    }
    return out;
}

std::string script_text(const LinePlot& plot, const std::string& png_name, const std::string& dat_name) {
    std::string gp;
    auto sink = std::back_inserter(gp);
    gp += "# gnuplot script written by creepdem. Re-render (after editing, say) from this directory with\n"
          "#   gnuplot <this file>\n"
          "# creepdem itself passes -e \"outfile='...'\" so that gnuplot draws into a temporary file.\n";
    fmt::format_to(sink, "if (!exists(\"outfile\")) outfile = {}\n", gnuplot_quote(png_name));
    gp += "set encoding utf8\n";
    gp += "set terminal pngcairo size 1200,800 noenhanced font 'Sans,16' linewidth 1\n";
    gp += "set output outfile\n";
    fmt::format_to(sink, "set title {}\n", gnuplot_quote(plot.title));
    fmt::format_to(sink, "set xlabel {}\n", gnuplot_quote(plot.x_label));
    fmt::format_to(sink, "set ylabel {}\n", gnuplot_quote(plot.y_label));
    gp += "set grid\n";
    fmt::format_to(sink, "set key {} box opaque\n", plot.key_position);
    bool uses_y2 = false;
    for (const Series& s : plot.series) uses_y2 = uses_y2 || s.on_y2;
    if (uses_y2) {
        gp += "set ytics nomirror\nset y2tics\n";
        fmt::format_to(sink, "set y2label {}\n", gnuplot_quote(plot.y2_label));
    }
    if (plot.log_y) gp += "set logscale y\nset format y '%.0e'\n";
    if (std::isfinite(plot.y_max)) fmt::format_to(sink, "set yrange [*:{:.17g}]\n", plot.y_max);
    if (uses_y2 && std::isfinite(plot.y2_max)) fmt::format_to(sink, "set y2range [*:{:.17g}]\n", plot.y2_max);
    for (std::size_t i = 0; i < plot.markers.size(); ++i) {
        const VerticalMarker& m = plot.markers[i];
        fmt::format_to(sink, "set arrow {} from first {:.17g}, graph 0 to first {:.17g}, graph 1 nohead dt 2 lw 1.5 "
                             "lc rgb 'gray40'\n",
                       i + 1, m.x, m.x);
        if (!m.label.empty()) {
            fmt::format_to(sink, "set label {} {} at first {:.17g}, graph {} offset character 0.5,0 tc rgb 'gray20'\n",
                           i + 1, gnuplot_quote(m.label), m.x, m.label_height);
        }
    }
    gp += "plot \\\n";
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
        const Series& s = plot.series[i];
        fmt::format_to(sink, "  {} index {} using 1:2 axes x1{} with {} lw {} dt {}", gnuplot_quote(dat_name), i,
                       s.on_y2 ? "y2" : "y1", style_keyword(s.style), s.line_width, s.dash_type);
        if (!s.color.empty()) fmt::format_to(sink, " lc rgb {}", gnuplot_quote(s.color));
        fmt::format_to(sink, " title {}{}\n", gnuplot_quote(s.label), i + 1 < plot.series.size() ? ", \\" : "");
    }
    return gp;
}

bool has_png_magic(const std::filesystem::path& file) {
    static constexpr unsigned char kMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::ifstream in(file, std::ios::binary);
    unsigned char head[8] = {};
    in.read(reinterpret_cast<char*>(head), sizeof head);
    return in.gcount() == 8 && std::memcmp(head, kMagic, 8) == 0;
}

/// Runs `gnuplot -e outfile='temp' script` in `dir`; returns its exit status and stderr text.
int run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& dir, const std::string& script,
                const std::string& outfile, std::string& messages) {
    int pipe_fd[2];
    if (::pipe(pipe_fd) != 0) throw SimulationError(fmt::format("cannot run gnuplot: pipe: {}", std::strerror(errno)));
    const std::string assignment = "outfile=" + gnuplot_quote(outfile);
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(pipe_fd[0]);
        ::close(pipe_fd[1]);
        throw SimulationError(fmt::format("cannot run gnuplot: fork: {}", std::strerror(errno)));
    }
    if (pid == 0) {
        // Child: only async-signal-safe calls until exec.
        ::dup2(pipe_fd[1], STDERR_FILENO);
        ::dup2(pipe_fd[1], STDOUT_FILENO);
        ::close(pipe_fd[0]);
        ::close(pipe_fd[1]);
        if (::chdir(dir.c_str()) != 0) ::_exit(126);
        ::execl(gnuplot.c_str(), "gnuplot", "-e", assignment.c_str(), script.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(pipe_fd[1]);
    char buffer[4096];
    ssize_t got = 0;
    while ((got = ::read(pipe_fd[0], buffer, sizeof buffer)) != 0) {
        if (got < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (messages.size() < 16384) messages.append(buffer, static_cast<std::size_t>(got));
    }
    ::close(pipe_fd[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) throw SimulationError("cannot run gnuplot: waitpid failed");
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::string gnuplot_quote(const std::string& text) {
    std::string out = "'";
    for (const char c : text) {
        if (c == '\'') {
            out += "''";  // the only escape inside a single-quoted gnuplot string
        } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            out += ' ';
        } else {
            out += c;
        }
    }
    out += '\'';
    return out;
}

void render_png(const LinePlot& plot, const std::filesystem::path& png) {
    if (plot.series.empty()) throw InputError(fmt::format("plot '{}' has no series", png.string()));
    for (const Series& s : plot.series) {
        if (s.x.size() != s.y.size()) {
            throw InputError(fmt::format("plot '{}': series '{}' has {} x values and {} y values", png.string(),
                                         s.label, s.x.size(), s.y.size()));
        }
        if (plot.log_y)
            for (double y : s.y)
                if (!(y > 0.0))
                    throw InputError(fmt::format("plot '{}': series '{}' has y = {:g} on a logarithmic axis", png.string(),
                                                 s.label, y));
    }
    if (png.extension() != ".png") throw InputError(fmt::format("plot path '{}' must end in .png", png.string()));
    const std::filesystem::path gnuplot = find_on_path("gnuplot");
    if (gnuplot.empty()) {
        throw InputError(fmt::format("gnuplot not found on PATH, needed to draw '{}': run scripts/setup.sh "
                                     "(Debian package gnuplot-nox)",
                                     png.string()));
    }
    const std::filesystem::path absolute = std::filesystem::absolute(png);
    const std::filesystem::path dir = absolute.parent_path();
    const std::filesystem::path gp = std::filesystem::path(absolute).replace_extension(".gp");
    const std::filesystem::path dat = std::filesystem::path(absolute).replace_extension(".dat");
    ensure_directory(dir);
    write_file_atomically(dat, data_text(plot));
    write_file_atomically(gp, script_text(plot, absolute.filename().string(), dat.filename().string()));

    const std::filesystem::path temp = temp_path_for(absolute);
    std::string messages;
    const int status = run_gnuplot(gnuplot, dir, gp.filename().string(), temp.filename().string(), messages);
    std::error_code ec;
    if (status != 0 || !has_png_magic(temp)) {
        std::filesystem::remove(temp, ec);
        throw SimulationError(fmt::format("gnuplot {} while drawing '{}' from script '{}'{}{}",
                                          status != 0 ? fmt::format("exited with status {}", status)
                                                      : std::string("wrote no PNG"),
                                          png.string(), gp.string(), messages.empty() ? "" : ": ", messages));
    }
    commit_temp_file(temp, absolute);
}

}  // namespace creepdem
