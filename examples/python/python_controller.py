#!/usr/bin/python3
"""A controller written in Python, benchmarked against the built-ins.

PyComputedTorque is method §5's `ct` (computed torque with the fixed initial
model: F = Y(q, q̇, r_d) Θ̂_0, r_d = q̈N + K1 e + K2 ė) in a few lines of NumPy
over the plant's regressor. It runs beside the built-in ct, pd and rfpt-maidcr
on the same scenario; the table shows that it gives ct's numbers and what a
cycle costs in Python.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/python_controller.py \
      [--scenario disturbed] [--duration 2]
"""
import argparse

import numpy as np

import rfptbench


class PyComputedTorque(rfptbench.Controller):
    """Computed torque with the initial model, in Python"""
    name = "py-ct"
    gains = [{"name": "lambda", "unit": "1/s", "meaning": "K1 = Λ², K2 = 2Λ",
              "default_value": 10.0, "min": 0.0, "min_exclusive": True}]

    def reset(self, plant, gains):
        lam = gains["lambda"]
        self.k1, self.k2 = lam * lam, 2.0 * lam
        self.plant = plant
        self.theta0 = np.array(plant.theta0)
        self.y = np.empty((plant.n_axes, plant.n_params))  # reused every cycle

    def compute(self, obs, out):
        e = obs.q_nominal - obs.q
        ed = obs.qd_nominal - obs.qd
        out.r_desired[:] = obs.qdd_nominal + self.k1 * e + self.k2 * ed
        out.r[:] = out.r_desired
        self.plant.regressor(obs.q, obs.qd, obs.qd, out.r_desired, out=self.y)
        out.force[:] = self.y @ self.theta0
        out.theta_hat[:] = self.theta0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenario", default="disturbed")
    ap.add_argument("--duration", type=float, default=2.0)
    args = ap.parse_args()

    results = rfptbench.compare(args.scenario,
                                [PyComputedTorque(), "ct", "pd", "rfpt-maidcr"],
                                duration=args.duration, jobs=1)
    print(f"{args.scenario}, first {args.duration:g} s")
    print(f"{'controller':<14}{'rms_e [m]':>12}{'rms_F [N]':>12}{'µs/cycle':>10}")
    for r in results:
        s = r.summary
        print(f"{r.controller:<14}{s['rms_e']:>12.4e}{s['rms_F']:>12.4e}"
              f"{s['timing']['ns_per_step'] / 1000:>10.2f}")
    mine, ct = results[0].summary, results[1].summary
    print(f"py-ct vs ct: rms_e relative difference "
          f"{abs(mine['rms_e'] - ct['rms_e']) / ct['rms_e']:.1e}")


if __name__ == "__main__":
    main()
