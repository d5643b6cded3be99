// What writing a time series costs: the numbers of the paper run's CSV through std::to_chars at
// precision 10 (the reference) and through write_g10 (core/util/g10.hpp), and the whole CSV.
// The values are those of a logged 1 s run of the paper scenario, so the mix of magnitudes and of
// 17-digit doubles is the one `ismc simulate` writes.
#include <benchmark/benchmark.h>

#include <charconv>
#include <ostream>
#include <streambuf>
#include <vector>

#include "core/io/scenario.hpp"
#include "core/sim/outputs.hpp"
#include "core/sim/run_controller.hpp"
#include "core/util/g10.hpp"

namespace ismc {
namespace {

const SimulationResult& logged_run() {
  static const SimulationResult r = [] {
    Scenario s = load_scenario("experiments/scenarios/paper.yaml");
    s.trajectory.duration = 1.0;
    const ClosedLoop loop(s);
    RunOptions opt;
    opt.log = true;
    return run_controller(loop, s.controller, opt);
  }();
  return r;
}

const std::vector<double>& numbers() {
  static const std::vector<double> v = [] {
    const TimeSeries& ts = logged_run().series;
    std::vector<double> out(ts.t.begin(), ts.t.end());
    for (const auto* c : {&ts.Xd, &ts.X, &ts.X_hat, &ts.q, &ts.tau, &ts.s, &ts.u1})
      for (const Vec6& row : *c) out.insert(out.end(), row.data(), row.data() + 6);
    return out;
  }();
  return v;
}

void BM_NumbersToChars10(benchmark::State& st) {
  const std::vector<double>& v = numbers();
  char buf[32];
  for (auto _ : st)
    for (const double x : v) {
      const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 10);
      benchmark::DoNotOptimize(r.ptr);
    }
  st.SetItemsProcessed(st.iterations() * static_cast<long>(v.size()));
}
BENCHMARK(BM_NumbersToChars10)->Unit(benchmark::kMillisecond);

void BM_NumbersWriteG10(benchmark::State& st) {
  const std::vector<double>& v = numbers();
  char buf[32];
  for (auto _ : st)
    for (const double x : v) benchmark::DoNotOptimize(write_g10(buf, x));
  st.SetItemsProcessed(st.iterations() * static_cast<long>(v.size()));
}
BENCHMARK(BM_NumbersWriteG10)->Unit(benchmark::kMillisecond);

// A stream that keeps only the count of what it is given: the writer's own cost, without the
// growth of a string (an ostringstream's reallocations and page faults are most of its time and
// vary with the heap's state; simulate writes to a file).
class CountingBuffer : public std::streambuf {
 public:
  std::streamsize count = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    count += n;
    return n;
  }
  int_type overflow(int_type c) override {
    ++count;
    return c;
  }
};

void BM_TimeSeriesCsv(benchmark::State& st) {
  const TimeSeries& ts = logged_run().series;
  for (auto _ : st) {
    CountingBuffer buffer;
    std::ostream out(&buffer);
    write_timeseries_csv(out, ts);
    benchmark::DoNotOptimize(buffer.count);
  }
  st.SetItemsProcessed(st.iterations() * static_cast<long>(ts.t.size()));
}
BENCHMARK(BM_TimeSeriesCsv)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ismc
