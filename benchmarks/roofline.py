#!/usr/bin/env python3
"""A roofline-style estimate of the lock-step kernel: its counted work per control step against
the core's measured throughput for each kind of operation (docs/performance.md#floating-point-work).

  bench_peak --benchmark_repetitions=3 --benchmark_out=peak.json
  bench_fitness --benchmark_filter='BM_PaperKernelRoofline' --benchmark_repetitions=3 --benchmark_out=kernel.json
  benchmarks/roofline.py peak.json kernel.json

The kernel's work is exact (BM_PaperKernelRoofline counts it on the one-lane kernel); the time of
a pack step is the measured batch time of the same 8 candidates on the widest instruction set. Each
kind of work gets the time it would take alone at the measured peak (additions and
multiplications at BM_PeakAvx2AddMul's rate, divisions and square roots at BM_PeakAvx2Div's, the
C library's sine-cosine pairs at BM_LibmSinCos's, one lane at a time). Their sum is a bound that
assumes no overlap between kinds; the largest alone is the bound with perfect overlap.

Evaluator version 1 called the C library's sine and cosine once per lane (the counter
libm_per_lane_step, timed at the C library's rate). Version 2 computes them on the lanes
(core/sim/lane_math.hpp): their operations are among the additions, multiplications and divisions,
and lane_math_per_lane_step only says how many evaluations they are, so they get no time of their
own. Version 4 fuses multiplications with additions (fma_per_lane_step, two floating-point
operations each): they get the time of FMA instructions at BM_PeakAvx2Fma's rate.
"""
import json
import re
import sys


def medians(path):
    with open(path) as f:
        d = json.load(f)
    out = {}
    for b in d["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"].split("/")[0]] = b
    return out, d["context"]


