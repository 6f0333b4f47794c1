#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tribosph::parallel {

/// The ranks that share one run. A serial communicator (one rank) makes no MPI calls, so every
/// collective below is then a plain copy; `world()` is MPI_COMM_WORLD once an MpiSession has
/// initialised MPI. Collectives must be called by every rank in the same order.
class Communicator {
  public:
    static Communicator serial() { return Communicator(); }
    /// MPI_COMM_WORLD when MPI is initialised (tribosph run under a launcher), else serial.
    static Communicator world();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool is_root() const { return rank_ == 0; }

    /// Element-wise sum over the ranks, in place (the same result on every rank).
    void sum(std::vector<double>& values) const;
    double sum(double value) const;
    std::uint64_t sum(std::uint64_t value) const;
    double max(double value) const;
    double min(double value) const;
    int max(int value) const;
    std::uint64_t min(std::uint64_t value) const;

    /// Every rank's `mine`, concatenated in rank order, on every rank.
    std::vector<double> all_gather(const std::vector<double>& mine) const;
    /// The same, but only the root receives it (other ranks get an empty vector).
    std::vector<double> gather_to_root(const std::vector<double>& mine) const;
    /// All-to-all in one buffer each way: `send` holds `counts[0]` values for rank 0, then
    /// `counts[1]` for rank 1, …; returns what every rank sent to this one, in rank order, and
    /// sets `received[r]` to the number of values from rank r.
    std::vector<double> exchange(const std::vector<double>& send,
                                 const std::vector<std::size_t>& counts,
                                 std::vector<std::size_t>& received) const;
    /// The `text` of the one rank that passes `source` = true, on every rank.
    std::string broadcast_from(const std::string& text, bool source) const;
    void barrier() const;

  private:
    Communicator() = default;
    int rank_ = 0, size_ = 1;
    bool mpi_ = false;
};

/// Ends every rank of a multi-rank run with `code` (MPI_Abort); does nothing on one rank.
void abort_all(int code);

/// Initialises MPI (MPI_THREAD_FUNNELED: OpenMP threads inside, MPI calls from the main thread)
/// when the process was started by an MPI launcher (mpirun, mpiexec, srun), and finalises it at
/// the end of its scope. Without a launcher, and when built without MPI, it does nothing and
/// the run is serial: `tribosph run` needs no mpirun.
class MpiSession {
  public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    /// Whether the environment names a launcher's rank (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK).
    static bool launched();

  private:
    bool initialised_ = false;
};

}  // namespace tribosph::parallel
