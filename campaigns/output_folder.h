#pragma once
// Where a campaign's outputs may go, checked before any work starts (`isbs run`,
// `merge`, `report`, `isbs.run_campaign`); InputError naming the folder and the reason
// otherwise, with nothing written:
// - a folder, or a path where one can be created (every component at most 255 bytes,
//   no file in the way, writable); a bad path is bad input (exit 2), never a failure at
//   run time;
// - not a symbolic link itself (isbs writes through no link: the message names the
//   resolved path to pass instead); its parents are followed as the system does;
// - on a file system for files, not a pseudo one (/proc, /sys, cgroup, debugfs …);
// - for a fresh run or merge, an existing folder holds only the names isbs writes there
//   (below): a re-run replaces its own outputs, and never writes beside someone
//   else's files.

#include <string>

namespace isbs {

/// What the command does with the folder: which existing contents it accepts.
enum class OutputFolderUse {
    fresh,   ///< a fresh run or merge: only isbs's own outputs (is_output_name) may be there
    resume,  ///< a resume from the folder's checkpoint: the folder is that campaign's own
    report,  ///< `isbs report DIR`: a finished campaign's folder, its report files rewritten
};

/// Checks `folder` for `use` as above; creates nothing. The names isbs writes into a
/// campaign folder: its outputs (checkpoint.bin, records.bin, shard.json, runs.csv,
/// summary.json, report.html, junit.xml, cutsets.csv, fault_trees.xml), their
/// temporaries (NAME.tmp.PID), merge's records.bin.partial, and the default folders of
/// a campaign's shards (shard-K-of-N).
void check_output_folder(const std::string& folder, OutputFolderUse use);

/// check_output_folder, then creates `folder` (and its parents) and removes what a killed
/// isbs left in it: the temporaries of its output names and records.bin.partial, never
/// another file.
void prepare_output_folder(const std::string& folder, OutputFolderUse use = OutputFolderUse::fresh);

}  // namespace isbs
