#include "core/parallel/mpi_wire.hpp"

#include <chrono>
#include <cstring>
#include <thread>

#include "core/util/errors.hpp"

namespace ismc::mpi {
namespace {

// First a few quick polls (a batch of short evaluations answers fast), then sleeps that grow
// to max_sleep_us.
template <class Done>
void poll(Done done, int max_sleep_us) {
  int sleep_us = 0;
  for (int tries = 0; !done(); ++tries) {
    if (tries < 50) continue;
    sleep_us = std::min(max_sleep_us, sleep_us + 20);
    std::this_thread::sleep_for(std::chrono::microseconds(sleep_us));
  }
}

}  // namespace

void Packer::raw(const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  bytes_.insert(bytes_.end(), c, c + n);
}

void Packer::put(const std::string& s) {
  put(static_cast<std::uint64_t>(s.size()));
  raw(s.data(), s.size());
}

void Packer::put(const std::vector<double>& v) {
  put(static_cast<std::uint64_t>(v.size()));
  raw(v.data(), v.size() * sizeof(double));
}

void Packer::put(const Evaluation& e) {
  put(e.fitness);
  put(e.residuals);
  put(e.terms);
  put(e.reason);
  put(e.t_end);
  put(e.wall_time);
}

void Unpacker::raw(void* p, std::size_t n) {
  if (n > size_ - pos_)
    throw RuntimeFailure("MPI message ends early: " + std::to_string(n) + " bytes wanted at " +
                         std::to_string(pos_) + " of " + std::to_string(size_));
  std::memcpy(p, data_ + pos_, n);
  pos_ += n;
}

std::uint64_t Unpacker::u64() {
  std::uint64_t v = 0;
  raw(&v, sizeof v);
  return v;
}

double Unpacker::f64() {
  double v = 0;
  raw(&v, sizeof v);
  return v;
}

std::string Unpacker::string() {
  const std::uint64_t n = u64();
  if (n > size_ - pos_) throw RuntimeFailure("MPI message: string longer than the message");
  std::string s(data_ + pos_, n);
  pos_ += n;
  return s;
}

std::vector<double> Unpacker::doubles() {
  const std::uint64_t n = u64();
  if (n > (size_ - pos_) / sizeof(double))
    throw RuntimeFailure("MPI message: vector longer than the message");
  std::vector<double> v(n);
  raw(v.data(), n * sizeof(double));
  return v;
}

Evaluation Unpacker::evaluation() {
  Evaluation e;
  e.fitness = f64();
  e.residuals = doubles();
  e.terms = doubles();
  e.reason = string();
  e.t_end = f64();
  e.wall_time = f64();
  return e;
}

int rank(MPI_Comm comm) {
  int r = 0;
  PMPI_Comm_rank(comm, &r);  // not MPI_Comm_rank: see the header
  return r;
}

int size(MPI_Comm comm) {
  int n = 1;
  MPI_Comm_size(comm, &n);
  return n;
}

void finalize() { PMPI_Finalize(); }

void wait(MPI_Request& request, MPI_Status* status, int max_sleep_us) {
  poll(
      [&] {
        int done = 0;
        MPI_Test(&request, &done, status);
        return done != 0;
      },
      max_sleep_us);
}

MPI_Status probe(int source, int tag, MPI_Comm comm, int max_sleep_us) {
  MPI_Status status;
  poll(
      [&] {
        int found = 0;
        MPI_Iprobe(source, tag, comm, &found, &status);
        return found != 0;
      },
      max_sleep_us);
  return status;
}

void send(const Packer& p, int dest, int tag, MPI_Comm comm) {
  MPI_Request request;
  MPI_Isend(p.bytes().data(), static_cast<int>(p.bytes().size()), MPI_BYTE, dest, tag, comm,
            &request);
  wait(request);
}

std::vector<char> receive(const MPI_Status& probed, MPI_Comm comm) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::vector<char> bytes(static_cast<std::size_t>(count));
  MPI_Request request;
  MPI_Irecv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, comm, &request);
  wait(request);
  return bytes;
}

}  // namespace ismc::mpi
