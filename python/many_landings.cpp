#include "many_landings.h"

#include <algorithm>
#include <limits>

#include "batch_landing.h"
#include "input_error.h"
#include "landing_batch.h"

namespace isbs::python {
namespace {

/// What every thread shares: the run, the rows, where the outputs go, the next row.
struct RowsJob {
    const RunSpec& spec;
    const LandingRows& rows;
    std::span<const ResultField* const> outputs;
    double* out;
    double period_s;
    const std::atomic<bool>* interrupt;
    bool hooked;  ///< the landings need the run's fault injector (needs_injector)
    std::atomic<long> next_row{0};
};

/// False when the run's fault injector can change no output asked for: without faults
/// in the configuration without a backup source it changes nothing in the landing,
/// and only reports when its supply monitor would have tripped. The landing is then
/// the plain landing of `isbs bench`, the same bits, without the hooks' cost per tick
/// (7 % of a landing's time, measured).
bool needs_injector(const RunSpec& spec, std::span<const ResultField* const> outputs) {
    if (!spec.faults.empty() || spec.configuration != Configuration::isbs) return true;
    return std::any_of(outputs.begin(), outputs.end(),
                       [](const ResultField* field) { return field->name == "monitor_trip_time_s"; });
}

/// One thread's landings: each lane takes the next row not yet taken, sets the row's
/// values in its own copy of the run's plant, and writes the landing's outputs to the
/// row's place.
class RowQueue final : public LandingQueue {
public:
    RowQueue(RowsJob& job, int width) : job_(job), lanes_(static_cast<std::size_t>(width)) {
        for (Lane& lane : lanes_) lane.spec = job.spec;
    }

    bool next(int lane, QueuedLanding& landing) override {
        if (job_.interrupt && job_.interrupt->load()) return false;
        const long row = job_.next_row.fetch_add(1);
        if (row >= job_.rows.rows) return false;
        Lane& slot = lanes_[static_cast<std::size_t>(lane)];
        slot.row = row;
        slot.spec.plant = job_.spec.plant;
        for (std::size_t k = 0; k < job_.rows.keys.size(); ++k)
            job_.rows.keys[k]->field(slot.spec.plant) = job_.rows.at(row, k);
        slot.run.start(slot.spec, job_.spec.configuration, job_.period_s);
        landing = {&slot.run.plant(), job_.hooked ? slot.run.hooks() : nullptr, &slot.workspace, nullptr};
        return true;
    }

    void finished(int lane, const LandingResult& result) override {
        const Lane& slot = lanes_[static_cast<std::size_t>(lane)];
        record_.landing = result;
        record_.monitor_trip_time_s = slot.run.monitor_trip_time_s();
        double* row_out = job_.out + static_cast<std::ptrdiff_t>(job_.outputs.size()) * slot.row;
        for (std::size_t k = 0; k < job_.outputs.size(); ++k) row_out[k] = job_.outputs[k]->get(record_);
    }

private:
    struct Lane {
        RunSpec spec;         ///< the run with this lane's row in its plant
        RunLanding run;
        LandingWorkspace workspace;
        long row = -1;
    };
    RowsJob& job_;
    std::vector<Lane> lanes_;
    RunRecord record_;  ///< what the result fields read a finished landing from
};

}  // namespace

std::vector<const ParameterInfo*> require_keys(std::span<const std::string> keys) {
    std::vector<const ParameterInfo*> infos;
    for (const std::string& key : keys) {
        const ParameterInfo* info = &require_parameter(key, {});
        if (std::find(infos.begin(), infos.end(), info) != infos.end())
            throw InputError({"", 0, "keys"}, "'" + key + "' given twice");
        infos.push_back(info);
    }
    return infos;
}

std::vector<const ResultField*> require_outputs(std::span<const std::string> names) {
    std::vector<const ResultField*> fields;
    for (const std::string& name : names) {
        const auto all = result_fields();
        const auto field = std::find_if(all.begin(), all.end(), [&](const ResultField& f) { return f.name == name; });
        if (field == all.end()) {
            std::string list;
            for (const ResultField& f : all) list += (list.empty() ? "" : ", ") + std::string(f.name);
            throw InputError({"", 0, "outputs"}, "unknown output '" + name + "' (outputs: " + list + ")");
        }
        fields.push_back(&*field);
    }
    return fields;
}

void check_rows(const LandingRows& rows, const std::atomic<bool>* interrupt) {
    Parameters scratch = default_parameters();
    for (long row = 0; row < rows.rows && !interrupt->load(std::memory_order_relaxed); ++row)
        for (std::size_t k = 0; k < rows.keys.size(); ++k)
            set_parameter(scratch, rows.keys[k]->key, rows.at(row, k),
                          InputLocation{"values[" + std::to_string(row) + "]", 0, ""});
}

void simulate_rows(const RunSpec& spec, const ControllerDesign& design, const IntegratorSettings& settings,
                   const LandingRows& rows, std::span<const ResultField* const> outputs, double* out, int threads,
                   const std::atomic<bool>* interrupt) {
    RowsJob job{spec, rows, outputs, out, design.nominal.controller.period_s, interrupt, needs_injector(spec, outputs)};
    const int width = widest_lane_width();
    run_on_threads(
        threads,
        [&] {
            RowQueue queue(job, width);
            run_landings(width, design, settings, queue);
        },
        [&] { job.next_row = std::numeric_limits<long>::max() / 2; });  // the other threads take no new row
}

}  // namespace isbs::python
