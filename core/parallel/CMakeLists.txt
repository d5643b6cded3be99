# Spreading work over MPI ranks (docs/parallel.md). Built only with ISMC_WITH_MPI: a build without
# MPI compiles none of this folder.
add_library(ismc_parallel STATIC mpi_wire.cpp mpi_batch.cpp)
ismc_target_defaults(ismc_parallel)
target_link_libraries(ismc_parallel PUBLIC ismc_design MPI::MPI_CXX)
