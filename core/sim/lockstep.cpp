#include "core/sim/lockstep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <random>

#include "core/control/joint_pid.hpp"
#include "core/model/actuator.hpp"
#include "core/util/rng.hpp"

#include "core/util/errors.hpp"
#include "core/util/messages.hpp"

namespace ismc {
namespace {

lockstep::BodyModel body_model(const StewartModel& m) {
  const ModelParams& P = m.params();
  lockstep::BodyModel b{};
  for (int i = 0; i < kLegs; ++i)
    for (int c = 0; c < 3; ++c) {
      b.base[i][c] = m.geometry().base[i][c];
      b.platform[i][c] = m.geometry().platform[i][c];
    }
  b.platform_mass = P.platform_mass;
  for (int c = 0; c < 3; ++c) b.platform_inertia[c] = P.platform_inertia[c];
  b.m1 = P.lower_leg.mass;
  b.c1 = P.lower_leg.com_offset;
  b.m2 = P.upper_leg.mass;
  b.c2 = P.upper_leg.com_offset;
  b.inertia_transverse = P.lower_leg.inertia_transverse + P.upper_leg.inertia_transverse;
  b.massless_legs = P.massless_legs;
  b.gravity = P.gravity;
  b.viscous = P.friction.viscous;
  b.coulomb = P.friction.coulomb;
  b.coulomb_velocity = P.friction.coulomb_velocity;
  return b;
}

// The scalar loop's condition estimate (ClosedLoop::run checks it every 10 steps).
double rcond(const double* matrix) {
  return Eigen::PartialPivLU<Mat6>(Eigen::Map<const Mat6>(matrix)).rcond();
}

bool built(SimdSet s) {
#ifdef ISMC_HAVE_LOCKSTEP
  return s != SimdSet::none;
#else
  (void)s;
  return false;
#endif
}

bool runs_here(SimdSet s) {
  switch (s) {
    case SimdSet::none:
      return true;
    case SimdSet::sse2:
      return true;  // every x86-64 processor
    // the AVX2 and AVX-512 kernels use FMA instructions (lockstep_kernel.hpp's mul_add)
    case SimdSet::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdSet::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma");
  }
  return false;
}

// One instruction set's entry points (the closed loop, the model probe, the math probe and the
// unit's compiler); nulls if this build has no kernel for it.
struct Entries {
  lockstep::Kernel run = nullptr;
  lockstep::Probe probe = nullptr;
  lockstep::MathProbe math = nullptr;
  const char* (*compiler)() = nullptr;
};
Entries entries(SimdSet s) {
#ifdef ISMC_HAVE_LOCKSTEP
  switch (s) {
    case SimdSet::sse2:
      return {&lockstep::run_sse2, &lockstep::probe_sse2, &lockstep::math_sse2,
              &lockstep::compiler_sse2};
    case SimdSet::avx2:
      return {&lockstep::run_avx2, &lockstep::probe_avx2, &lockstep::math_avx2,
              &lockstep::compiler_avx2};
    case SimdSet::avx512:
      return {&lockstep::run_avx512, &lockstep::probe_avx512, &lockstep::math_avx512,
              &lockstep::compiler_avx512};
    case SimdSet::none:  // the plain one lane's math only (its run is LockstepLoop::run_one)
      return {nullptr, nullptr, &lockstep::math_one_lane};
  }
#endif
  (void)s;
  return {};
}
lockstep::Kernel kernel(SimdSet s) { return entries(s).run; }

SimulationResult to_result(const lockstep::LaneResult& r, const lockstep::Setup& sp) {
  SimulationResult out;
  out.t_end = r.t_end;
  struct Copy {
    void operator()(const char*, bool, Vec6& to, const double (&from)[6]) const {
      for (int a = 0; a < 6; ++a) to[a] = from[a];
    }
    void operator()(const char*, bool, double& to, double from) const { to = from; }
    void operator()(const char*, bool, long& to, long from) const { to = from; }
  };
  visit_metrics(Copy{}, out.metrics, r);
  // the lane's failure, as the scalar loop reports it
  using lockstep::Status;
  switch (r.status) {
    case Status::none:
      break;
    case Status::fk_failed:
      out.stop(SimulationFailure::fk_failed(r.t_fail, r.value, sp.fk_failure_residual));
      break;
    case Status::nonfinite_force:
      out.stop(SimulationFailure::nonfinite_force(r.t_fail));
      break;
    case Status::nonfinite_state:
      out.stop(SimulationFailure::nonfinite_state(r.t_end));
      break;
    case Status::leg_length:
      out.stop(SimulationFailure::leg_length(r.leg, r.value, sp.leg_length_min, sp.leg_length_max,
                                             r.t_end));
      break;
    case Status::condition:
      out.stop(SimulationFailure::condition(r.value, sp.max_jacobian_condition, r.t_end));
      break;
  }
  return out;
}

void copy(const Vec6& from, double (&to)[6]) {
  for (int i = 0; i < 6; ++i) to[i] = from[i];
}

// One lane's sensor-noise engine, as MeasurementChain draws it: seeded with measurement.seed.
struct LaneNoise {
  Rng rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  bool length = false, rate = false;
};
void draw(void* engine, double* length, double* rate) {
  LaneNoise& n = *static_cast<LaneNoise*>(engine);
  for (int i = 0; i < kLegs; ++i) {
    length[i] = n.length ? n.normal(n.rng) : 0.0;
    rate[i] = n.rate ? n.normal(n.rng) : 0.0;
  }
}

// A candidate's noise engine: every one starts from the seed, as its scalar run's would.
LaneNoise lane_noise(const lockstep::Setup& u, std::uint64_t seed) {
  LaneNoise noise;
  noise.rng.seed(seed);
  noise.length = u.length_noise > 0;
  noise.rate = u.rate_noise > 0;
  return noise;
}

// A lane's time series, as ClosedLoop::run logs it.
void log_sample(void* context, const lockstep::SampleLog& l) {
  TimeSeries& ts = *static_cast<TimeSeries*>(context);
  const auto vec = [](const double(&v)[6]) { return Vec6(Eigen::Map<const Vec6>(v)); };
  ts.t.push_back(l.t);
  ts.Xd.push_back(vec(l.Xd));
  ts.X.push_back(vec(l.X));
  ts.X_hat.push_back(vec(l.X_hat));
  ts.q.push_back(vec(l.q));
  ts.tau.push_back(vec(l.tau));
  ts.s.push_back(vec(l.s));
  ts.u1.push_back(vec(l.u1));
}

// The kernel's name of a controller; false if it has none.
bool law_of(const std::string& controller, lockstep::Law& law) {
  static const std::pair<const char*, lockstep::Law> kLaws[] = {
      {"task-ismc", lockstep::Law::task_ismc},
      {"smc", lockstep::Law::smc},
      {"ctc", lockstep::Law::ctc},
      {"hybrid-ismc", lockstep::Law::hybrid_ismc},
      {"pid", lockstep::Law::pid}};
  for (const auto& [name, l] : kLaws)
    if (controller == name) {
      law = l;
      return true;
    }
  return false;
}

}  // namespace

std::string to_string(SimdSet s) {
  switch (s) {
    case SimdSet::none:
      return "none";
    case SimdSet::sse2:
      return "sse2";
    case SimdSet::avx2:
      return "avx2";
    case SimdSet::avx512:
      return "avx512";
  }
  return "?";
}

std::string kernel_compilers() {
#ifdef ISMC_HAVE_LOCKSTEP
  const SimdSet s = simd_set();
  std::string out = "lock-step kernel: ";
  if (const auto compiler = entries(s).compiler) out += to_string(s) + " by " + compiler() + ", ";
  return out + "one lane with FMA by " + lockstep::compiler_one_lane_fma() +
         ", plain one lane by " + lockstep::compiler_one_lane_generic();
#else
  return "lock-step kernel: not in this build";
#endif
}

int lanes_of(SimdSet s) {
  switch (s) {
    case SimdSet::none:
      return 1;
    case SimdSet::sse2:
      return 2;
    case SimdSet::avx2:
      return 4;
    case SimdSet::avx512:
      return 8;
  }
  return 1;
}

SimdSet simd_set() {
  SimdSet best = SimdSet::none;
  for (SimdSet s : {SimdSet::sse2, SimdSet::avx2, SimdSet::avx512})
    if (built(s) && runs_here(s)) best = s;
  const char* env = std::getenv("ISMC_SIMD");
  if (!env || !*env) return best;
  for (SimdSet s : {SimdSet::none, SimdSet::sse2, SimdSet::avx2, SimdSet::avx512}) {
    if (to_string(s) != env) continue;
    if (static_cast<int>(s) > static_cast<int>(best))
      throw InputError(bad_value("environment variable ISMC_SIMD", "", env,
                                 "on this machine and build: none up to " + to_string(best)));
    return s;
  }
  throw InputError(
      bad_value("environment variable ISMC_SIMD", "", env, "none, sse2, avx2, avx512"));
}

std::string lockstep_unsupported(const LoopScenario& s, const std::string& controller) {
#ifndef ISMC_HAVE_LOCKSTEP
  return "this ismc was built without the lock-step evaluator (install the Debian package "
         "libxsimd-dev and configure with -DISMC_WITH_LOCKSTEP=ON)";
#endif
  lockstep::Law law;
  if (!law_of(controller, law))
    return "it serves task-ismc, smc, ctc, hybrid-ismc and pid, not " + controller;
  if (s.plant.engine != "closed-form")
    return "it simulates the closed-form plant, not plant.engine " + s.plant.engine;
  return {};
}

// What the reference rows are computed from.
struct ReferenceSource {
  PaperTrajectory trajectory;
  double h, dt_control;
  long control_every, samples;
  bool hold_compensation;

