#include "parallel/communicator.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <type_traits>

#ifdef TRIBOSPH_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: no deprecated C++ bindings to link
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace tribosph::parallel {

#ifdef TRIBOSPH_HAVE_MPI
namespace {

bool mpi_running() {
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    return initialised && !finalised;
}

int as_count(std::size_t n) {
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::length_error("MPI message longer than INT_MAX values");
    return static_cast<int>(n);
}

template <class T>
MPI_Datatype mpi_type() {
    if constexpr (std::is_same_v<T, double>) return MPI_DOUBLE;
    if constexpr (std::is_same_v<T, int>) return MPI_INT;
    if constexpr (std::is_same_v<T, std::uint64_t>) return MPI_UINT64_T;
}

/// One value reduced over the ranks with `op` (the value itself without MPI).
template <class T>
T reduce(bool mpi, T v, MPI_Op op) {
    if (mpi) MPI_Allreduce(MPI_IN_PLACE, &v, 1, mpi_type<T>(), op, MPI_COMM_WORLD);
    return v;
}

std::vector<int> displacements(const std::vector<int>& counts) {
    std::vector<int> d(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) d[r] = d[r - 1] + counts[r - 1];
    return d;
}

}  // namespace

Communicator Communicator::world() {
    Communicator c;
    if (!mpi_running()) return c;
    c.mpi_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
    return c;
}

void Communicator::sum(std::vector<double>& v) const {
    if (mpi_)
        MPI_Allreduce(MPI_IN_PLACE, v.data(), as_count(v.size()), MPI_DOUBLE, MPI_SUM,
                      MPI_COMM_WORLD);
}

double Communicator::sum(double v) const {
    return reduce(mpi_, v, MPI_SUM);
}
std::uint64_t Communicator::sum(std::uint64_t v) const {
    return reduce(mpi_, v, MPI_SUM);
}
double Communicator::max(double v) const {
    return reduce(mpi_, v, MPI_MAX);
}
double Communicator::min(double v) const {
    return reduce(mpi_, v, MPI_MIN);
}
int Communicator::max(int v) const {
    return reduce(mpi_, v, MPI_MAX);
}
std::uint64_t Communicator::min(std::uint64_t v) const {
    return reduce(mpi_, v, MPI_MIN);
}

std::vector<double> Communicator::all_gather(const std::vector<double>& mine) const {
    if (!mpi_) return mine;
    int n = as_count(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(size_));
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    const std::vector<int> displ = displacements(counts);
    std::vector<double> all(static_cast<std::size_t>(displ.back() + counts.back()));
    MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displ.data(), MPI_DOUBLE,
                   MPI_COMM_WORLD);
    return all;
}

std::vector<double> Communicator::gather_to_root(const std::vector<double>& mine) const {
    if (!mpi_) return mine;
    int n = as_count(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(size_));
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> displ;
    std::vector<double> all;
    if (is_root()) {
        displ = displacements(counts);
        all.resize(static_cast<std::size_t>(displ.back() + counts.back()));
    }
    MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displ.data(), MPI_DOUBLE, 0,
                MPI_COMM_WORLD);
    return all;
}

std::vector<double> Communicator::exchange(const std::vector<double>& send,
                                           const std::vector<std::size_t>& counts,
                                           std::vector<std::size_t>& received) const {
    if (!mpi_) {
        received = counts;
        return send;
    }
    const auto p = static_cast<std::size_t>(size_);
    std::vector<int> send_counts(p), recv_counts(p);
    for (std::size_t r = 0; r < p; ++r) send_counts[r] = as_count(counts[r]);
    MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    const std::vector<int> send_displ = displacements(send_counts);
    const std::vector<int> recv_displ = displacements(recv_counts);
    std::vector<double> recv(static_cast<std::size_t>(recv_displ.back() + recv_counts.back()));
    MPI_Alltoallv(send.data(), send_counts.data(), send_displ.data(), MPI_DOUBLE, recv.data(),
                  recv_counts.data(), recv_displ.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    received.assign(recv_counts.begin(), recv_counts.end());
    return recv;
}

std::string Communicator::broadcast_from(const std::string& text, bool source) const {
    if (!mpi_) return text;
    const int from = max(source ? rank_ : -1);
    int n = as_count(text.size());
    MPI_Bcast(&n, 1, MPI_INT, from, MPI_COMM_WORLD);
    std::string out = rank_ == from ? text : std::string(static_cast<std::size_t>(n), '\0');
    MPI_Bcast(out.data(), n, MPI_CHAR, from, MPI_COMM_WORLD);
    return out;
}

void Communicator::barrier() const {
    if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

void abort_all(int code) {
    if (mpi_running() && Communicator::world().size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

MpiSession::MpiSession(int& argc, char**& argv) {
    if (!launched() || mpi_running()) return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    initialised_ = true;
}

MpiSession::~MpiSession() {
    if (initialised_ && mpi_running()) MPI_Finalize();
}

#else  // built without MPI: one rank

Communicator Communicator::world() {
    return Communicator();
}
void Communicator::sum(std::vector<double>&) const {}
double Communicator::sum(double v) const {
    return v;
}
std::uint64_t Communicator::sum(std::uint64_t v) const {
    return v;
}
double Communicator::max(double v) const {
    return v;
}
double Communicator::min(double v) const {
    return v;
}
int Communicator::max(int v) const {
    return v;
}
std::uint64_t Communicator::min(std::uint64_t v) const {
    return v;
}
std::vector<double> Communicator::all_gather(const std::vector<double>& mine) const {
    return mine;
}
std::vector<double> Communicator::gather_to_root(const std::vector<double>& mine) const {
    return mine;
}
std::vector<double> Communicator::exchange(const std::vector<double>& send,
                                           const std::vector<std::size_t>& counts,
                                           std::vector<std::size_t>& received) const {
    received = counts;
    return send;
}
std::string Communicator::broadcast_from(const std::string& text, bool) const {
    return text;
}
void Communicator::barrier() const {}

void abort_all(int) {}

MpiSession::MpiSession(int&, char**&) {
    if (launched())
        throw std::runtime_error(
            "started by an MPI launcher, but this tribosph was built without MPI "
            "(TRIBOSPH_ENABLE_MPI=OFF); every rank would run the whole model alone");
}
MpiSession::~MpiSession() = default;

#endif

bool MpiSession::launched() {
    for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(var) != nullptr) return true;
    return false;
}

}  // namespace tribosph::parallel
