#pragma once
// Atomic output files: content goes to "<path>.tmp-<pid>", is flushed to the disk (fsync), and is renamed
// over <path> only when it is complete, the folder's entry synced too; so neither a killed run nor a
// power loss leaves a truncated CSV, JSON or picture behind. A temporary file left by a process that
// was killed mid-write is removed the next time a command of this program prepares that folder.

#include <filesystem>
#include <string_view>

namespace creepdem {

/// Writes `content` to `path` atomically (temp file in the same directory, fsync, rename, fsync of the
/// directory). Creates missing parent directories. Throws InputError naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Temporary sibling path for a file that another program (gnuplot, cairo) writes before we
/// rename it into place with commit_temp_file().
std::filesystem::path temp_path_for(const std::filesystem::path& path);
void commit_temp_file(const std::filesystem::path& temp, const std::filesystem::path& path);

/// Creates `dir` (and parents) or throws InputError saying why it cannot.
void ensure_directory(const std::filesystem::path& dir);

/// ensure_directory, then removes the temporary files ("<name>.tmp-<pid>") in `dir` whose process no
/// longer runs: what a kill during a write left behind. For the folder a command writes its outputs to.
/// The pid is looked up on this machine: a folder must not be written from two machines at once (a
/// sweep gives each point's folder to one rank, and its root is prepared before any rank starts).
void prepare_output_directory(const std::filesystem::path& dir);

}  // namespace creepdem
