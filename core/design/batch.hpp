#pragma once
// The batch evaluator (docs/design.md#batch-evaluation): points in, evaluations out in input order,
// on OpenMP threads with a dynamic schedule. Each evaluation is independent and deterministic, so
// results are bit-identical for any thread count.
#include "core/design/fitness.hpp"

namespace ismc {

class BatchEvaluator : public Objective {
 public:
  BatchEvaluator(const FitnessEvaluator& f, int threads);
  int dimension() const override { return f_.space().dimension(); }
  const std::vector<std::string>& variable_names() const override { return names_; }
  const std::vector<double>& lower() const override { return lower_; }
  const std::vector<double>& upper() const override { return upper_; }
  const std::vector<std::string>& term_names() const override { return fitness_term_names(); }
  int residual_count() const override { return static_cast<int>(f_.weights().size()); }
  int threads() const override { return threads_; }
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& points) const override;
  const FitnessEvaluator* fitness_evaluator() const override { return &f_; }

 private:
  const FitnessEvaluator& f_;
  int threads_;
  std::vector<std::string> names_;
  std::vector<double> lower_, upper_;
};

// Run fn(i) for i in [0, n) on `threads` OpenMP threads, dynamic schedule.
void parallel_for(int n, int threads, const std::function<void(int)>& fn);

}  // namespace ismc
