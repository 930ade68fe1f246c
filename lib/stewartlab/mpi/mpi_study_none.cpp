// MpiStudy in a build without MPI (STEWARTLAB_MPI off, or no MPI found at configure time): a
// plain process; under mpirun each rank would run the whole study, so that is refused.
#include <cstdlib>

#include "stewartlab/error.hpp"
#include "stewartlab/mpi/mpi_study.hpp"

namespace stewartlab {

struct MpiStudy::Impl {};

MpiStudy::MpiStudy() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size && std::atoi(size) > 1) {
    throw InputError("this stewartlab was built without MPI (STEWARTLAB_MPI off or no MPI found "
                     "when it was configured): run it without mpirun, or split the study with "
                     "--shard I/N and `stewartlab merge`");
  }
}
MpiStudy::~MpiStudy() = default;
bool MpiStudy::is_worker() const { return false; }
std::optional<RunExecutor> MpiStudy::attach(const LoadedStudy&, int) { return std::nullopt; }
int MpiStudy::serve(const LoadedStudy&, int) { return 0; }

}  // namespace stewartlab
