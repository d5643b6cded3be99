#pragma once
// What travels between MPI ranks (docs/parallel.md#wire): values packed bit for bit into a byte
// buffer (every rank runs the same binary, so doubles need no conversion), and waits that poll
// with short sleeps, so a rank waiting for work or results leaves its core to the ranks that
// compute (a blocking MPI call busy-polls a whole core).
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/design/evaluation.hpp"

namespace ismc::mpi {

class Packer {
 public:
  void put(std::uint64_t v) { raw(&v, sizeof v); }
  void put(double v) { raw(&v, sizeof v); }
  void put(const std::string& s);
  void put(const std::vector<double>& v);
  void put(const Evaluation& e);
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  void raw(const void* p, std::size_t n);
  std::vector<char> bytes_;
};

// Reads what a Packer wrote, in the same order; throws RuntimeFailure past the end.
class Unpacker {
 public:
  Unpacker(const char* data, std::size_t size) : data_(data), size_(size) {}
  std::uint64_t u64();
  double f64();
  std::string string();
  std::vector<double> doubles();
  Evaluation evaluation();
  bool done() const { return pos_ == size_; }

 private:
  void raw(void* p, std::size_t n);
  const char* data_;
  std::size_t size_, pos_ = 0;
};

// MPI_Comm_rank, MPI_Init, MPI_Finalize and MPI_Wtime are also defined by the sequential MUMPS
// that Ipopt links (Debian's libmumps-seq: a stand-in MPI that says rank 0 and does nothing), and
// the dynamic linker may bind ismc's calls to those. So ismc calls these through their
// profiling names (PMPI_*), which only Open MPI defines, and leaves the plain names to MUMPS.
int rank(MPI_Comm comm = MPI_COMM_WORLD);
int size(MPI_Comm comm = MPI_COMM_WORLD);
void finalize();
// Complete a request, polling with sleeps of at most `max_sleep_us` microseconds.
void wait(MPI_Request& request, MPI_Status* status = MPI_STATUS_IGNORE, int max_sleep_us = 500);
// Wait for a message with `tag` from `source` (MPI_ANY_SOURCE: any rank), polling likewise;
// returns its status.
MPI_Status probe(int source, int tag, MPI_Comm comm = MPI_COMM_WORLD, int max_sleep_us = 500);
// Send / receive one packed message.
void send(const Packer& p, int dest, int tag, MPI_Comm comm = MPI_COMM_WORLD);
std::vector<char> receive(const MPI_Status& probed, MPI_Comm comm = MPI_COMM_WORLD);

}  // namespace ismc::mpi
