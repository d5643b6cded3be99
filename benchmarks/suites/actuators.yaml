# Does the optimum of the surface design move inside the box when the legs' actuators lag (issue
# 23 item 5, docs/model.md#actuators)? The paper's GA, 3 seeds, 420 evaluations, on two problems,
# each with ideal legs and with first-order force lags of 100 Hz (an electric ball-screw leg) and
# 70 Hz, both with a 10 kN force limit. 70 Hz is near the edge of stability at the paper's gains:
# with the limit, the paper's gains run at 70 Hz (RMSE within 11 % of ideal legs) and fail at
# 60 Hz (Jacobian condition above 1000 at 4.9 s), so a reference run for the weights exists:
#   paper: the paper's problem (C1 and K in the paper box, the 10 s task, fitness c_s x u_m with
#     the weights of the paper's gains on each plant);
#   tracking-chattering: C1, K and phi (13 variables), 1 s, deviation x chattering.
# Every evaluation runs on the lock-step path (it serves the actuator lag). About 12 minutes on
# 2 cores of AVX2; the active bounds of each best design are in its result.json:
#   ismc bench suite --suite benchmarks/suites/actuators.yaml --out results/suites/actuators
name: actuators
budget: 420
seeds: [1, 2, 3]
threads: 2
designers: [ga]
problems:
  - {name: paper-ideal, scenario: ../../experiments/scenarios/paper.yaml}
  - {name: paper-100Hz, scenario: ../../experiments/scenarios/paper.yaml,
     set: ["plant.actuator={model: first-order, bandwidth: 100, force_limit: 10000}"]}
  - {name: paper-70Hz, scenario: ../../experiments/scenarios/paper.yaml,
     set: ["plant.actuator={model: first-order, bandwidth: 70, force_limit: 10000}"]}
  - {name: tracking-chattering-ideal, scenario: ../../experiments/scenarios/tracking-chattering.yaml}
  - {name: tracking-chattering-100Hz, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["plant.actuator={model: first-order, bandwidth: 100, force_limit: 10000}"]}
  - {name: tracking-chattering-70Hz, scenario: ../../experiments/scenarios/tracking-chattering.yaml,
     set: ["plant.actuator={model: first-order, bandwidth: 70, force_limit: 10000}"]}
