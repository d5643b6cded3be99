#pragma once
// Controller parameter sets with their schema (docs/control.md#paper-gains). Defaults are the
// paper's gains (eq. 43-47); every value can be set under `controllers.<name>` in a scenario.
#include "core/util/schema.hpp"

namespace ismc {

inline Vec6 paper_C1() { return (Vec6() << 117, 113, 87, 155, 157, 150).finished(); }
inline Vec6 paper_K() { return (Vec6() << 7983, 7218, 13074, 6563, 8468, 6739).finished(); }

struct PdGains {
  Vec6 Kp = Vec6::Constant(4e4);  // 1/s^2
  Vec6 Kd = Vec6::Constant(400);  // 1/s
};

struct IsmcGains {
  PdGains pd;
  Vec6 C1 = paper_C1();    // surface gain on the position error
  Vec6 C2 = Vec6::Ones();  // surface gain on the rate error (paper: identity)
  Vec6 K = paper_K();      // switching gain: task wrench (N, N m) or leg force (N)
  double phi = 1.0;        // boundary layer of s/(|s| + phi); 0: the sign law s/|s|
};

struct SmcGains {
  Vec6 Lambda = paper_C1();  // s = e_dot + Lambda e
  Vec6 K = paper_K();
  double phi = 1.0;
};

struct PidGains {
  PdGains pd;              // task-equivalent bandwidth, scaled per leg by the joint inertia
  double ki_ratio = 20.0;  // Ki = ki_ratio * Kp, 1/s
};

template <class V>
void visit(V& v, PdGains& g) {
  v.field("Kp", g.Kp, positive());
  v.field("Kd", g.Kd, positive());
}
template <class V>
void visit(V& v, IsmcGains& g) {
  visit(v, g.pd);
  v.field("C1", g.C1, nonnegative());
  v.field("C2", g.C2, positive());
  v.field("K", g.K, nonnegative());
  v.field("phi", g.phi, nonnegative());
}
template <class V>
void visit(V& v, SmcGains& g) {
  v.field("Lambda", g.Lambda, positive());
  v.field("K", g.K, nonnegative());
  v.field("phi", g.phi, nonnegative());
}
template <class V>
void visit(V& v, PidGains& g) {
  visit(v, g.pd);
  v.field("ki_ratio", g.ki_ratio, nonnegative());
}

}  // namespace ismc
