#pragma once
// Reading whole files with errors a user can act on, and the one function
// every writer of the program saves through. What a save does depends on
// what the target is (docs/reliability.md, "What a save does to its target"):
// - a regular file, or nothing yet: written atomically — a temporary file
//   beside it, flushed to disk, renamed over it — so a crash or a full disk
//   leaves either the old file or the complete new one, never a torn file;
//   the replaced file's permission bits (and, where allowed, its owner) are
//   kept;
// - a symbolic link to a regular file: the link's final target is replaced
//   atomically, in the target's own folder, and the link is kept;
// - a character device, FIFO or socket (/dev/null, a named pipe, a terminal,
//   /dev/stdout or /proc/self/fd/N on a pipe): written directly, in order,
//   with no temporary file and no rename;
// - a directory, a block device, a dangling link: refused, naming it.

#include <filesystem>
#include <string>
#include <string_view>

namespace toile {

/// The whole content of a regular file; throws InputError naming the path
/// when it is missing, not a regular file, or unreadable.
std::string read_file(const std::string& path);

/// Writes `bytes` (text or binary) to `path` as the header above says.
/// Before an atomic save it removes the temporary files that earlier saves
/// into the same folder left behind when their process died. Throws
/// OutputError naming the path.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

/// The path the command line writes for an output given as "-":
/// write_file_atomically writes it to the process's standard output.
inline constexpr std::string_view kStandardOutputPath = "/dev/stdout";

/// Whether `name` is the name of a temporary file that write_file_atomically
/// makes while it saves (".<target>.tmp-…").
bool is_save_temp_name(std::string_view name);

}  // namespace toile