def main(peak_path, kernel_path):
    peak, ctx = medians(peak_path)
    kernel, _ = medians(kernel_path)
    r = kernel["BM_PaperKernelRoofline"]
    lanes = int(re.search(r"(\d+) lanes", r["label"]).group(1))
    own_math = "lane_math_per_lane_step" in r  # evaluator version 2
    calls = "lane_math_per_lane_step" if own_math else "libm_per_lane_step"
    per_lane = {k: r[k] for k in ("add_per_lane_step", "mul_per_lane_step", "div_per_lane_step",
                                  "sqrt_per_lane_step", "other_per_lane_step",
                                  "flop_per_lane_step")}
    per_lane["fma_per_lane_step"] = r.get("fma_per_lane_step", 0.0)  # version 4
    per_lane["calls"] = r[calls]
    achieved = r["FLOPS"]
    step = lanes * per_lane["flop_per_lane_step"] / achieved  # seconds per pack step
    addmul_rate = peak["BM_PeakAvx2AddMul"]["FLOPS"]
    vdiv_rate = peak["BM_PeakAvx2Div"]["vdiv"]
    sincos_rate = peak["BM_LibmSinCos"]["sincos"]
    t_addmul = lanes * (per_lane["add_per_lane_step"] + per_lane["mul_per_lane_step"]) / addmul_rate
    fma_rate = peak["BM_PeakAvx2Fma"]["FLOPS"] / 2 if "BM_PeakAvx2Fma" in peak else None
    t_fma = lanes * per_lane["fma_per_lane_step"] / fma_rate if fma_rate else 0.0
    t_div = (per_lane["div_per_lane_step"] + per_lane["sqrt_per_lane_step"]) / vdiv_rate
    t_libm = 0.0 if own_math else lanes * (per_lane["calls"] / 2) / sincos_rate
    bound_serial = t_addmul + t_fma + t_div + t_libm
    bound_overlap = max(t_addmul, t_fma, t_div, t_libm)
    us = 1e6
    print(f"{ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, "
          f"{r['label']}\n")
    print("Work of one control step of one lane (paper scenario, task-space ISMC):\n")
    calls_name = ("sine, cosine, tanh (the kernel's own, in the operations)" if own_math
                  else "C library calls")
    print("| additions | multiplications | fused multiply-adds | divisions | square roots | "
          f"other lane ops | {calls_name} | floating-point operations |\n"
          "|---|---|---|---|---|---|---|---|")
    print("| {add_per_lane_step:.0f} | {mul_per_lane_step:.0f} | {fma_per_lane_step:.0f} | "
          "{div_per_lane_step:.0f} | {sqrt_per_lane_step:.0f} | {other_per_lane_step:.0f} | "
          "{calls:.1f} | {flop_per_lane_step:.0f} |".format(**per_lane))
    mhz = ctx["mhz_per_cpu"]
    print("\nThe core's measured peaks (medians):\n")
    print("| operation | rate | per cycle or call |\n|---|---|---|")
    print(f"| 4-wide additions and multiplications (no FMA) | {addmul_rate / 1e9:.2f} GFLOP/s | "
          f"{addmul_rate / (mhz * 1e6):.2f} flops per cycle at {mhz} MHz |")
    if fma_rate:
        print(f"| 4-wide fused multiply-adds | {2 * fma_rate / 1e9:.2f} GFLOP/s | "
              f"{2 * fma_rate / (mhz * 1e6):.2f} flops per cycle at {mhz} MHz |")
    print(f"| 4-wide divisions | {vdiv_rate / 1e6:.1f} M/s | "
          f"{mhz * 1e6 / vdiv_rate:.2f} cycles each |")
    print(f"| C library sine and cosine of one double | {sincos_rate / 1e6:.1f} M pairs/s | "
          f"{1e9 / sincos_rate:.2f} ns per pair |")
    if "BM_PaperBatchOf8" in kernel:
        by_path = {}
        for b in json.load(open(kernel_path))["benchmarks"]:
            if b.get("aggregate_name") in ("median", "stddev") and \
                    b["run_name"].startswith("BM_PaperBatchOf8/"):
                by_path[(b["run_name"].split("/")[1], b["aggregate_name"])] = b["cpu_time"]
        scalar, packed = by_path[("lockstep:0", "median")], by_path[("lockstep:1", "median")]
        print(f"\nBM_PaperBatchOf8 (CPU ms per 8 candidates): scalar {scalar:.0f} "
              f"(sd {by_path[('lockstep:0', 'stddev')]:.1f}), lock-step {packed:.0f} "
              f"(sd {by_path[('lockstep:1', 'stddev')]:.1f}), scalar / lock-step "
              f"{scalar / packed:.2f}")
    print(f"\nOne pack step ({lanes} lanes) against the core's measured peaks:\n")
    print("| | time per pack step (us) | share of the measured step |\n|---|---|---|")
    print(f"| measured (BM_PaperKernelRoofline) | {step * us:.2f} | 100 % |")
    rows = [("additions and multiplications at the add/multiply peak", t_addmul)]
    if fma_rate:
        rows.append(("fused multiply-adds at the FMA peak", t_fma))
    rows.append(("divisions and square roots at the division peak", t_div))
    if not own_math:
        rows.append(("sines and cosines at the C library's rate", t_libm))
    rows += [("sum (no overlap between kinds)", bound_serial),
             ("largest alone (perfect overlap)", bound_overlap)]
    for name, t in rows:
        print(f"| {name} | {t * us:.2f} | {100 * t / step:.0f} % |")
    top = max(addmul_rate, 2 * fma_rate) if fma_rate else addmul_rate
    print(f"\nAchieved {achieved / 1e9:.2f} GFLOP/s against {top / 1e9:.2f} GFLOP/s "
          f"measured {'FMA' if fma_rate and 2 * fma_rate > addmul_rate else 'add/multiply'} peak "
          f"({100 * achieved / top:.0f} %); "
          f"the kernel runs at {100 * bound_serial / step:.0f} % of the no-overlap bound "
          f"(at most {step / bound_serial:.2f}x left without removing work).")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
