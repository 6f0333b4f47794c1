// main() of the multi-rank tests (tribosph_mpi_tests): started by ctest under mpirun with 1, 2
// and 3 ranks; MPI is initialised through parallel::MpiSession as in tribosph itself. Only the
// root rank prints the GoogleTest report; a failure on any rank fails the test.
#include <gtest/gtest.h>

#include "parallel/communicator.hpp"

int main(int argc, char** argv) {
    tribosph::parallel::MpiSession mpi(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    const auto comm = tribosph::parallel::Communicator::world();
    if (!comm.is_root()) {
        auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
        delete listeners.Release(listeners.default_result_printer());
    }
    const int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
    return comm.max(failed);
}
