#pragma once
// The batch evaluator over MPI ranks (docs/parallel.md#design): the designer runs on rank 0; each
// batch it asks for is cut into one contiguous share per rank (rank 0 evaluates too), in whole
// packs of the lock-step evaluator's lanes where it serves the problem, every rank
// evaluates its share on its own OpenMP threads, and rank 0 gathers the evaluations in input
// order. An evaluation depends only on its point, so the results are bit-identical to one
// process's whatever the rank and thread counts.
#include <memory>
#include <mutex>

#include "core/design/batch.hpp"

namespace ismc::mpi {

// Rank 0's objective. Every other rank must be in serve_batches (same problem, same order of
// ranks); the destructor tells them to stop.
class MpiBatchEvaluator : public Objective {
 public:
  explicit MpiBatchEvaluator(const BatchEvaluator& local);
  ~MpiBatchEvaluator() override;
  MpiBatchEvaluator(const MpiBatchEvaluator&) = delete;
  MpiBatchEvaluator& operator=(const MpiBatchEvaluator&) = delete;

  int dimension() const override { return local_.dimension(); }
  const std::vector<std::string>& variable_names() const override {
    return local_.variable_names();
  }
  const std::vector<double>& lower() const override { return local_.lower(); }
  const std::vector<double>& upper() const override { return local_.upper(); }
  const std::vector<std::string>& term_names() const override { return local_.term_names(); }
  int residual_count() const override { return local_.residual_count(); }
  int threads() const override { return local_.threads(); }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& points) const override;
  // model-based designers query the fitness directly, on rank 0
  const FitnessEvaluator* fitness_evaluator() const override { return local_.fitness_evaluator(); }

 private:
  const BatchEvaluator& local_;
  mutable std::mutex mutex_;  // one batch at a time on the wire
};

// The share [begin, end) of a batch of n points that `rank` of `ranks` evaluates: the batch is cut
// into ceil(n / unit) units of `unit` points (the last one may be short), and each rank gets a
// contiguous run of whole units, the later ranks one more where they do not divide evenly (rank 0
// also runs the designer). With unit = the lock-step evaluator's lanes no rank runs a part-filled
// pack that another rank could have filled: 20 points on 4 lanes go 8 + 12 (2 and 3 full packs),
// not 10 + 10 (4 + 4 + 2 each).
std::pair<int, int> share_of(int n, int rank, int ranks, int unit = 1);

// A worker rank: evaluate the shares rank 0 sends until it says stop.
void serve_batches(const BatchEvaluator& local);

}  // namespace ismc::mpi
