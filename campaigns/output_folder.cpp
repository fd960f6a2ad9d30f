#include "output_folder.h"

#include <linux/magic.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string_view>
#include <vector>

#include "input_error.h"
#include "text.h"

namespace isbs {
namespace {

namespace fs = std::filesystem;

/// The files a campaign folder holds, written by: isbs run (checkpoint.bin, renamed to
/// records.bin when finished; shard.json for a shard), merge (records.bin.partial,
/// renamed to records.bin) and reports/campaign_files.cpp (the rest).
constexpr std::string_view kPartialRecords = "records.bin.partial";
constexpr std::string_view kOutputFiles[] = {"checkpoint.bin", "records.bin", kPartialRecords, "shard.json",
                                             "runs.csv",       "summary.json", "report.html",  "junit.xml",
                                             "cutsets.csv",    "fault_trees.xml"};

bool is_output_file(std::string_view name) {
    return std::find(std::begin(kOutputFiles), std::end(kOutputFiles), name) != std::end(kOutputFiles);
}

/// NAME.tmp.PID of an output file NAME (new_file.h's temporary_name).
bool is_temporary(std::string_view name) {
    const auto at = name.rfind(".tmp.");
    if (at == std::string_view::npos || !is_output_file(name.substr(0, at))) return false;
    const std::string_view pid = name.substr(at + 5);
    return !pid.empty() && std::all_of(pid.begin(), pid.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// shard-K-of-N: the default folder of shard K/N inside its campaign's
/// (reports/campaign_run.h, default_campaign_folder).
bool is_shard_folder(const std::string& name) {
    static const std::regex pattern("shard-[0-9]+-of-[0-9]+");
    return std::regex_match(name, pattern);
}

/// The pseudo file systems of Linux: their files are the kernel's, not a place for outputs.
struct PseudoFileSystem {
    decltype(statfs::f_type) type;
    const char* name;
};
constexpr PseudoFileSystem kPseudoFileSystems[] = {
    {PROC_SUPER_MAGIC, "proc"},      {SYSFS_MAGIC, "sysfs"},        {CGROUP_SUPER_MAGIC, "cgroup"},
    {CGROUP2_SUPER_MAGIC, "cgroup2"}, {DEBUGFS_MAGIC, "debugfs"},    {TRACEFS_MAGIC, "tracefs"},
    {SECURITYFS_MAGIC, "securityfs"}, {SELINUX_MAGIC, "selinuxfs"},  {SMACK_MAGIC, "smackfs"},
    {BPF_FS_MAGIC, "bpf"},            {PSTOREFS_MAGIC, "pstore"},    {EFIVARFS_MAGIC, "efivarfs"},
    {DEVPTS_SUPER_MAGIC, "devpts"},   {BINFMTFS_MAGIC, "binfmt_misc"}, {NSFS_MAGIC, "nsfs"},
};

std::string reason(int error) { return std::strerror(error); }

/// The folder and the option that named it (`isbs report DIR` names it without one).
InputLocation location(const std::string& folder, OutputFolderUse use) {
    return {folder, 0, use == OutputFolderUse::report ? "" : "--out"};
}

/// `path` without trailing slashes ("/" stays): lstat("link/") would follow the link.
std::string without_trailing_slashes(std::string path) {
    while (path.size() > 1 && path.back() == '/') path.pop_back();
    return path;
}

void check_name_lengths(const std::string& path, const InputLocation& where) {
    for (const auto& component : fs::path(path))
        if (component.native().size() > NAME_MAX)
            throw InputError(where, "cannot create the output folder: " + reason(ENAMETOOLONG) + " (a name longer than " +
                                        std::to_string(NAME_MAX) + " bytes)");
}

void check_file_system(const std::string& path, const InputLocation& where) {
    struct statfs system {};
    if (::statfs(path.c_str(), &system) != 0) return;
    for (const PseudoFileSystem& pseudo : kPseudoFileSystems)
        if (system.f_type == pseudo.type)
            throw InputError(where, std::string("on a pseudo file system (") + pseudo.name +
                                        "): not a place for files (choose a folder on a disk)");
}

[[noreturn]] void refuse_link(const std::string& path, const InputLocation& where) {
    std::error_code error;
    fs::path resolved = fs::canonical(path, error);
    if (error) resolved = fs::read_symlink(path, error);
    throw InputError(where, "a symbolic link (to " + resolved.string() +
                                "): isbs writes through no link; pass the resolved path: " +
                                (where.key.empty() ? "" : where.key + " ") + resolved.string());
}

void check_only_outputs(const std::string& path, const InputLocation& where) {
    std::vector<std::string> foreign;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(path, error)) {
        const std::string name = entry.path().filename().string();
        const bool folder = entry.is_directory(error) && !entry.is_symlink(error);
        if (folder ? !is_shard_folder(name) : !is_output_file(name) && !is_temporary(name)) foreign.push_back(name);
    }
    if (foreign.empty()) return;
    std::sort(foreign.begin(), foreign.end());
    constexpr std::size_t kNamed = 3;
    const bool more = foreign.size() > kNamed;
    foreign.resize(std::min(foreign.size(), kNamed));
    throw InputError(where, "holds files isbs did not write (" + join(foreign, ", ") + (more ? ", …" : "") +
                                "): choose a new or empty folder, or remove them (--resume continues a campaign "
                                "from the folder's checkpoint)");
}

/// Removes the temporaries of output names and the partial merged records in `folder`.
void remove_stale_outputs(const std::string& folder) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        if (is_temporary(name) || name == kPartialRecords) fs::remove(entry.path(), error);
    }
}

/// The nearest folder above `path` that exists (where `path` will be created).
std::string existing_parent(const std::string& path, const InputLocation& where) {
    fs::path at = fs::path(path).parent_path();
    while (true) {
        const std::string text = at.empty() ? "." : at.string();
        struct stat entry {};
        if (::stat(text.c_str(), &entry) == 0) {
            if (!S_ISDIR(entry.st_mode))
                throw InputError(where, "cannot create the output folder: " + reason(ENOTDIR) + " (" + text +
                                            " is a file in the way)");
            return text;
        }
        if (errno != ENOENT) throw InputError(where, "cannot create the output folder: " + reason(errno));
        at = at.parent_path();
    }
}

}  // namespace

