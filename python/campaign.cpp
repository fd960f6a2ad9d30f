// isbs.run_campaign: `isbs run FILE` in this process (reports/campaign_run.h, the same
// entry point), returning its summary.

#include <fstream>

#include "arguments.h"
#include "bindings.h"
#include "campaign_file.h"
#include "campaign_run.h"
#include "input_error.h"
#include "interrupt.h"
#include "json_object.h"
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

py::object run_campaign_file(const py::object& path_object, const py::object& out_object,
                             const py::object& threads, const py::object& resume_flag) {
    CampaignRunOptions run;
    run.threads = thread_count(threads);
    const std::string path = path_argument(path_object, "path");
    const std::optional<std::string> out = optional_path_argument(out_object, "out");
    run.resume = flag_argument(resume_flag, "resume");
    run.build = {ISBS_VERSION, ISBS_GIT_COMMIT};
    const InterruptScope interrupt;
    run.interrupt = interrupt.flag();
    std::optional<Campaign> campaign;  // outlives the result, whose statistics point into it
    std::string folder;
    CampaignRunResult result;
    {
        const py::gil_scoped_release release;
        campaign = load_campaign(path);
        folder = out.value_or(default_campaign_folder(*campaign, std::nullopt));
        result = run_campaign_into(*campaign, folder, run);
    }
    if (result.started_afresh &&
        PyErr_WarnEx(PyExc_UserWarning, ("no checkpoint in " + folder + ": started the campaign afresh").c_str(), 1) != 0)
        throw py::error_already_set();
    if (result.end == CampaignRunEnd::interrupted)
        interrupt.raise_if_interrupted(
            campaign->in_mode<SubsetSettings>()
                ? "interrupted; a subset campaign keeps no checkpoint (each level grows from the last): run it again"
                : "interrupted; the finished runs are kept in " + folder +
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
dict (a subset campaign, mode = "subset": summary.json, report.html and junit.xml,
and no resume); its 'criteria' say whether each holds (`isbs run` exits 1 when one fails, this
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
