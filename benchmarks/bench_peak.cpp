// The core's floating-point throughput, for the roofline estimate of results/scaling/README.md:
// what the lock-step kernel's operations (4-wide AVX2 additions, multiplications, fused
// multiply-adds, divisions and square roots, and the C library's sine and cosine per lane) cost at
// best on this machine, measured in the same run as the kernel. Independent chains, so that
// throughput and not latency limits; no contraction into FMA (-ffp-contract=off) but where an FMA
// is asked for. AVX2 and FMA are run-time choices: without them the vector benchmarks are skipped.
#include <benchmark/benchmark.h>
#include <immintrin.h>

#include <cmath>
#include <vector>

namespace {

typedef double V4 __attribute__((vector_size(32)));
constexpr int kChains = 16;

// kChains independent a * m + c chains: 2 operations of 4 lanes per chain and round.
__attribute__((target("avx2"), noinline)) double add_mul_rounds(long rounds) {
  V4 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = V4{1.0, 1.0, 1.0, 1.0} * (1.0 + c * 1e-3);
  const V4 m = {0.999999, 0.999999, 0.999999, 0.999999}, a = {1e-9, 1e-9, 1e-9, 1e-9};
  for (long r = 0; r < rounds; ++r)
    for (int c = 0; c < kChains; ++c) {
      V4 t = acc[c] * m;
      asm("" : "+x"(t));  // keep the multiply and the add apart
      acc[c] = t + a;
    }
  double sum = 0;
  for (int c = 0; c < kChains; ++c) sum += acc[c][0];
  return sum;
}
// kChains independent fused a * m + c chains: one FMA instruction of 4 lanes per chain and round.
__attribute__((target("avx2,fma"), noinline)) double fma_rounds(long rounds) {
  __m256d acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = _mm256_set1_pd(1.0 + c * 1e-3);
  const __m256d m = _mm256_set1_pd(0.999999), a = _mm256_set1_pd(1e-9);
  for (long r = 0; r < rounds; ++r)
    for (int c = 0; c < kChains; ++c) acc[c] = _mm256_fmadd_pd(acc[c], m, a);
  double sum = 0;
  for (int c = 0; c < kChains; ++c) sum += _mm256_cvtsd_f64(acc[c]);
  return sum;
}
// kChains independent chains of divisions x -> k / x (the values alternate, stay finite).
__attribute__((target("avx2"), noinline)) double div_rounds(long rounds) {
  V4 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = V4{1.5, 1.5, 1.5, 1.5} + c;
  const V4 k = {3.0, 3.0, 3.0, 3.0};
  for (long r = 0; r < rounds; ++r)
    for (int c = 0; c < kChains; ++c) acc[c] = k / acc[c];
  double sum = 0;
  for (int c = 0; c < kChains; ++c) sum += acc[c][0];
  return sum;
}

bool has_avx2() { return __builtin_cpu_supports("avx2"); }

// Times `chains(rounds)` per iteration and reports `per_round` of counter `name` per round as a
// rate; skipped where the processor lacks what the chains need.
void time_chains(benchmark::State& st, bool runs_here, const char* missing, double (*chains)(long),
                 long rounds, const char* name, double per_round) {
  if (!runs_here) {
    st.SkipWithError(missing);
    return;
  }
  for (auto _ : st) {
    long r = rounds;
    benchmark::DoNotOptimize(r);  // opaque: the call is not hoisted out of the loop
    benchmark::DoNotOptimize(chains(r));
  }
  st.counters[name] =
      benchmark::Counter(per_round * rounds, benchmark::Counter::kIsIterationInvariantRate);
}

// two floating-point operations per lane and chain (a multiplication and an addition, or one FMA)
void BM_PeakAvx2AddMul(benchmark::State& st) {
  time_chains(st, has_avx2(), "no AVX2 on this machine", add_mul_rounds, 1 << 20, "FLOPS",
              2.0 * 4 * kChains);
}
BENCHMARK(BM_PeakAvx2AddMul)->Unit(benchmark::kMillisecond);

void BM_PeakAvx2Fma(benchmark::State& st) {
  time_chains(st, has_avx2() && __builtin_cpu_supports("fma"), "no AVX2 and FMA on this machine",
              fma_rounds, 1 << 20, "FLOPS", 2.0 * 4 * kChains);
}
BENCHMARK(BM_PeakAvx2Fma)->Unit(benchmark::kMillisecond);

// per 4-wide division instruction
void BM_PeakAvx2Div(benchmark::State& st) {
  time_chains(st, has_avx2(), "no AVX2 on this machine", div_rounds, 1 << 18, "vdiv",
              1.0 * kChains);
}
BENCHMARK(BM_PeakAvx2Div)->Unit(benchmark::kMillisecond);

// The C library's sine and cosine of one double each, on angles in the range the platform's
// Euler angles take (|x| < 0.3 rad).
void BM_LibmSinCos(benchmark::State& st) {
  std::vector<double> x(1024);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.3 * std::sin(0.37 * i);
  for (auto _ : st)
    for (double v : x) {
      benchmark::DoNotOptimize(std::sin(v));
      benchmark::DoNotOptimize(std::cos(v));
    }
  st.counters["sincos"] = benchmark::Counter(static_cast<double>(x.size()),
                                             benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LibmSinCos);

}  // namespace
