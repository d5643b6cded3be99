#include "core/parallel/mpi_batch.hpp"

#include <algorithm>

#include "core/parallel/mpi_wire.hpp"

namespace ismc::mpi {
namespace {

enum Command : std::uint64_t { kStop = 0, kEvaluate = 1 };

// One round of the batch protocol, the same collective calls on every rank: rank 0 broadcasts
// the command and the points, each rank evaluates its share, rank 0 gathers the packed shares.
// Returns the evaluations on rank 0 (empty elsewhere); false if the command was stop.
bool batch_round(const BatchEvaluator& local, const std::vector<Point>* points,
                 std::vector<Evaluation>* out) {
  const int me = rank(), ranks = size();
  std::uint64_t head[4] = {kStop, 0, 0, 1};  // command, points, dimension, share unit
  if (me == 0 && points) {
    head[0] = kEvaluate;
    head[1] = points->size();
    head[2] = static_cast<std::uint64_t>(local.dimension());
    // rank 0's pack width decides every rank's share, so that all ranks cut the batch alike
    const FitnessEvaluator* f = local.fitness_evaluator();
    head[3] = static_cast<std::uint64_t>(f ? f->pack_width() : 1);
  }
  MPI_Request req;
  MPI_Ibcast(head, 4, MPI_UINT64_T, 0, MPI_COMM_WORLD, &req);
  wait(req);
  if (head[0] == kStop) return false;

  // the points, flattened
  const int n = static_cast<int>(head[1]), dim = static_cast<int>(head[2]);
  const int unit = static_cast<int>(head[3]);
  std::vector<double> flat(static_cast<std::size_t>(n) * dim);
  if (me == 0)
    for (int i = 0; i < n; ++i) std::copy((*points)[i].begin(), (*points)[i].end(), &flat[i * dim]);
  if (!flat.empty()) {
    MPI_Ibcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD, &req);
    wait(req);
  }

  // this rank's share, on its threads
  const auto [begin, end] = share_of(n, me, ranks, unit);
  std::vector<Point> mine;
  for (int i = begin; i < end; ++i) mine.emplace_back(&flat[i * dim], &flat[(i + 1) * dim]);
  Packer packed;
  for (const Evaluation& e : local.evaluate_batch(mine)) packed.put(e);

  // gather the packed shares on rank 0, in rank order = input order
  int bytes = static_cast<int>(packed.bytes().size());
  std::vector<int> counts(me == 0 ? ranks : 0), offsets(me == 0 ? ranks : 0);
  MPI_Igather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD, &req);
  wait(req);
  std::vector<char> all;
  if (me == 0) {
    long total = 0;
    for (int r = 0; r < ranks; ++r) {
      offsets[r] = static_cast<int>(total);
      total += counts[r];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Igatherv(packed.bytes().data(), bytes, MPI_BYTE, all.data(), counts.data(), offsets.data(),
               MPI_BYTE, 0, MPI_COMM_WORLD, &req);
  wait(req);
  if (me == 0) {
    Unpacker u(all.data(), all.size());
    for (int i = 0; i < n; ++i) out->push_back(u.evaluation());
    if (!u.done()) throw RuntimeFailure("MPI batch: more evaluations gathered than points sent");
  }
  return true;
}

}  // namespace

std::pair<int, int> share_of(int n, int rank, int ranks, int unit) {
  if (unit < 1) unit = 1;
  const long units = (static_cast<long>(n) + unit - 1) / unit;
  const long b = units * rank / ranks, e = units * (rank + 1) / ranks;
  return {static_cast<int>(std::min<long>(n, b * unit)),
          static_cast<int>(std::min<long>(n, e * unit))};
}

MpiBatchEvaluator::MpiBatchEvaluator(const BatchEvaluator& local) : local_(local) {
  if (rank() != 0) throw RuntimeFailure("MpiBatchEvaluator lives on rank 0");
}

MpiBatchEvaluator::~MpiBatchEvaluator() {
  std::lock_guard<std::mutex> lock(mutex_);
  batch_round(local_, nullptr, nullptr);  // stop
}

std::vector<Evaluation> MpiBatchEvaluator::evaluate_batch(const std::vector<Point>& points) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Evaluation> out;
  batch_round(local_, &points, &out);
  return out;
}

void serve_batches(const BatchEvaluator& local) {
  while (batch_round(local, nullptr, nullptr)) {
  }
}

}  // namespace ismc::mpi
