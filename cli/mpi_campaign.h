#pragma once
// `mpirun -np N isbs run FILE`: rank 0 hands out blocks of runs to the other ranks
// as they ask (dynamic), receives each finished block's records and writes them to
// the campaign's checkpoint at their slots, then writes the outputs exactly as a
// single process would. Workers run their blocks with the ordinary engine and their
// own OpenMP threads. Interrupting rank 0 stops handing out blocks; the blocks in
// flight are received and kept, and `--resume` continues.

#include <atomic>
#include <string>

#include "campaign.h"
#include "checkpoint.h"
#include "engine.h"

namespace isbs::cli {

/// True when an MPI launcher (mpirun, srun with PMI/PMIx) started this process.
bool launched_by_mpi();

/// Initialises MPI for the process's lifetime, but only when an MPI launcher started
/// the process: every other command starts at once and never starts an MPI daemon.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

private:
    bool initialised_;
};

int mpi_rank();  ///< 0 without MPI
int mpi_size();  ///< 1 without MPI

/// On rank 0: distributes the missing blocks and gathers their records into
/// `checkpoint`; on the other ranks: works until told to stop (their result is
/// meaningless). `interrupt` is rank 0's Ctrl-C flag.
EngineResult run_campaign_mpi(const Campaign& campaign, Checkpoint* checkpoint, const std::string& scratch_dir,
                              int threads, int lane_width, const std::atomic<bool>* interrupt);

}  // namespace isbs::cli
