#pragma once
// The rule every tool writes an output by (lsc, lsrender, lsfield, the live window): an output is
// written to a temporary file beside it, then renamed onto it, so an interrupted or failed write
// never leaves a partial file; and only where there is nothing yet or a regular file. Renaming
// onto a device node, a FIFO or a symlink would replace the node or the link itself (on one
// machine `lsc -o /dev/null` turned /dev/null into a regular file), so those are refused, and a
// symlink is followed: the file it names is the one replaced.
#include <filesystem>
#include <string>
#include <string_view>

namespace lightshop::input {

// The file an output written at `path` replaces: `path` itself, or for a symlink the file it
// names, followed to the end (the link stays, and names the new file). One rule for every tool.
std::filesystem::path output_destination(const std::filesystem::path& path);

// "" when an output may be written at `path`; otherwise why not, in words ("is a FIFO, not a
// regular file; an output can only replace a regular file"). Refused: a folder, a FIFO, a
// device, a socket (also as what a symlink names), a symlink that names nothing or loops, and a
// name too long for its temporary sibling. Never throws.
std::string output_problem(const std::filesystem::path& path);

// The temporary file beside `path` an output is written to before the rename:
// `.STEM.tmp.HOST.PID.EXT`. Hidden; host and process in the name, since tasks on several machines
// may write one shared folder at once and each must rename only its own file; the extension
// kept, since image writers choose the format by it.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Writes `bytes` to a new or emptied file at `path` (a temporary file the caller renames, never
// followed if a symlink sits there): "" on success, else why not in the system's words ("No
// space left on device"). The close is checked too, where some file systems report a full disk.
std::string write_bytes(const std::filesystem::path& path, std::string_view bytes);

// Writes `bytes` to output_destination(`path`) by the rule above: "" on success, else why not, with nothing
// left behind (no temporary file, `path` as it was).
std::string write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace lightshop::input
