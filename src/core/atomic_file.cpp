#include "core/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include <fmt/format.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "core/error.hpp"

namespace creepdem {

void ensure_directory(const std::filesystem::path& dir) {
    if (dir.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        throw InputError(fmt::format("cannot create output directory '{}': {}", dir.string(),
                                     ec ? ec.message() : "a file of that name exists"));
    }
}

std::filesystem::path temp_path_for(const std::filesystem::path& path) {
    return std::filesystem::path(fmt::format("{}.tmp-{}", path.string(), static_cast<long>(::getpid())));
}

namespace {

// fsync of a file or a directory; false if it could not be opened or synced.
bool sync_path(const std::filesystem::path& path, bool directory) {
    const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0) return false;
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

// The pid of a temporary file of this program ("<name>.tmp-<digits>"), or 0.
long temp_file_pid(const std::string& name) {
    const auto at = name.rfind(".tmp-");
    if (at == std::string::npos || at + 5 == name.size()) return 0;
    long pid = 0;
    for (std::size_t k = at + 5; k < name.size(); ++k) {
        if (name[k] < '0' || name[k] > '9' || pid > 1'000'000'000) return 0;
        pid = pid * 10 + (name[k] - '0');
    }
    return pid;
}

}  // namespace

void commit_temp_file(const std::filesystem::path& temp, const std::filesystem::path& path) {
    sync_path(temp, false);  // the content on the disk before the name points at it
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::filesystem::remove(temp, ec);
        throw InputError(fmt::format("cannot write '{}': rename from temporary file failed", path.string()));
    }
    sync_path(path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path(), true);  // and the rename
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
    ensure_directory(path.parent_path());
    const auto temp = temp_path_for(path);
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(fmt::format("cannot open '{}' for writing", temp.string()));
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.flush();
        if (!out) {
            std::error_code ec;
            std::filesystem::remove(temp, ec);
            throw InputError(fmt::format("cannot write '{}' (disk full?)", path.string()));
        }
    }
    commit_temp_file(temp, path);
}

void prepare_output_directory(const std::filesystem::path& dir) {
    ensure_directory(dir);
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec)) {
        if (!entry.is_regular_file(ec)) continue;
        const long pid = temp_file_pid(entry.path().filename().string());
        if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
        // kill(pid, 0): 0 or EPERM = a process of that pid runs (it may be writing the file now).
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue;
        std::filesystem::remove(entry.path(), ec);
    }
}

}  // namespace creepdem