void check_output_folder(const std::string& folder, OutputFolderUse use) {
    const InputLocation where = location(folder, use);
    const std::string path = without_trailing_slashes(folder);
    check_name_lengths(path, where);
    struct stat entry {};
    if (::lstat(path.c_str(), &entry) != 0) {
        if (errno != ENOENT) throw InputError(where, "cannot create the output folder: " + reason(errno));
        const std::string parent = existing_parent(path, where);
        check_file_system(parent, where);
        if (::access(parent.c_str(), W_OK | X_OK) != 0)
            throw InputError(where, "cannot create the output folder: " + reason(errno));
        return;
    }
    if (S_ISLNK(entry.st_mode)) refuse_link(path, where);
    if (!S_ISDIR(entry.st_mode)) throw InputError(where, "not a folder (a file is in the way)");
    check_file_system(path, where);
    if (::access(path.c_str(), W_OK | X_OK) != 0)
        throw InputError(where, "cannot write into the output folder: " + reason(errno));
    if (use == OutputFolderUse::fresh) check_only_outputs(path, where);
}

void prepare_output_folder(const std::string& folder, OutputFolderUse use) {
    check_output_folder(folder, use);
    std::error_code error, exists;
    fs::create_directories(folder, error);
    // Another process (an MPI rank) may create it at the same moment: what counts is that it exists.
    if (error && !fs::is_directory(folder, exists))
        throw InputError(location(folder, use), "cannot create the output folder: " + error.message());
    remove_stale_outputs(folder);
}

}  // namespace isbs
