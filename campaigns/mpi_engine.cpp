#include "mpi_engine.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "block_records.h"
#include "record_reader.h"

namespace isbs {
namespace {

constexpr int kTagRequest = 1;  ///< worker → 0: ready (payload: the hash of the campaign it read)
constexpr int kTagWork = 2;     ///< 0 → worker: progress units [begin, end) (payload: two longs)
constexpr int kTagStop = 3;     ///< 0 → worker: no more work
constexpr int kTagResult = 4;   ///< worker → 0: the block's records, stratum by stratum
constexpr int kTagFailure = 5;  ///< worker → 0: it failed (payload: the message); it asks for nothing more

constexpr long kBlockRuns = 16;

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

/// Receives the text message `status` announces (probed).
std::string receive_text(const MPI_Status& status, int tag) {
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return text;
}

void work_blocks(const Campaign& campaign, int threads, int lane_width);

/// A worker: runs blocks until told to stop; a failure goes to rank 0 as a message
/// (rank 0 then stops the campaign and reports it), never left for rank 0 to wait on.
void work(const Campaign& campaign, int threads, int lane_width) {
    try {
        work_blocks(campaign, threads, lane_width);
    } catch (const std::exception& error) {
        const std::string message = "rank " + std::to_string(mpi_rank()) + ": " + error.what();
        MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagFailure, MPI_COMM_WORLD);
    }
}

void work_blocks(const Campaign& campaign, int threads, int lane_width) {
    const RecordChecker checker(campaign);
    for (;;) {
        MPI_Send(campaign.file_hash.data(), static_cast<int>(campaign.file_hash.size()), MPI_CHAR, 0, kTagRequest,
                 MPI_COMM_WORLD);
        long range[2];
        MPI_Status status;
        MPI_Recv(range, 2, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        if (status.MPI_TAG == kTagStop) break;
        BlockRecords block(checker.layout(), range[0], range[1], checker.codec().length());
        EngineOptions options;
        options.threads = threads;
        options.lane_width = lane_width;
        options.run_begin = range[0];
        options.run_end = range[1];
        run_campaign(campaign, block, options);
        MPI_Send(range, 2, MPI_LONG, 0, kTagResult, MPI_COMM_WORLD);
        MPI_Send(block.buffer().data(), static_cast<int>(block.buffer().size()), MPI_DOUBLE, 0, kTagResult,
                 MPI_COMM_WORLD);
    }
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
            const std::string message = receive_text(status, kTagFailure);
            if (failure.empty()) failure = message;
            ++stopped;  // it asks for nothing more; the others are stopped at their next request
            continue;
        }
        if (status.MPI_TAG == kTagResult) {
            long range[2];
            MPI_Recv(range, 2, MPI_LONG, worker, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            BlockRecords block(checker.layout(), range[0], range[1], record_length);
            MPI_Recv(block.buffer().data(), static_cast<int>(block.buffer().size()), MPI_DOUBLE, worker, kTagResult,
                     MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            std::size_t at = 0;
            for (const auto& [first, count] : block.ranges()) {
                checkpoint.write(first, block.buffer().subspan(at, count * record_length));
                at += count * record_length;
            }
            continue;
        }
        const std::string worker_hash = receive_text(status, kTagRequest);
        if (worker_hash != campaign.file_hash && failure.empty())
            failure = "rank " + std::to_string(worker) + " read a different campaign (hash " + worker_hash +
                      ", rank 0's is " + campaign.file_hash + "): every rank must read the same file";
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

EngineResult run_campaign_mpi(const Campaign& campaign, Checkpoint* checkpoint, int threads, int lane_width,
                              const std::atomic<bool>* interrupt) {
    if (mpi_rank() != 0) {
        work(campaign, threads, lane_width);
        return {};
    }
    return coordinate(campaign, *checkpoint, interrupt);
}

}  // namespace isbs
