#include "sweep/sweep_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/fnv1a.hpp"
#include "io/plot.hpp"
#include "io/text_file.hpp"
#include "scenario/scenario.hpp"
#include "specimen/genesis.hpp"
#include "specimen/specimen_cache.hpp"

extern char** environ;

namespace creepdem {

namespace fs = std::filesystem;

std::vector<PreparedPoint> prepare_points(const SweepDef& def, const SweepOptions& options) {
    const std::string text = read_text_file(def.base);
    std::vector<PreparedPoint> out;
    for (const SweepPoint& point : def.points) {
        PreparedPoint p;
        p.point = point;
        p.overrides = point.overrides(def.parameters);
        p.dir = options.out / fmt::format("point_{:04}", point.index);
        try {
            const Scenario sc = parse_scenario(text, def.base.string(), p.overrides);
            // Points whose specimens differ (a seed, a genesis key) must not share one specimen file:
            // each genesis gets its own, shared by the points that make the same specimen.
            if (sc.specimen && sc.specimen->genesis) {
                const std::string key = genesis_key(*sc.specimen->genesis);
                p.specimen = options.out / "specimens" / fmt::format("{}_{}.csv", sc.name, hash_hex(fnv1a_64(key)));
                p.overrides.push_back("specimen.file=\"" + p.specimen.generic_string() + "\"");
            }
        } catch (const InputError& e) {
            p.invalid = e.what();
        }
        out.push_back(std::move(p));
    }
    return out;
}

bool point_is_done(const PreparedPoint& p, const std::string& base_text, PointOutcome& outcome) {
    const fs::path summary_file = p.dir / "summary.json";
    if (!fs::exists(summary_file) || fs::exists(p.dir / "checkpoint.bin")) return false;
    nlohmann::json s;
    try {
        s = nlohmann::json::parse(read_text_file(summary_file));
    } catch (const std::exception&) {
        return false;
    }
    // The same inputs: the base text and the point's own overrides. Its specimen file is left out: it
    // follows from them, and its path depends on how --out was spelled.
    auto own = [](std::vector<std::string> o) {
        std::erase_if(o, [](const std::string& x) { return x.starts_with("specimen.file="); });
        return o;
    };
    const auto overrides = s.value("overrides", std::vector<std::string>{});
    const bool same = own(overrides) == own(p.overrides) && s.contains("scenario") && s["scenario"].value("text", "") == base_text;
    const std::string status = s.value("status", "");
    if (!same || (status != "completed" && status != "failed")) return false;
    outcome.status = status;
    outcome.reason = s.value("message", "");
    outcome.results = s.value("results", nlohmann::json::object());
    return true;
}

void make_specimens(const std::vector<const PreparedPoint*>& todo, const SweepDef& def, const SweepOptions& options) {
    const std::string text = read_text_file(def.base);
    std::set<fs::path> made;
    for (const PreparedPoint* p : todo) {
        if (p->specimen.empty() || made.count(p->specimen) || !p->invalid.empty()) continue;
        made.insert(p->specimen);
        const Scenario sc = parse_scenario(text, def.base.string(), p->overrides);
        obtain_specimen(*sc.specimen, options.threads, options.progress);
    }
}

const nlohmann::json* result_at(const nlohmann::json& results, const std::string& key) {
    const nlohmann::json* v = &results;
    for (std::size_t at = 0; v && at != std::string::npos;) {
        const auto dot = key.find('.', at);
        const std::string part = key.substr(at, dot == std::string::npos ? std::string::npos : dot - at);
        if (v->is_object()) {
            v = v->contains(part) ? &(*v)[part] : nullptr;
        } else if (v->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos) {
            const std::size_t k = std::stoul(part);
            v = k < v->size() ? &(*v)[k] : nullptr;
        } else {
            v = nullptr;
        }
        at = dot == std::string::npos ? dot : dot + 1;
    }
    return v;
}

namespace {

// The child process of a point: `creepdem run` (or `resume` when a checkpoint is there), its output
// in DIR/point_NNNN/log.txt, in its own process group so that a Ctrl-C at the terminal reaches the
// sweep only, which then stops each point once (SIGTERM) and lets it save its state.
pid_t spawn_point(const PreparedPoint& p, const SweepDef& def, const SweepOptions& options) {
    std::vector<std::string> args = {fs::read_symlink("/proc/self/exe").string()};
    const std::string threads = std::to_string(options.threads);
    if (fs::exists(p.dir / "checkpoint.bin")) {
        args.insert(args.end(), {"resume", p.dir.string(), "--quiet", "--threads", threads});
    } else {
        std::error_code ignored;
        fs::remove_all(p.dir, ignored);  // another run's leftovers (the sweep's inputs changed)
        args.insert(args.end(), {"run", def.base.string(), "--out", p.dir.string(), "--quiet", "--threads", threads});
        if (!def.pictures) args.emplace_back("--no-pictures");
        args.insert(args.end(), {"--vtk-frames", std::to_string(def.vtk_frames)});
        for (const auto& o : p.overrides) args.insert(args.end(), {"--set", o});
    }
    fs::create_directories(p.dir);
    const std::string log = (p.dir / "log.txt").string();
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0], &files, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw SimulationError(fmt::format("sweep: cannot start {}: {}", argv[0], std::strerror(rc)));
    register_child_process(pid);  // a second Ctrl-C kills it with the sweep (core/interrupt.hpp)
    return pid;
}

std::string last_line(const fs::path& log) {
    std::string text;
    try {
        text = read_text_file(log);
    } catch (const InputError&) {
        return "";
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const auto nl = text.rfind('\n');
    std::string line = nl == std::string::npos ? text : text.substr(nl + 1);
    for (const char* prefix : {"creepdem: error: ", "creepdem: simulation failed: "})
        if (line.starts_with(prefix)) line = line.substr(std::strlen(prefix));
    return line;
}

PointOutcome outcome_of(const PreparedPoint& p, int status, double seconds) {
    PointOutcome o;
    o.seconds = seconds;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    nlohmann::json s;
    try {
        s = nlohmann::json::parse(read_text_file(p.dir / "summary.json"));
    } catch (const std::exception&) {
        s = nlohmann::json::object();
    }
    if (code == 0) {
        o.status = s.value("status", "completed");
        o.results = s.value("results", nlohmann::json::object());
    } else if (code == kExitInterrupted) {
        o.status = "interrupted";
        o.reason = "interrupted: run the sweep again to resume it from its checkpoint";
    } else {
        o.status = "failed";
        o.results = s.value("results", nlohmann::json::object());
        o.reason = s.value("status", "") == "failed" ? s.value("message", "") : last_line(p.dir / "log.txt");
        // A signal is not always a crash: SIGKILL is the out-of-memory killer or a person, so name it.
        if (!WIFEXITED(status))
            o.reason = fmt::format("stopped by signal {} ({}); see {}", WTERMSIG(status), strsignal(WTERMSIG(status)),
                                   (p.dir / "log.txt").string());
    }
    return o;
}

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

void report(const SweepDef& def, const SweepOptions& options, const PreparedPoint& p, const PointOutcome& o) {
    if (!options.progress) return;
    std::string shown;
    for (const std::string& key : def.results) {
        const nlohmann::json* v = result_at(o.results, key);
        if (v && v->is_number()) shown += fmt::format(" {}={:.4g}", key, v->get<double>());
    }
    std::fprintf(stderr, "sweep: point %zu/%zu %s (%.1f s)%s%s%s\n", p.point.index, def.points.size(), o.status.c_str(),
                 o.seconds, shown.c_str(), o.reason.empty() ? "" : ": ", o.reason.c_str());
}

}  // namespace

PointOutcome run_point(const PreparedPoint& p, const SweepDef& def, const SweepOptions& options) {
    const double start = now_s();
    const pid_t pid = spawn_point(p, def, options);
    bool stopped = false;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (interrupt_requested() && !stopped) {
            kill(pid, SIGTERM);  // once: the point saves its state and exits
            stopped = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    unregister_child_process(pid);
    PointOutcome o = outcome_of(p, status, now_s() - start);
    report(def, options, p, o);
    return o;
}

void run_points_locally(const std::vector<const PreparedPoint*>& todo, const SweepDef& def, const SweepOptions& options,
                        std::vector<PointOutcome>& outcomes) {
    struct Running {
        const PreparedPoint* point;
        double start;
    };
    std::map<pid_t, Running> running;
    std::size_t next = 0;
    bool stopped = false;
    while (next < todo.size() || !running.empty()) {
        if (interrupt_requested() && !stopped) {
            for (const auto& [pid, r] : running) kill(pid, SIGTERM);
            stopped = true;
        }
        while (!stopped && next < todo.size() && running.size() < static_cast<std::size_t>(std::max(1, options.jobs))) {
            const PreparedPoint* p = todo[next++];
            running[spawn_point(*p, def, options)] = {p, now_s()};
        }
        if (stopped && running.empty()) break;
        int status = 0;
        const pid_t done = waitpid(-1, &status, WNOHANG);
        if (done > 0 && running.count(done)) {
            const Running r = running[done];
            running.erase(done);
            unregister_child_process(done);
            PointOutcome o = outcome_of(*r.point, status, now_s() - r.start);
            report(def, options, *r.point, o);
            outcomes[r.point->point.index - 1] = std::move(o);
            std::vector<std::size_t> under_way;
            for (const auto& [pid, rr] : running) under_way.push_back(rr.point->point.index);
            write_table_so_far(def, options, outcomes, under_way);
            continue;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

namespace {

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '\n' || c == '\r') c = ' ';
        q += c;
        if (c == '"') q += '"';
    }
    return q + "\"";
}

std::string json_cell(const nlohmann::json& results, const std::string& key) {
    const nlohmann::json* v = result_at(results, key);
    if (!v || v->is_null()) return "";
    if (v->is_number_float()) return fmt::format("{}", v->get<double>());
    if (v->is_number()) return v->dump();
    if (v->is_string()) return csv_field(v->get<std::string>());
    if (v->is_boolean()) return v->get<bool>() ? "true" : "false";
    return csv_field(v->dump());
}

// A parameter's TOML text as a CSV cell: a string without its quotes.
std::string value_cell(const std::string& toml) {
    if (toml.size() >= 2 && toml.front() == '"' && toml.back() == '"') return csv_field(toml.substr(1, toml.size() - 2));
    return csv_field(toml);
}

void write_plot(const SweepDef& def, const std::vector<PointOutcome>& outcomes, const fs::path& png) {
    Series s;
    s.label = *def.plot_y;
    s.style = SeriesStyle::Points;
    const auto px = std::find(def.parameters.begin(), def.parameters.end(), *def.plot_x) - def.parameters.begin();
    for (std::size_t k = 0; k < def.points.size(); ++k) {
        if (outcomes[k].status != "completed") continue;
        const std::string y = json_cell(outcomes[k].results, *def.plot_y);
        const std::string x = *def.plot_x == "seed" ? std::to_string(*def.points[k].seed) : def.points[k].values[px];
        char* end_x = nullptr;
        char* end_y = nullptr;
        const double vx = std::strtod(x.c_str(), &end_x), vy = std::strtod(y.c_str(), &end_y);
        if (y.empty() || *end_x != '\0' || *end_y != '\0') continue;
        s.x.push_back(vx);
        s.y.push_back(vy);
    }
    if (s.x.empty()) {
        std::fprintf(stderr, "sweep: no point has a value of %s yet: no plot\n", def.plot_y->c_str());
        return;
    }
    // Axis numbers of a few digits: values like 4.5e-4 m are shown in units of 1e-3 (gnuplot's ticks
    // would read 0.00045, 0.00045, ...).
    double largest = 0.0;
    for (double v : s.x) largest = std::max(largest, std::abs(v));
    const int decade = largest > 0.0 ? static_cast<int>(std::floor(std::log10(largest) / 3.0)) * 3 : 0;
    for (double& v : s.x) v /= std::pow(10.0, decade);
    LinePlot plot;
    plot.title = fmt::format("{}: {} against {}", def.file.stem().string(), *def.plot_y, *def.plot_x);
    plot.x_label = decade == 0 ? *def.plot_x : fmt::format("{} [1e{}]", *def.plot_x, decade);
    plot.key_position = "tmargin center horizontal";  // points can be anywhere: the key above the plot
    plot.y_label = *def.plot_y;
    plot.series = {s};
    render_png(plot, png);
}

}  // namespace

std::string sweep_csv(const SweepDef& def, const std::vector<PointOutcome>& outcomes) {
    std::vector<std::string> header = {"point"};
    for (const auto& p : def.parameters) header.push_back(csv_field(p));
    if (def.seeds) header.emplace_back("seed");
    header.emplace_back("status");
    for (const auto& r : def.results) header.push_back(csv_field(r));
    header.emplace_back("reason");
    std::string out = fmt::format("{}\n", fmt::join(header, ","));
    for (std::size_t k = 0; k < def.points.size(); ++k) {
        const SweepPoint& p = def.points[k];
        const PointOutcome& o = outcomes[k];
        std::vector<std::string> row = {std::to_string(p.index)};
        for (const auto& v : p.values) row.push_back(value_cell(v));
        if (def.seeds) row.push_back(std::to_string(*p.seed));
        row.push_back(o.status.empty() ? std::string("not_run") : o.status);
        for (const auto& r : def.results) row.push_back(json_cell(o.results, r));
        row.push_back(csv_field(o.reason));
        out += fmt::format("{}\n", fmt::join(row, ","));
    }
    return out;
}

void write_table_so_far(const SweepDef& def, const SweepOptions& options, std::vector<PointOutcome> outcomes,
                        const std::vector<std::size_t>& running) {
    for (std::size_t index : running) outcomes[index - 1].status = "running";
    write_file_atomically(options.out / "sweep.csv", sweep_csv(def, outcomes));
}

void write_sweep_outputs(const SweepDef& def, const SweepOptions& options, const std::vector<PointOutcome>& outcomes) {
    write_file_atomically(options.out / "sweep.csv", sweep_csv(def, outcomes));
    if (def.plot_x) {
        try {
            write_plot(def, outcomes, options.out / "sweep.png");
        } catch (const std::exception& e) {
            std::fprintf(stderr, "sweep: warning: no plot: %s\n", e.what());
        }
    }
}

std::vector<const PreparedPoint*> points_to_run(const std::vector<PreparedPoint>& points, const std::string& base_text,
                                                std::vector<PointOutcome>& outcomes, std::size_t& done_before,
                                                const std::vector<std::size_t>& only) {
    std::vector<const PreparedPoint*> todo;
    done_before = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const bool selected = only.empty() || std::find(only.begin(), only.end(), points[k].point.index) != only.end();
        if (!points[k].invalid.empty()) {
            outcomes[k] = {"failed", points[k].invalid, nlohmann::json::object(), 0.0};
        } else if (point_is_done(points[k], base_text, outcomes[k])) {
            ++done_before;
        } else if (selected) {
            todo.push_back(&points[k]);
        }
    }
    return todo;
}

int finish_sweep(const SweepDef& def, const SweepOptions& options, const std::vector<PointOutcome>& outcomes) {
    write_sweep_outputs(def, options, outcomes);
    if (interrupt_requested()) {
        std::fprintf(stderr, "sweep: interrupted; run the same command again to finish the missing points\n");
        return kExitInterrupted;
    }
    if (options.progress) std::fprintf(stderr, "sweep: results in %s\n", (options.out / "sweep.csv").string().c_str());
    return kExitOk;
}

int run_sweep(const SweepDef& def, const SweepOptions& options) {
    if (started_by_mpirun()) return run_sweep_mpi(def, options);
    prepare_output_directory(options.out);
    const std::vector<PreparedPoint> points = prepare_points(def, options);
    std::vector<PointOutcome> outcomes(points.size());
    std::size_t done_before = 0;
    const auto todo = points_to_run(points, read_text_file(def.base), outcomes, done_before, options.only);
    if (options.progress)
        std::fprintf(stderr, "sweep: %zu points, %zu done before, %zu to run, %d at a time\n", points.size(), done_before,
                     todo.size(), std::max(1, options.jobs));
    make_specimens(todo, def, options);
    run_points_locally(todo, def, options, outcomes);
    return finish_sweep(def, options, outcomes);
}

}  // namespace creepdem
