#include "core/model/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace ismc {
namespace {

// A (1 - exp(-pi t)) * {sin|cos}(w t) with derivatives.
struct Value {
  double v, d, dd;
};

Value ramped(double A, double w, double t, bool use_cos, double phase = 0.0) {
  const double ex = std::exp(-kPi * t);
  const double E = 1.0 - ex, Ed = kPi * ex, Edd = -kPi * kPi * ex;
  const double s = std::sin(w * t + phase), c = std::cos(w * t + phase);
  // f = sin or cos of (w t); f' and f'' accordingly
  const double f = use_cos ? c : s;
  const double fd = use_cos ? -w * s : w * c;
  const double fdd = -w * w * f;
  return {A * E * f, A * (Ed * f + E * fd), A * (Edd * f + 2.0 * Ed * fd + E * fdd)};
}

// The paper's amplitude on each pose axis (x, y, z, alpha, beta, gamma); z: the heave
// oscillation's initial amplitude.
Vec6 paper_amplitudes(const TrajectoryParams& p) {
  Vec6 a;
  a << 0.5, 0.5, 0.02, 0.0, 0.5, p.gamma0;
  return a;
}

}  // namespace

PaperTrajectory::PaperTrajectory(const TrajectoryParams& p) : p_(p) {
  if (p_.kind != TrajectoryKind::random) return;
  // one generator, drawn in a fixed order (axis by axis, component by component), so a seed
  // names one trajectory on every machine: std::mt19937_64 is specified bit for bit, and the
  // uniform draws are made from its raw output here rather than by a library distribution
  std::mt19937_64 rng(p_.seed);
  auto u01 = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const Vec6 amp = paper_amplitudes(p_);
  for (int axis : {0, 1, 2, 4, 5}) {
    double weights = 0;
    std::vector<Component> axis_components;
    for (int k = 0; k < p_.components; ++k) {
      const double f = p_.bandwidth * (1.0 - u01());  // (0, bandwidth]
      const double weight = 0.5 + u01();
      axis_components.push_back({axis, weight, 2.0 * kPi * f, 2.0 * kPi * u01()});
      weights += weight;
    }
    // scaled so that the amplitudes sum (a bound on the excursion) to the paper's amplitude on
    // this axis (times scale): the platform stays within the paper's range of motion per axis
    const double norm = p_.scale * amp[axis] / weights;
    for (auto& c : axis_components) {
      c.a *= norm;
      components_.push_back(c);
    }
  }
}

TrajectoryPoint PaperTrajectory::at(double t) const {
  switch (p_.kind) {
    case TrajectoryKind::step_hold:
      return step_hold(t);
    case TrajectoryKind::random:
      return random(t);
    case TrajectoryKind::paper:
      break;
  }
  return paper(t);
}

TrajectoryPoint PaperTrajectory::step_hold(double t) const {
  // the offsets visited, cyclically (rest between axes keeps every step a single-axis move)
  static const double kSteps[][6] = {
      {0.1, 0, 0, 0, 0, 0},  {0, 0, 0, 0, 0, 0}, {0, 0.1, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0},
      {0, 0, 0.05, 0, 0, 0}, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0.1, 0}, {0, 0, 0, 0, 0, 0},
      {0, 0, 0, 0, 0, 0.2},  {0, 0, 0, 0, 0, 0}};
  constexpr int kCount = sizeof(kSteps) / sizeof(kSteps[0]);
  const double period = p_.rise + p_.hold;
  const long k = t <= 0 ? 0 : static_cast<long>(std::floor(t / period));
  const double tau = t <= 0 ? 0.0 : std::min((t - static_cast<double>(k) * period) / p_.rise, 1.0);
  const double* to = kSteps[k % kCount];
  const double* from = k == 0 ? kSteps[kCount - 1] : kSteps[(k - 1) % kCount];
  // quintic blend 10 tau^3 - 15 tau^4 + 6 tau^5 and its derivatives in t
  const double b = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  const double bd = (tau < 1 && t > 0) ? 30 * tau * tau * (1 - tau) * (1 - tau) / p_.rise : 0.0;
  const double bdd =
      (tau < 1 && t > 0) ? 60 * tau * (1 - tau) * (1 - 2 * tau) / (p_.rise * p_.rise) : 0.0;
  TrajectoryPoint out;
  for (int i = 0; i < 6; ++i) {
    const double delta = p_.scale * (to[i] - from[i]);
    out.X[i] = p_.scale * from[i] + delta * b;
    out.Xd[i] = delta * bd;
    out.Xdd[i] = delta * bdd;
  }
  out.X[2] += p_.h0;
  return out;
}

TrajectoryPoint PaperTrajectory::random(double t) const {
  TrajectoryPoint out;
  out.X.setZero();
  out.Xd.setZero();
  out.Xdd.setZero();
  for (const auto& c : components_) {
    const Value v = ramped(c.a, c.w, t, false, c.phase);
    out.X[c.axis] += v.v;
    out.Xd[c.axis] += v.d;
    out.Xdd[c.axis] += v.dd;
  }
  out.X[2] += p_.h0;
  return out;
}

TrajectoryPoint PaperTrajectory::paper(double t) const {
  TrajectoryPoint out;
  const double wxy = 1.88 * kPi;
  const double A = p_.scale, ph0 = p_.phase;  // (1 and 0: the paper's, bit for bit)
  const Value x = ramped(A * 0.5, wxy, t, true, ph0);
  const Value y = ramped(A * 0.5, wxy, t, false, ph0);
  const Value b = ramped(A * 0.5, 0.86 * kPi, t, false, ph0);
  const Value g = ramped(A * p_.gamma0, 0.74 * kPi, t, false, ph0);
  // z = h0 + a(t) sin(phi(t)), a = 0.02/(1+0.9t), phi = 2 pi t (0.1 + 5.9 t)/10.5 + pi/24
  const double u = 1.0 + 0.9 * t;
  const double a = A * 0.02 / u, ad = A * -0.018 / (u * u), add = A * 0.0324 / (u * u * u);
  const double k = 2.0 * kPi / 10.5;
  const double ph = k * (0.1 * t + 5.9 * t * t) + kPi / 24.0;
  const double phd = k * (0.1 + 11.8 * t), phdd = k * 11.8;
  const double s = std::sin(ph), c = std::cos(ph);
  const Value z{p_.h0 + a * s, ad * s + a * c * phd,
                add * s + 2.0 * ad * c * phd + a * (-s * phd * phd + c * phdd)};
  const Value axes[6] = {x, y, z, {0, 0, 0}, b, g};
  for (int i = 0; i < 6; ++i) {
    out.X[i] = axes[i].v;
    out.Xd[i] = axes[i].d;
    out.Xdd[i] = axes[i].dd;
  }
  return out;
}

}  // namespace ismc
