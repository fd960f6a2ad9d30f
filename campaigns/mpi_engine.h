#pragma once
// The MPI engine (`mpirun -np N isbs run FILE`), built as isbs::campaigns_mpi when
// Open MPI is found: rank 0 hands out blocks of progress units to the other ranks as
// they ask (dynamic), receives each finished block's records and writes them to the
// campaign's checkpoint at their slots, so its outputs are exactly a single process's.
// Workers run their blocks with the ordinary engine and their own OpenMP threads into
// memory (block_records.h) and send that buffer. Interrupting rank 0 stops handing out
// blocks; the blocks in flight are received and kept, and `--resume` continues.

#include <atomic>

#include "campaign.h"
#include "checkpoint.h"
#include "engine.h"

namespace isbs {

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
EngineResult run_campaign_mpi(const Campaign& campaign, Checkpoint* checkpoint, int threads, int lane_width,
                              const std::atomic<bool>* interrupt);

}  // namespace isbs
