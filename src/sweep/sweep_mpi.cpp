// Sweeps over MPI ranks (docs/sweeps.md): rank 0 checks the points, makes their specimens and hands
// the points out one at a time to the ranks that ask; each other rank runs its point (a child
// process, as locally) and sends back the outcome with its next request. Dynamic: a rank that drew
// a short point asks again sooner. sweep.csv is written by rank 0 from the outcomes it was sent, after
// every point and at the end, so it is the same table as a local run's. The folders are written by the
// ranks that run them: DIR must be on a file system that every rank sees, as a cluster's home or scratch is.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <thread>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/text_file.hpp"
#include "sweep/sweep_runner.hpp"

#ifdef CREEPDEM_HAVE_MPI
#include <mpi.h>
#endif

namespace creepdem {

#ifndef CREEPDEM_HAVE_MPI

int run_sweep_mpi(const SweepDef&, const SweepOptions&) {
    throw InputError("sweep: started by mpirun, but this creepdem was built without MPI (install libopenmpi-dev and rebuild); "
                     "run it without mpirun and use --jobs N");
}

#else

namespace {

constexpr int kTagOutcome = 1;  // worker -> rank 0: its outcome ("" on its first request)
constexpr int kTagTask = 2;     // rank 0 -> worker: a point index (1-based), 0 = no more

std::string encode(std::size_t index, const PointOutcome& o) {
    return nlohmann::json{{"index", index}, {"status", o.status}, {"reason", o.reason}, {"results", o.results},
                          {"seconds", o.seconds}}
        .dump();
}

void send_text(const std::string& s, int to, int tag) {
    MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(int from, int tag, int& source) {
    MPI_Status status;
    // Polled with a pause, not MPI_Probe: Open MPI's blocking calls spin, and the rank that hands out
    // points would take a core from the ranks that run them.
    for (int arrived = 0;;) {
        MPI_Iprobe(from, tag, MPI_COMM_WORLD, &arrived, &status);
        if (arrived) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    int size = 0;
    MPI_Get_count(&status, MPI_CHAR, &size);
    std::string s(static_cast<std::size_t>(size), '\0');
    MPI_Recv(s.data(), size, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    source = status.MPI_SOURCE;
    return s;
}

int hand_out(const SweepDef& def, const SweepOptions& options, const std::vector<PreparedPoint>& points, int ranks) {
    prepare_output_directory(options.out);
    std::vector<PointOutcome> outcomes(points.size());
    std::size_t done_before = 0;
    const auto todo = points_to_run(points, read_text_file(def.base), outcomes, done_before, options.only);
    if (options.progress)
        std::fprintf(stderr, "sweep: %zu points, %zu done before, %zu to run on %d ranks\n", points.size(), done_before,
                     todo.size(), ranks - 1);
    make_specimens(todo, def, options);
    std::size_t next = 0;
    int working = ranks - 1;
    std::map<int, std::size_t> under_way;  // rank -> the point it runs
    while (working > 0) {
        int from = 0;
        const std::string text = receive_text(MPI_ANY_SOURCE, kTagOutcome, from);
        const bool finished_one = !text.empty();
        if (finished_one) {
            const auto j = nlohmann::json::parse(text);
            const auto index = j["index"].get<std::size_t>();
            outcomes[index - 1] = {j["status"], j["reason"], j["results"], j["seconds"]};
            under_way.erase(from);
        }
        int task = 0;
        if (next < todo.size() && !interrupt_requested()) task = static_cast<int>(todo[next++]->point.index);
        if (task == 0) --working;
        else under_way[from] = static_cast<std::size_t>(task);
        send_text(std::string(reinterpret_cast<const char*>(&task), sizeof task), from, kTagTask);
        if (finished_one) {  // the table so far, as a local sweep writes it after every point
            std::vector<std::size_t> running;
            for (const auto& [rank, index] : under_way) running.push_back(index);
            write_table_so_far(def, options, outcomes, running);
        }
    }
    return finish_sweep(def, options, outcomes);
}

void work(const SweepDef& def, const SweepOptions& options, const std::vector<PreparedPoint>& points) {
    std::string outcome;  // empty: the first request
    for (;;) {
        send_text(outcome, 0, kTagOutcome);
        int task = 0, source = 0;
        const std::string reply = receive_text(0, kTagTask, source);
        std::memcpy(&task, reply.data(), std::min(reply.size(), sizeof task));
        if (task == 0) return;
        const PreparedPoint& p = points[static_cast<std::size_t>(task) - 1];
        outcome = encode(p.point.index, run_point(p, def, options));
    }
}

}  // namespace

int run_sweep_mpi(const SweepDef& def, const SweepOptions& options) {
    MPI_Init(nullptr, nullptr);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    int code = kExitOk;
    try {
        const std::vector<PreparedPoint> points = prepare_points(def, options);  // the same list on every rank
        if (rank == 0) code = hand_out(def, options, points, ranks);
        else work(def, options, points);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "creepdem: sweep rank %d: %s\n", rank, e.what());
        MPI_Abort(MPI_COMM_WORLD, kExitSimulationFailure);
    }
    MPI_Finalize();
    return code;
}

#endif

}  // namespace creepdem
