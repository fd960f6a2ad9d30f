#pragma once
// Every file isbs writes is a new file of its own, never one reached through a
// symbolic link: it is created with O_CREAT | O_EXCL | O_NOFOLLOW under a name only
// isbs uses (a temporary's, NAME.tmp.PID), and put in place by rename(2), which
// replaces the entry at the target's name — a planted link included — rather than
// what that entry points to. AtomicFile (summaries, reports, traces), the checkpoint,
// merged records and plan's timing sample are all created here.

#include <string>

namespace isbs {

/// NAME.tmp.PID: this process's temporary name for `path`.
std::string temporary_name(const std::string& path);

/// A new empty file at `path` (mode 0644), its descriptor open for reading and writing.
/// Whatever entry had the name (a temporary a killed process left, a planted link) is
/// unlinked first, never followed; one planted after that makes the creation fail.
/// InputError naming `target` (the file `path` is the temporary of) for a bad path (no
/// such folder, no permission, a name too long, a file in the way), IoError for a
/// failure of the machine (disk full, I/O error).
int create_new_file(const std::string& path, const std::string& target);

/// Renames `from` (a file of isbs's own) over `to`, replacing the entry at `to` — a link
/// included, never followed. Errors as create_new_file's, naming `to`.
void rename_into_place(const std::string& from, const std::string& to);

/// A new empty file that takes the place of whatever entry `path` names: created as its
/// temporary_name by create_new_file and renamed over `path` at once. Its descriptor.
int create_replacing(const std::string& path);

}  // namespace isbs
