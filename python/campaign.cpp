// isbs.run_campaign: `isbs run FILE` in this process, returning its summary.

#include <fstream>

#include "arguments.h"
#include "atomic_file.h"
#include "bindings.h"
#include "campaign_file.h"
#include "campaign_files.h"
#include "campaign_folder.h"
#include "engine.h"
#include "input_error.h"
#include "interrupt.h"
#include "json_object.h"
#include "provenance.h"
#include "stopping_rule.h"
#include "threads.h"
#include "version.h"

namespace isbs::python {

namespace py = pybind11;

namespace {

/// summary.json of the finished campaign in `out`.
nlohmann::ordered_json read_summary(const std::string& out) {
    const std::string path = out + "/summary.json";
    std::ifstream file(path);
    if (!file) throw io_error("read", path);
    return nlohmann::ordered_json::parse(file);
}

/// How run_into ended.
struct CampaignEnd {
    bool interrupted = false;     ///< the finished runs stay in the checkpoint
    bool started_afresh = false;  ///< resume found no checkpoint
};

/// Runs the campaign's missing runs into `out` and writes its files. Needs no GIL.
CampaignEnd run_into(const Campaign& campaign, const std::string& out, int threads, bool resume,
                     const std::atomic<bool>* interrupt) {
    const CampaignCheckpoint opened = open_campaign_checkpoint(campaign, out, resume, false);
    if (!opened.checkpoint) return {};  // finished before: nothing to resume
    const std::unique_ptr<Checkpoint>& checkpoint = opened.checkpoint;
    EngineOptions engine;
    engine.threads = threads;
    engine.interrupt = interrupt;
    engine.stop_after_block = stopping_rule(campaign, *checkpoint);
    const std::string started_utc = utc_now();
    const EngineResult result = run_campaign(campaign, *checkpoint, engine);
    if (result.interrupted) return {true, opened.started_afresh};
    write_campaign_files(out, campaign, *checkpoint, result.runs_done,
                         make_provenance(ISBS_VERSION, ISBS_GIT_COMMIT, threads, started_utc, result.wall_time_s,
                                         result.stopped_early));
    // The finished records stay for `isbs report`; the checkpoint name means "unfinished".
    sync_rename(checkpoint->path(), out + "/records.bin");
    return {false, opened.started_afresh};
}

py::object run_campaign_file(const py::object& path_object, const py::object& out_object,
                             const py::object& threads, const py::object& resume_flag) {
    const int thread_total = thread_count(threads);
    const std::string path = path_argument(path_object, "path");
    const std::optional<std::string> out = optional_path_argument(out_object, "out");
    const bool resume = flag_argument(resume_flag, "resume");
    const InterruptScope interrupt;
    std::string folder;
    CampaignEnd end;
    {
        const py::gil_scoped_release release;
        const Campaign campaign = load_campaign(path);
        require_recorded_runs(campaign, "isbs.run_campaign");
        folder = out.value_or("out/" + campaign.name);
        end = run_into(campaign, folder, thread_total, resume, interrupt.flag());
    }
    if (end.started_afresh &&
        PyErr_WarnEx(PyExc_UserWarning, ("no checkpoint in " + folder + ": started the campaign afresh").c_str(), 1) != 0)
        throw py::error_already_set();
    if (end.interrupted)
        interrupt.raise_if_interrupted("interrupted; the finished runs are kept in " + folder +
                                       "/checkpoint.bin: continue with run_campaign(..., resume=True)");
    return to_python(read_summary(folder));
}

}  // namespace

void bind_campaign(py::module_& module) {
    module.def("run_campaign", &run_campaign_file, py::arg("path"), py::arg("out") = py::none(),
               py::arg("threads") = py::none(), py::arg("resume") = false,
               R"doc(Runs a campaign file, as `isbs run PATH [--out OUT] [--threads N] [--resume]` does.

Writes runs.csv, summary.json, report.html, junit.xml, cutsets.csv, fault_trees.xml
and records.bin into `out` (None: out/<campaign name>/) and returns summary.json as a
dict; its 'criteria' say whether each holds (`isbs run` exits 1 when one fails, this
returns all the same). The outputs are the same bytes as `isbs run` writes, outside
'provenance'. path and out: a str or an os.PathLike (pathlib.Path). threads: 1 to
1024, None for every core. resume: continue an interrupted campaign from its
checkpoint (a finished folder returns its summary; a folder without a checkpoint
starts afresh, with a UserWarning). `out` is refused (ValueError) as `isbs run`
refuses it: a symbolic link, a pseudo file system, or, unless resumed, a folder
holding files isbs did not write. Ctrl-C stops it with
KeyboardInterrupt, the finished runs kept. Bad input raises ValueError with the
command line's message (file, line, key), an argument of the wrong type TypeError
naming it.)doc");
}

}  // namespace isbs::python