  // rows first to first + count - 1 (of 0 to samples), 18 doubles each, as ClosedLoop::run
  // computes them: a sample's next point is the following sample's own, at the same time
  template <typename Out>
  void rows(long first, long count, Out out) const {
    TrajectoryPoint ref = trajectory.at(static_cast<double>(first * control_every) * h);
    for (long k = first; k < first + count && k <= samples; ++k) {
      const long n = k * control_every;
      const TrajectoryPoint next = trajectory.at(static_cast<double>(n + control_every) * h);
      TrajectoryPoint row = ref;
      if (hold_compensation) row.Xdd = (next.Xd - ref.Xd) / dt_control;
      for (const Vec6* v : {&row.X, &row.Xd, &row.Xdd}) out = std::copy_n(v->data(), 6, out);
      ref = next;
    }
  }
};

// One run's block of reference rows (lockstep::Setup::reference_row), refilled as it goes; its
// buffer is taken at the first row asked for (a run on the whole reference never asks).
struct ReferenceBlocks {
  static constexpr long kRows = 1024;  // 144 KB: stays in the cache beside the kernel's state
  const ReferenceSource* source = nullptr;
  long first = -1;
  std::vector<double> rows;

  static const double* row(void* context, long k) {
    auto& b = *static_cast<ReferenceBlocks*>(context);
    if (b.first < 0 || k < b.first || k >= b.first + kRows) {
      if (b.rows.empty()) b.rows.resize(18 * kRows);
      b.first = k - k % kRows;
      b.source->rows(b.first, kRows, b.rows.data());
    }
    return b.rows.data() + 18 * (k - b.first);
  }
};

LockstepLoop::LockstepLoop(const ClosedLoop& loop, const std::string& controller, double duration,
                           Reference reference)
    : nominal_(loop.nominal()), context_(control_context(loop.scenario())) {
  const LoopScenario& s = loop.scenario();
  const SimulationParams& sp = s.simulation;
  const double h = sp.step;
  const long steps = std::lround((duration > 0 ? duration : s.trajectory.duration) / h);
  const double dt_control = h * sp.control_every;
  // the reference of every control sample, as ClosedLoop::run computes it
  const long samples = (steps + sp.control_every - 1) / sp.control_every;
  auto source = std::make_shared<const ReferenceSource>(ReferenceSource{
      loop.trajectory(), h, dt_control, sp.control_every, samples, sp.hold_compensation});
  if (reference == Reference::whole) {
    // appended, not zero-filled first (fresh memory is dear: core/util/large_pages.hpp)
    reference_.reserve(static_cast<std::size_t>(18 * (samples + 1)));
    source->rows(0, samples + 1, std::back_inserter(reference_));
  } else {
    source_ = std::move(source);
  }
  lockstep::Setup& u = setup_;
  if (!law_of(controller, u.law))
    throw InputError("the lock-step evaluator has no control law '" + controller + "'");
  u.plant = body_model(loop.plant());
  u.nominal = body_model(loop.nominal());
  u.step = h;
  u.steps = steps;
  u.control_every = sp.control_every;
  u.control_period = dt_control;
  u.hold = control_context(s).hold_compensation ? dt_control : 0.0;
  u.leg_length_min = sp.leg_length_min;
  u.leg_length_max = sp.leg_length_max;
  u.max_jacobian_condition = sp.max_jacobian_condition;
  // measurement.exact: the controller sees the true state, no sensor and no estimator
  // (MeasurementChain::sample)
  const bool exact = s.measurement.exact;
  u.exact_measurement = exact;
  u.quantization = exact ? 0.0 : s.measurement.length_quantization;
  u.fk_iterations = s.measurement.fk_iterations;
  u.fk_tolerance = s.measurement.fk_tolerance;
  u.fk_failure_residual = s.measurement.fk_failure_residual;
  u.length_noise = exact ? 0.0 : s.measurement.length_noise;
  u.rate_noise = exact ? 0.0 : s.measurement.rate_noise;
  u.draw = &draw;
  // the actuator's constants as LegActuators::step computes them
  const ActuatorParams& act = s.plant.actuator;
  u.actuator = act.enabled();
  const double T = act.time_constant();
  u.actuator_decay = std::exp(-h / T);
  u.actuator_T_over_h = T / h;
  u.actuator_one_minus_decay = 1.0 - u.actuator_decay;
  u.force_limit = act.force_limit;
  u.rate_change_limit = act.rate_limit * h;
  noise_seed_ = s.measurement.seed;
  u.reference = source_ ? nullptr : reference_.data();
  for (int i = 0; i < 6; ++i) u.initial_offset[i] = sp.initial_offset[i];
  u.rcond = &rcond;
}

LaneMath probe_lane_math(const std::vector<double>& x, SimdSet set) {
  const lockstep::MathProbe probe = entries(set).math;
  if (!probe || !runs_here(set))
    throw InputError("the lock-step evaluator is not available (" + to_string(set) + ")");
  LaneMath out;
  out.sin.resize(x.size());
  out.cos.resize(x.size());
  out.tanh.resize(x.size());
  probe(x.data(), static_cast<int>(x.size()), out.sin.data(), out.cos.data(), out.tanh.data());
  return out;
}

std::vector<lockstep::ProbeResult> probe_model(const StewartModel& model, double h,
                                               const std::vector<lockstep::ProbeState>& states,
                                               SimdSet set) {
  const lockstep::Probe probe = entries(set).probe;
  if (!probe) throw InputError("the lock-step evaluator is not available (" + to_string(set) + ")");
  const lockstep::BodyModel body = body_model(model);
  const int width = lanes_of(set);
  std::vector<lockstep::ProbeResult> out(states.size());
  for (std::size_t begin = 0; begin < states.size(); begin += width) {
    const int n = static_cast<int>(std::min<std::size_t>(width, states.size() - begin));
    probe(body, h, &states[begin], n, &out[begin]);
  }
  return out;
}

bool LockstepLoop::parameters(const ControllerPrototype& proto, const std::vector<int>& bound,
                              const double* values, LaneParameters& out) const {
  switch (setup_.law) {
    case lockstep::Law::task_ismc:
    case lockstep::Law::hybrid_ismc:
      out = IsmcGains{};
      return parameters_as(proto, bound, values, std::get<IsmcGains>(out), nullptr);
    case lockstep::Law::smc:
      out = SmcGains{};
      return parameters_as(proto, bound, values, std::get<SmcGains>(out), nullptr);
    case lockstep::Law::ctc:
      out = PdGains{};
      return parameters_as(proto, bound, values, std::get<PdGains>(out), nullptr);
    case lockstep::Law::pid:
      out = PidGains{};
      return parameters_as(proto, bound, values, std::get<PidGains>(out), nullptr);
  }
  return false;
}

lockstep::Gains LockstepLoop::lane_gains(const LaneParameters& p) const {
  lockstep::Gains l{};
  // the ControlSignals defaults where a law has no such parameter (C2 = 1)
  for (int i = 0; i < 6; ++i) l.C2[i] = 1.0;
  if (const auto* g = std::get_if<IsmcGains>(&p)) {
    copy(g->pd.Kp, l.Kp);
    copy(g->pd.Kd, l.Kd);
    copy(g->C1, l.C1);
    copy(g->C2, l.C2);
    copy(g->K, l.K);
    l.phi = g->phi;
  } else if (const auto* g = std::get_if<SmcGains>(&p)) {
    copy(g->Lambda, l.Lambda);
    copy(g->K, l.K);
    l.phi = g->phi;
  } else if (const auto* g = std::get_if<PdGains>(&p)) {
    copy(g->Kp, l.Kp);
    copy(g->Kd, l.Kd);
  } else if (const auto* g = std::get_if<PidGains>(&p)) {
    const JointPidGains leg = joint_pid_gains(*g, nominal_, context_.home_heave);
    copy(leg.kp, l.kp);
    copy(leg.kd, l.kd);
    copy(leg.ki, l.ki);
  }
  return l;
}

std::vector<SimulationResult> LockstepLoop::run(const std::vector<IsmcGains>& gains,
                                                SimdSet set) const {
  return run(std::vector<LaneParameters>(gains.begin(), gains.end()), set);
}

std::vector<SimulationResult> LockstepLoop::run(const std::vector<LaneParameters>& candidates,
                                                SimdSet set) const {
  const lockstep::Kernel widest = kernel(set);
  if (!widest)
    throw InputError("the lock-step evaluator is not available (" + to_string(set) + ")");
  const int width = lanes_of(set);
  std::vector<SimulationResult> out;
  out.reserve(candidates.size());
  std::vector<lockstep::Gains> lanes(static_cast<std::size_t>(width));
  std::vector<lockstep::LaneResult> results(static_cast<std::size_t>(width));
  std::vector<LaneNoise> noise(static_cast<std::size_t>(width));
  std::vector<void*> engines(static_cast<std::size_t>(width));
  for (std::size_t begin = 0; begin < candidates.size(); begin += width) {
    const int n = static_cast<int>(std::min<std::size_t>(width, candidates.size() - begin));
    // a part-filled group on AVX2 when that holds it (a lane's result does not depend on the set):
    // on the AVX-512 machine of results/scaling a pack costs 380 ms on AVX-512 (8 lanes), 334 on
    // AVX2 (4) and 458 on SSE2 (2), so SSE2 runs only what is asked of it
    SimdSet use = set;
    if (set == SimdSet::avx512 && n <= lanes_of(SimdSet::avx2)) use = SimdSet::avx2;
    for (int i = 0; i < n; ++i) {
      lanes[i] = lane_gains(candidates[begin + i]);
      noise[i] = lane_noise(setup_, noise_seed_);
      engines[i] = &noise[i];
    }
    ReferenceBlocks blocks;
    kernel(use)(run_setup(blocks), lanes.data(), engines.data(), n, results.data());
    for (int i = 0; i < n; ++i) out.push_back(to_result(results[i], setup_));
  }
  return out;
}

lockstep::Setup LockstepLoop::run_setup(ReferenceBlocks& blocks) const {
  lockstep::Setup u = setup_;
  if (source_) {
    blocks.source = source_.get();
    u.reference_row = &ReferenceBlocks::row;
    u.reference_context = &blocks;
  }
  return u;
}

SimulationResult LockstepLoop::run_one(const LaneParameters& candidate, long log_every) const {
#ifdef ISMC_HAVE_LOCKSTEP
  const lockstep::Gains gains = lane_gains(candidate);
  LaneNoise noise = lane_noise(setup_, noise_seed_);
  TimeSeries series;
  lockstep::Observer log;
  log.every = log_every;
  log.log = &log_sample;
  log.context = &series;
  if (log_every > 0)
    series.reserve(static_cast<std::size_t>(setup_.steps / setup_.control_every / log_every + 2));
  lockstep::LaneResult lane;
  ReferenceBlocks blocks;
  lockstep::run_one_lane(run_setup(blocks), gains, &noise, lane, log_every > 0 ? &log : nullptr);
  SimulationResult out = to_result(lane, setup_);
  out.series = std::move(series);
  return out;
#else
  (void)candidate;
  (void)log_every;
  throw InputError("the lock-step evaluator is not available in this build");
#endif
}

SimulationResult LockstepLoop::run_one_without_fma(const LaneParameters& candidate) const {
#ifdef ISMC_HAVE_LOCKSTEP
  const lockstep::Gains gains = lane_gains(candidate);
  LaneNoise noise = lane_noise(setup_, noise_seed_);
  lockstep::LaneResult lane;
  ReferenceBlocks blocks;
  lockstep::run_one_lane_generic(run_setup(blocks), gains, &noise, lane, nullptr);
  return to_result(lane, setup_);
#else
  (void)candidate;
  throw InputError("the lock-step evaluator is not available in this build");
#endif
}

lockstep::OperationCount LockstepLoop::count_operations(const LaneParameters& candidate,
                                                        SimulationResult* result) const {
  lockstep::OperationCount count;
#ifdef ISMC_HAVE_LOCKSTEP
  const lockstep::Gains gains = lane_gains(candidate);
  LaneNoise noise = lane_noise(setup_, noise_seed_);
  lockstep::LaneResult lane;
  ReferenceBlocks blocks;
  lockstep::run_counted(run_setup(blocks), gains, &noise, lane, count);
  if (result) *result = to_result(lane, setup_);
#else
  (void)candidate;
  (void)result;
  throw InputError("the lock-step evaluator is not available in this build");
#endif
  return count;
}

}  // namespace ismc
