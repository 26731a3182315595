#include "engine/thread_governor.hpp"

#include <algorithm>

namespace creepdem {

ThreadGovernor::ThreadGovernor(int max_threads) {
    for (int t = std::max(1, max_threads);; t /= 2) {
        candidates_.push_back(t);
        if (t == 1) break;
    }
    rate_.assign(candidates_.size(), 0.0);
    steps_run_.assign(candidates_.size(), 0);
}

bool ThreadGovernor::wants_clock() {
    ++window_steps_;
    ++steps_run_[current_];
    if (candidates_.size() == 1) return false;
    if (--until_clock_ > 0) return false;
    until_clock_ = clock_stride_;
    return true;
}

int ThreadGovernor::step_done(double now) {
    if (candidates_.size() == 1) return threads();
    if (!started_) {  // the first window starts here, on the maximum; the first round probes the others
        started_ = true;
        last_clock_ = window_start_ = now;
        window_steps_ = 0;
        chosen_ = current_;
        queue_probes();
        return threads();
    }
    // Read the clock about every millisecond: halve the stride when reads come rarer than every 4 ms.
    const double since = now - last_clock_;
    last_clock_ = now;
    if (since < 1e-3 && clock_stride_ < 4096) clock_stride_ *= 2;
    else if (since > 4e-3 && clock_stride_ > 1) clock_stride_ /= 2;
    if (now - window_start_ >= kWindowSeconds && window_steps_ >= 2) close_window(now);
    return threads();
}

void ThreadGovernor::queue_probes() {
    probe_queue_.clear();
    for (std::size_t k = 0; k < candidates_.size(); ++k)
        if (k != chosen_) probe_queue_.push_back(k);
    probing_ = true;
}

void ThreadGovernor::start_probes() {
    // The window just closed measured the chosen count: the round measures the others, one window each.
    queue_probes();
    current_ = probe_queue_.front();
    probe_queue_.erase(probe_queue_.begin());
}

void ThreadGovernor::close_window(double now) {
    const double rate = static_cast<double>(window_steps_) / (now - window_start_);
    rate_[current_] = rate;
    window_start_ = now;
    window_steps_ = 0;
    if (probing_) {
        if (!probe_queue_.empty()) {  // measure the next candidate
            current_ = probe_queue_.front();
            probe_queue_.erase(probe_queue_.begin());
            return;
        }
        // Every candidate measured: choose (another count must beat the chosen one by the margin).
        std::size_t best = chosen_;
        for (std::size_t k = 0; k < candidates_.size(); ++k)
            if (rate_[k] > kSwitchMargin * rate_[best]) best = k;
        exploit_windows_ = best == chosen_ ? std::min(2 * exploit_windows_, kMaxExploitWindows) : kFirstExploitWindows;
        chosen_ = current_ = best;
        chosen_rate_ = rate_[best];
        windows_left_ = exploit_windows_;
        probing_ = false;
        return;
    }
    // Exploiting the chosen count: probe again at once when its rate collapsed below the rate it was
    // chosen on AND below another count's last rate (another process took a core); a phase of the run
    // whose steps cost more slows every count alike, and is not a reason to probe. Else probe when the
    // windows are used up.
    bool below_another = false;
    for (std::size_t k = 0; k < candidates_.size(); ++k)
        if (k != chosen_ && rate < rate_[k]) below_another = true;
    if (rate < kDropRatio * chosen_rate_ && below_another) {
        start_probes();
    } else if (--windows_left_ <= 0) {
        start_probes();
    }
}

}  // namespace creepdem
