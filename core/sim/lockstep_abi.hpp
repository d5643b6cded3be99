#pragma once
// What the lock-step kernels (core/sim/lockstep_kernel.hpp) take and return: plain doubles only.
// Each kernel is compiled once per instruction set with that set's flags; no Eigen or library
// type may cross into those translation units, or the linker could keep an AVX-512 copy of an
// inline function for the whole program (docs/performance.md#lock-step-evaluation).

#include <initializer_list>

#include "core/sim/failure_kind.hpp"
#include "core/sim/metrics_fields.hpp"

namespace ismc::lockstep {

// The closed-form model of one body set (the plant's or the nominal one).
struct BodyModel {
  double base[6][3];      // b_i, world frame
  double platform[6][3];  // a_i, platform frame
  double platform_mass;
  double platform_inertia[3];
  double m1, c1, m2, c2, inertia_transverse;  // legs: lower mass and offset, upper, I1t + I2t
  bool massless_legs;
  double gravity;  // along -z
  double viscous, coulomb, coulomb_velocity;
};

// The control law of every lane of a pack (core/control/<name>.cpp).
enum class Law { task_ismc, smc, ctc, hybrid_ismc, pid };

struct Setup {
  Law law;
  BodyModel plant, nominal;
  double step;  // RK4 step h
  long steps;
  int control_every;
  double control_period;
  double hold;  // hold interval of the controller's model terms (0: at the sample)
  double leg_length_min, leg_length_max, max_jacobian_condition;
  bool exact_measurement;  // measurement.exact: the true state, no sensor or estimator
  double quantization;     // 0: none
  // sensor noise (standard deviations; 0: none) and one sample's standard normal draws of one
  // lane's engine, in the scalar chain's order (leg by leg, length then rate, each only if on)
  double length_noise, rate_noise;
  void (*draw)(void* engine, double* length, double* rate);
  // leg actuators (core/model/actuator.hpp): the exact first-order lag over a step, F(t + h) =
  // u + (F - u) decay and its mean u + (F - u) (T / h) (1 - decay); limits 0: none
  bool actuator;
  double actuator_decay, actuator_T_over_h, actuator_one_minus_decay;
  double force_limit, rate_change_limit;  // N, and N per step (rate limit times h)
  int fk_iterations;
  double fk_tolerance, fk_failure_residual;
  // per control sample k (t = k control_every step): X_d, X_dot_d, X_ddot_d (hold-compensated),
  // 18 doubles a sample: all of them at `reference`, or, if reference_row is set, sample k's at
  // reference_row(reference_context, k), asked for in increasing k (a run's own blocks)
  const double* reference;
  const double* (*reference_row)(void* context, long sample) = nullptr;
  void* reference_context = nullptr;
  double initial_offset[6];
  // reciprocal 1-norm condition of a 6x6 column-major matrix, as the scalar loop estimates it
  double (*rcond)(const double* matrix);
};

// One candidate's parameters, for every law (docs/control.md): Kp, Kd (task-ismc, ctc,
// hybrid-ismc), C1, C2 (the ISM surfaces), K and phi (switching: task-ismc, hybrid-ismc, smc),
// Lambda (smc), and pid's per-leg gains kp, kd, ki as JointPid derives them from PidGains.
struct Gains {
  double Kp[6], Kd[6], C1[6], C2[6], K[6], phi;
  double Lambda[6];
  double kp[6], kd[6], ki[6];
};

// how a lane ended: the kinds of the scalar loop's SimulationFailure (core/sim/failure.hpp)
using Status = FailureKind;

// One candidate's run: the fields of Metrics (core/sim/metrics_fields.hpp, with double[6] for
// Vec6) and how it ended.
struct LaneResult : MetricsFields<double[6]> {
  Status status = Status::none;
  int leg = 0;        // leg_length: which leg (0-based)
  double value = 0;   // fk residual, leg length or condition number
  double t_fail = 0;  // control time of an fk or force failure
  double t_end = 0;   // simulated time reached
};

// The kernel's model functions alone, on given states (tests against StewartModel): per lane a
// state and held leg forces; M(X), the bias V X_dot + G, the forward dynamics X_ddot and one RK4
// step of length h.
struct ProbeState {
  double X[6], Xd[6], tau[6];
};
struct ProbeResult {
  double M[6][6], bias[6], Xdd[6], X1[6], Xd1[6];
};
using Probe = void (*)(const BodyModel& model, double h, const ProbeState* in, int lanes,
                       ProbeResult* out);
void probe_sse2(const BodyModel& model, double h, const ProbeState* in, int lanes,
                ProbeResult* out);
void probe_avx2(const BodyModel& model, double h, const ProbeState* in, int lanes,
                ProbeResult* out);
void probe_avx512(const BodyModel& model, double h, const ProbeState* in, int lanes,
                  ProbeResult* out);

// The kernel's sine, cosine and tanh (core/sim/lane_math.hpp) of x[0..n): for tests.
using MathProbe = void (*)(const double* x, int n, double* sin, double* cos, double* tanh);
void math_sse2(const double* x, int n, double* sin, double* cos, double* tanh);
void math_avx2(const double* x, int n, double* sin, double* cos, double* tanh);
void math_avx512(const double* x, int n, double* sin, double* cos, double* tanh);
void math_one_lane(const double* x, int n, double* sin, double* cos, double* tanh);
void math_one_lane_generic(const double* x, int n, double* sin, double* cos, double* tanh);
void math_one_lane_fma(const double* x, int n, double* sin, double* cos, double* tanh);

// The compiler of each kernel unit (cmake/IsmcKernelCompiler.cmake), e.g. "Clang 14.0.6".
const char* compiler_sse2();
const char* compiler_avx2();
const char* compiler_avx512();
const char* compiler_one_lane_generic();
const char* compiler_one_lane_fma();

// One kernel per instruction set: `lanes` candidates (at most the kernel's width) in lock-step;
// noise[i] is lane i's noise engine (used only with sensor noise).
using Kernel = void (*)(const Setup& setup, const Gains* gains, void* const* noise, int lanes,
                        LaneResult* out);
void run_sse2(const Setup& setup, const Gains* gains, void* const* noise, int lanes,
              LaneResult* out);
void run_avx2(const Setup& setup, const Gains* gains, void* const* noise, int lanes,
              LaneResult* out);
void run_avx512(const Setup& setup, const Gains* gains, void* const* noise, int lanes,
                LaneResult* out);

// One control sample of a lane, as ClosedLoop::run logs it (core/sim/simulation.hpp's TimeSeries):
// the desired, true and estimated poses, the true leg lengths, the command, s and u1.
struct SampleLog {
  double t;
  double Xd[6], X[6], X_hat[6], q[6], tau[6], s[6], u1[6];
};
// What a one-lane run logs: every `every`-th control sample, passed to log(context, sample).
struct Observer {
  long every = 1;
  void (*log)(void* context, const SampleLog& sample) = nullptr;
  void* context = nullptr;
};
// One candidate on the plain one-lane kernel (core/sim/one_lane.hpp): what single evaluations
// and ismc simulate run; `observer` (may be null) gets its time series. It runs the build with
// FMA instructions where the processor has them, else the generic one (the same bits).
void run_one_lane(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                  const Observer* observer);
void run_one_lane_generic(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                          const Observer* observer);
void run_one_lane_fma(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                      const Observer* observer);

// The operations of one lane's run, counted by the kernel compiled on core/sim/one_lane.hpp:
// IEEE additions (and subtractions), multiplications, divisions and square roots; the other lane
// operations (compares, selects, abs, min, max, round, copysign, negation); and the calls made
// per lane (the kernel's sine, cosine and tanh evaluations, whose operations are counted in the
// others too; standard normal draws and condition estimates).
struct OperationCount {
  long add = 0, mul = 0, fma = 0, div = 0, sqrt = 0, other = 0;  // fma: a * b + c rounded once
  long sin = 0, cos = 0, tanh = 0, normal = 0, rcond = 0;
  long steps = 0, samples = 0;  // RK4 steps and control samples the run took
  OperationCount& operator+=(const OperationCount& o) {
    for (long OperationCount::*f :
         {&OperationCount::add, &OperationCount::mul, &OperationCount::fma, &OperationCount::div,
          &OperationCount::sqrt, &OperationCount::other, &OperationCount::sin, &OperationCount::cos,
          &OperationCount::tanh, &OperationCount::normal, &OperationCount::rcond,
          &OperationCount::steps, &OperationCount::samples})
      this->*f += o.*f;
    return *this;
  }
};
// One candidate on the counted lane: its result, and its operations added to `count`.
void run_counted(const Setup& setup, const Gains& gains, void* noise, LaneResult& out,
                 OperationCount& count);

}  // namespace ismc::lockstep
