#include "io/progress.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <unistd.h>

namespace creepdem {

std::string format_duration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0) return "--";
    const auto total = static_cast<long long>(std::llround(seconds));
    const long long h = total / 3600;
    const long long m = total / 60 % 60;
    const long long s = total % 60;
    if (h > 0) return fmt::format("{}h{:02}m{:02}s", h, m, s);
    if (m > 0) return fmt::format("{}m{:02}s", m, s);
    return fmt::format("{}s", s);
}

std::string format_rate(double per_second) {
    if (!std::isfinite(per_second) || per_second < 0.0) return "--";
    constexpr const char* kPrefixes[] = {"", "k", "M", "G", "T"};
    std::size_t p = 0;
    while (per_second >= 999.5 && p + 1 < std::size(kPrefixes)) {
        per_second /= 1000.0;
        ++p;
    }
    return fmt::format("{:.3g}{}", per_second, kPrefixes[p]);
}

ProgressReporter::ProgressReporter(std::string label, double total_work, std::FILE* stream, ProgressOptions options)
    : label_(std::move(label)), total_work_(total_work), stream_(stream), options_(std::move(options)) {
    if (stream_ == nullptr) throw std::invalid_argument("ProgressReporter: null stream");
    if (!options_.clock) throw std::invalid_argument("ProgressReporter: no clock");
    terminal_ = options_.terminal.value_or(::isatty(::fileno(stream_)) != 0);
    start_s_ = options_.clock();
    last_print_s_ = start_s_;
}

ProgressReporter::~ProgressReporter() {
    if (bar_open_) print_line("\n");
}

int ProgressReporter::scaled_floor(int scale) const {
    // Multiply before dividing: 29 of 100 must read 29%, and 0.29 * 100 is 28.999999999999996.
    if (!(total_work_ > 0.0)) return scale;
    const double scaled = std::floor(done_work_ * scale / total_work_);
    return static_cast<int>(std::clamp(scaled, 0.0, static_cast<double>(scale)));
}

std::string ProgressReporter::plain_line(std::string_view tail) const {
    std::string line = fmt::format("[{}] {}%", label_, scaled_floor(100));
    if (!extra_.empty()) line += fmt::format(" {}", extra_);
    line += rate_text();
    line += fmt::format(" {}\n", tail);
    return line;
}

std::string ProgressReporter::rate_text() const {
    if (options_.count_unit.empty() || count_rate_ < 0.0) return {};
    return fmt::format("  {} {}/s", format_rate(count_rate_), options_.count_unit);
}

std::string ProgressReporter::eta_text(double now) const {
    const double elapsed = now - start_s_;
    if (!(done_work_ < total_work_)) return "0s";
    if (!eta_known_ || !(done_work_ > 0.0) || !(elapsed > 0.0)) return "--";
    return format_duration((total_work_ - done_work_) * elapsed / done_work_);
}

void ProgressReporter::print_line(const std::string& line) {
    std::fputs(line.c_str(), stream_);
    std::fflush(stream_);
}

void ProgressReporter::draw_bar(double now, bool final) {
    const int width = std::max(options_.bar_width, 1);
    // Floor, so that the bar reads 100% only when the work is done.
    const int filled = scaled_floor(width);
    const int percent = scaled_floor(100);
    const double elapsed = now - start_s_;
    std::string line = fmt::format("\r[{}] [{}{}] {:3}%", label_, std::string(static_cast<std::size_t>(filled), '#'),
                                   std::string(static_cast<std::size_t>(width - filled), '-'), percent);
    if (!extra_.empty()) line += fmt::format(" {}", extra_);
    line += rate_text();
    if (options_.show_rate && elapsed > 0.0) line += fmt::format("  {}/s", format_rate(done_work_ / elapsed));
    line += final ? fmt::format(" done in {}", format_duration(elapsed)) : fmt::format(" ETA {}", eta_text(now));
    // Blank out what a longer previous line left behind ('\r' only moves the cursor).
    const std::size_t length = line.size();
    if (length < last_bar_length_) line.append(last_bar_length_ - length, ' ');
    last_bar_length_ = length;
    if (final) line += '\n';
    print_line(line);
    bar_open_ = !final;
}

void ProgressReporter::update(double done_work, std::string_view extra_text, bool eta_known, std::optional<double> count) {
    if (finished_) return;
    done_work_ = done_work;
    eta_known_ = eta_known;
    extra_.assign(extra_text);
    const double now = options_.clock();
    if (count) {
        if (!count_marked_) {
            count_mark_ = *count;
            count_mark_s_ = now;
            count_marked_ = true;
        } else if (now - count_mark_s_ >= options_.rate_window_s) {
            count_rate_ = std::max(0.0, (*count - count_mark_) / (now - count_mark_s_));
            count_mark_ = *count;
            count_mark_s_ = now;
        }
    }
    if (terminal_) {
        if (printed_any_ && now - last_print_s_ < options_.terminal_interval_s) return;
        draw_bar(now, false);
    } else {
        if (now - last_print_s_ < options_.log_interval_s) return;
        print_line(plain_line(fmt::format("ETA {}", eta_text(now))));
    }
    printed_any_ = true;
    last_print_s_ = now;
}

void ProgressReporter::finish(std::string_view extra_text) {
    if (finished_) return;
    finished_ = true;
    if (!extra_text.empty()) extra_.assign(extra_text);
    const double now = options_.clock();
    if (terminal_) {
        draw_bar(now, true);
        return;
    }
    print_line(plain_line(fmt::format("done in {}", format_duration(now - start_s_))));
}

}  // namespace creepdem
