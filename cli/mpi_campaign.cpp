#include "mpi_campaign.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "record_reader.h"
#include "run_record.h"
#include "strata.h"

namespace isbs::cli {
namespace {

constexpr int kTagRequest = 1;  ///< worker → 0: ready (payload: nothing)
constexpr int kTagWork = 2;     ///< 0 → worker: progress units [begin, end) (payload: two longs)
constexpr int kTagStop = 3;     ///< 0 → worker: no more work
constexpr int kTagResult = 4;   ///< worker → 0: the block's records, stratum by stratum
constexpr int kTagFailure = 5;  ///< worker → 0: it failed (payload: the message); it asks for nothing more

constexpr long kBlockRuns = 16;

/// The records of units [begin, end), stratum by stratum (each stratum's runs are
/// consecutive slots): (first slot, slot count) per stratum, and their doubles in all.
std::vector<std::pair<std::size_t, std::size_t>> block_slots(const RecordLayout& layout, long begin, long end,
                                                             std::size_t& doubles, std::size_t length) {
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    doubles = 0;
    for (int s = 0; s < layout.strata(); ++s) {
        const long first = layout.runs_within(s, begin);
        const auto count = static_cast<std::size_t>(layout.runs_within(s, end) - first) * layout.configurations();
        ranges.emplace_back(layout.slot(s, first, 0), count);
        doubles += count * length;
    }
    return ranges;
}

/// True when every record of units [begin, end) is already in the checkpoint.
bool block_finished(const RecordChecker& checker, const Checkpoint& checkpoint, long begin, long end) {
    const RecordLayout& layout = checker.layout();
    std::vector<double> slot(checker.codec().length());
    RunRecord scratch;
    for (int s = 0; s < layout.strata(); ++s)
        for (long run = layout.runs_within(s, begin); run < layout.runs_within(s, end); ++run)
            for (std::size_t c = 0; c < layout.configurations(); ++c) {
                checkpoint.read(layout.slot(s, run, static_cast<int>(c)), slot);
                if (!checker.read(slot, {checkpoint.path(), s, run, static_cast<int>(c)}, scratch)) return false;
            }
    return true;
}

void work_blocks(const Campaign& campaign, const std::string& scratch_dir, int threads, int lane_width);

/// A worker: runs blocks until told to stop; a failure goes to rank 0 as a message
/// (rank 0 then stops the campaign and reports it), never left for rank 0 to wait on.
void work(const Campaign& campaign, const std::string& scratch_dir, int threads, int lane_width) {
    try {
        work_blocks(campaign, scratch_dir, threads, lane_width);
    } catch (const std::exception& error) {
        const std::string message = "rank " + std::to_string(mpi_rank()) + ": " + error.what();
        MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagFailure, MPI_COMM_WORLD);
    }
}

void work_blocks(const Campaign& campaign, const std::string& scratch_dir, int threads, int lane_width) {
    const RecordChecker checker(campaign);
    const RecordLayout& layout = checker.layout();
    const std::size_t length = checker.codec().length();
    const std::string path = scratch_dir + "/rank-" + std::to_string(mpi_rank()) + ".bin";
    for (;;) {
        MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagRequest, MPI_COMM_WORLD);
        long range[2];
        MPI_Status status;
        MPI_Recv(range, 2, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        if (status.MPI_TAG == kTagStop) break;
        Checkpoint local(path, campaign.file_hash, length, layout.slots(), false);
        EngineOptions options;
        options.threads = threads;
        options.lane_width = lane_width;
        options.run_begin = range[0];
        options.run_end = range[1];
        run_campaign(campaign, local, options);
        std::size_t doubles = 0;
        std::vector<double> records;
        const auto ranges = block_slots(layout, range[0], range[1], doubles, length);
        records.resize(doubles);
        std::size_t at = 0;
        for (const auto& [first, count] : ranges) {
            local.read_many(first, count, std::span(records).subspan(at, count * length));
            at += count * length;
        }
        MPI_Send(range, 2, MPI_LONG, 0, kTagResult, MPI_COMM_WORLD);
        MPI_Send(records.data(), static_cast<int>(records.size()), MPI_DOUBLE, 0, kTagResult, MPI_COMM_WORLD);
    }
    std::filesystem::remove(path);
}

EngineResult coordinate(const Campaign& campaign, Checkpoint& checkpoint, const std::atomic<bool>* interrupt) {
    const auto start = std::chrono::steady_clock::now();
    const RecordChecker checker(campaign);
    const std::size_t record_length = checker.codec().length();
    std::vector<std::pair<long, long>> blocks;
    for (long begin = 0; begin < campaign.runs; begin += kBlockRuns) {
        const long end = std::min(begin + kBlockRuns, campaign.runs);
        if (!block_finished(checker, checkpoint, begin, end)) blocks.emplace_back(begin, end);
    }
    std::size_t next = 0;
    int stopped = 0;
    std::string failure;  ///< the first worker failure
    const int workers = mpi_size() - 1;
    EngineResult result;
    while (stopped < workers) {
        MPI_Status status;
        MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        const int worker = status.MPI_SOURCE;
        if (status.MPI_TAG == kTagFailure) {
            int length = 0;
            MPI_Get_count(&status, MPI_CHAR, &length);
            std::string message(static_cast<std::size_t>(length), '\0');
            MPI_Recv(message.data(), length, MPI_CHAR, worker, kTagFailure, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (failure.empty()) failure = message;
            ++stopped;  // it asks for nothing more; the others are stopped at their next request
            continue;
        }
        if (status.MPI_TAG == kTagResult) {
            long range[2];
            MPI_Recv(range, 2, MPI_LONG, worker, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            std::size_t doubles = 0;
            const auto ranges = block_slots(checker.layout(), range[0], range[1], doubles, record_length);
            std::vector<double> records(doubles);
            MPI_Recv(records.data(), static_cast<int>(records.size()), MPI_DOUBLE, worker, kTagResult, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
            std::size_t at = 0;
            for (const auto& [first, count] : ranges) {
                checkpoint.write(first, std::span(records).subspan(at, count * record_length));
                at += count * record_length;
            }
            continue;
        }
        MPI_Recv(nullptr, 0, MPI_BYTE, worker, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const bool interrupted = interrupt && interrupt->load();
        if (next < blocks.size() && !interrupted && failure.empty()) {
            long range[2] = {blocks[next].first, blocks[next].second};
            ++next;
            MPI_Send(range, 2, MPI_LONG, worker, kTagWork, MPI_COMM_WORLD);
        } else {
            MPI_Send(nullptr, 0, MPI_LONG, worker, kTagStop, MPI_COMM_WORLD);
            ++stopped;
        }
    }
    if (!failure.empty()) throw std::runtime_error("a worker failed, the campaign stopped (finished runs are kept): " + failure);
    result.interrupted = next < blocks.size();
    result.runs_done = result.interrupted ? 0 : campaign.runs;
    result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace

bool launched_by_mpi() {
    // Open MPI's mpirun, a PMIx launcher (srun --mpi=pmix, prterun), MPICH/Hydra or Slurm's PMI.
    for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(variable)) return true;
    return false;
}

MpiSession::MpiSession(int& argc, char**& argv) : initialised_(launched_by_mpi()) {
    if (initialised_) MPI_Init(&argc, &argv);
}
MpiSession::~MpiSession() {
    if (initialised_) MPI_Finalize();
}

namespace {
bool mpi_running() {
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    return initialised && !finalised;
}
}  // namespace

int mpi_rank() {
    int rank = 0;
    if (mpi_running()) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    return rank;
}

int mpi_size() {
    int size = 1;
    if (mpi_running()) MPI_Comm_size(MPI_COMM_WORLD, &size);
    return size;
}

EngineResult run_campaign_mpi(const Campaign& campaign, Checkpoint* checkpoint, const std::string& scratch_dir,
                              int threads, int lane_width, const std::atomic<bool>* interrupt) {
    if (mpi_rank() != 0) {
        work(campaign, scratch_dir, threads, lane_width);
        return {};
    }
    return coordinate(campaign, *checkpoint, interrupt);
}

}  // namespace isbs::cli
