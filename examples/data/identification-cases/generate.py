#!/usr/bin/python3
"""Synthetic "measured" records of the ref. 004 quarter car with undeclared suspension effects.

Each case is a quarter car whose suspension (or, in one case, body) carries an effect that the
nominal linear model (ks*x + cs*v) does not declare. The records exist to check that the
identification loop names each effect, so this generator shares no code with the project: it
integrates the truth with scipy.integrate.solve_ivp.

    /usr/bin/python3 generate.py [--seconds S] [--rate HZ] [--out DIR]
    /usr/bin/python3 generate.py --check control_a      # max_step convergence check, writes nothing

Writes <case>.csv (t,road,body_acc,susp_travel) for every case and truth.json.
Needs Debian's python3-numpy and python3-scipy (apt-get install python3-numpy python3-scipy).
"""
import argparse
import json
import math
import os
import time

import numpy as np
from scipy.integrate import solve_ivp

# Ref. 004 quarter car (SI). ks and cs are the truth values the identification should recover.
MS, MU, KS, CS, KT, CT = 395.0, 38.0, 26000.0, 3000.0, 290000.0, 3100.0

ROAD_RMS = 0.015          # m
ROAD_SINES = 60
ROAD_BAND = (0.5, 15.0)   # Hz
FADE_IN = 1.0             # s: the record starts at rest, so the road must too
NOISE_FRACTION = 0.02     # noise RMS / clean output RMS
RTOL, ATOL = 1e-9, 1e-12
MAX_STEP_DIVISOR = 4      # max_step = sample interval / this


# ---------------------------------------------------------------------------------------------
# Effect laws. A suspension law gets deflection x (extension +), rate v and its internal states
# q, and returns (force added to ks*x + cs*v, tension positive; dq/dt).
# ---------------------------------------------------------------------------------------------

def compression_stop_force(x, gc, kc):
    # Quadratic contact: force and its slope are both zero at first touch (C1), like a foam stop.
    return -kc * (-x - gc) ** 2 if x < -gc else 0.0


def rebound_stop_force(x, ge, ke):
    return ke * (x - ge) ** 2 if x > ge else 0.0


def two_sided_stops(x, v, q, p):
    return compression_stop_force(x, p["gc"], p["kc"]) + rebound_stop_force(x, p["ge"], p["ke"]), ()


def rebound_stop(x, v, q, p):
    return rebound_stop_force(x, p["ge"], p["ke"]), ()


def free_play(x, v, q, p):
    # The spring acts on dz(x, b) instead of x; subtracting ks*clip(x) from ks*x gives exactly that.
    return -KS * min(max(x, -p["b"]), p["b"]), ()


def air_spring(x, v, q, p):
    # Polytropic gas column of height h; ks*h/kappa keeps the rate at x = 0 equal to ks, so only
    # the curvature (stiffer in compression, softer in rebound) is the undeclared part.
    h, kappa = p["h"], p["kappa"]
    gas = -(KS * h / kappa) * ((1.0 + x / h) ** (-kappa) - 1.0)
    return gas - KS * x, ()


def bouc_wen(x, v, q, p):
    # n = 2 Bouc-Wen: z saturates at (beta + gamma)^(-1/n), so kbw*z is a smooth stick-slip loop.
    (z,) = q
    n, beta, gamma = p["n"], p["beta"], p["gamma"]
    dz = v - beta * abs(v) * abs(z) ** (n - 1) * z - gamma * v * abs(z) ** n
    return p["kbw"] * z, (dz,)


def digressive(x, v, q, p):
    # Extra low-speed damping d that blows off above the knee speed vk.
    return p["d"] * min(max(v, -p["vk"]), p["vk"]), ()


def friction(x, v, q, p):
    return p["F0"] * math.tanh(v / p["v0"]), ()


def cubic(x, v, q, p):
    return p["k3"] * x ** 3, ()


def xv_damping(x, v, q, p):
    # Damping that grows with extension: not a lumped spring, stop, damper or friction element.
    return p["c2"] * x * v, ()


def no_effect(x, v, q, p):
    return 0.0, ()


# A body attachment gets the body's zb, vb and its own states q, and returns
# (force on the body, dq/dt).

def tuned_absorber(zb, vb, q, p):
    za, va = q
    on_absorber = p["ka"] * (zb - za) + p["ca"] * (vb - va)
    return -on_absorber, (va, on_absorber / p["ma"])


# ---------------------------------------------------------------------------------------------
# Cases. Amplitudes were set from a linear run on each case's own road (travel about -40..+40 mm,
# suspension force RMS about 1.4 kN, dominated by cs*v because the road reaches 15 Hz):
# stop gaps sit at 55-70 % of the linear peak travel on their side; the other amplitudes give
# the force shares printed by the generator.
# ---------------------------------------------------------------------------------------------

ABSORBER_MA, ABSORBER_F, ABSORBER_ZETA = 20.0, 3.0, 0.05
ABSORBER_KA = ABSORBER_MA * (2 * math.pi * ABSORBER_F) ** 2
ABSORBER_CA = 2 * ABSORBER_ZETA * math.sqrt(ABSORBER_KA * ABSORBER_MA)

CASES = [
    # name, law, parameters, number of internal states, in a lumped-effect library, description
    ("two_sided_stops", two_sided_stops,
     {"gc": 0.024, "kc": 6.0e6, "ge": 0.022, "ke": 4.0e6}, 0, True,
     "compression stop -kc*(-x-gc)^2 for x < -gc and rebound stop +ke*(x-ge)^2 for x > ge"),
    ("rebound_stop", rebound_stop,
     {"ge": 0.026, "ke": 1.5e7}, 0, True,
     "rebound (extension) stop +ke*(x-ge)^2 for x > ge"),
    ("free_play", free_play,
     {"b": 0.003}, 0, True,
     "spring dead band: ks*x replaced by ks*dz(x, b), i.e. F_effect = -ks*clip(x, -b, b)"),
    ("air_spring", air_spring,
     {"h": 0.16, "kappa": 1.3}, 0, True,
     "gas spring: ks*x replaced by -(ks*h/kappa)*((1 + x/h)^(-kappa) - 1)"),
    ("hysteresis", bouc_wen,
     {"kbw": 60000.0, "beta": 40000.0, "gamma": 22500.0, "n": 2}, 1, True,
     "Bouc-Wen element kbw*z, z' = v - beta*|v|*|z|^(n-1)*z - gamma*v*|z|^n, z(0) = 0"),
    ("digressive", digressive,
     {"d": 4000.0, "vk": 0.08}, 0, True,
     "damper knee: F_effect = d*clip(v, -vk, vk)"),
    ("friction", friction,
     {"F0": 150.0, "v0": 0.005}, 0, True,
     "dry friction F0*tanh(v/v0)"),
    ("cubic", cubic,
     {"k3": 2.0e7}, 0, True,
     "cubic spring k3*x^3"),
    ("control_a", no_effect, {}, 0, True, "no effect (linear truth)"),
    ("control_b", no_effect, {}, 0, True, "no effect (linear truth), another road"),
    ("out_of_library_xv", xv_damping,
     {"c2": 30000.0}, 0, False,
     "position-dependent damping c2*x*v"),
    ("out_of_library_absorber", tuned_absorber,
     {"ma": ABSORBER_MA, "ka": ABSORBER_KA, "ca": ABSORBER_CA,
      "f_tuned_hz": ABSORBER_F, "zeta": ABSORBER_ZETA}, 2, False,
     "no suspension effect; hidden tuned absorber on the body: mass ma on spring ka and damper ca, "
     "force on the body -(ka*(zb - za) + ca*(vb - va))"),
]
BODY_ATTACHMENTS = {tuned_absorber}
METHOD = "DOP853"   # explicit 8th order: the system is not stiff at these rates (see README)


def seed_of(index):
    return 100 + index


# ---------------------------------------------------------------------------------------------

def make_road(rng, t):
    f = np.geomspace(ROAD_BAND[0], ROAD_BAND[1], ROAD_SINES)
    phase = rng.uniform(0.0, 2.0 * np.pi, ROAD_SINES)
    road = np.sin(2.0 * np.pi * f[:, None] * t[None, :] + phase[:, None]).sum(axis=0)
    road *= ROAD_RMS / np.sqrt(np.mean(road ** 2))
    fade = np.where(t < FADE_IN, 0.5 * (1.0 - np.cos(np.pi * t / FADE_IN)), 1.0)
    return road * fade + 0.0   # + 0.0: no '-0' in the CSV where the fade is zero


def forces(y, law, p):
    """Suspension force pieces and body force at state y: (linear part, effect, body extra, dq)."""
    zb, zw, vb, vw = y[:4]
    q = y[4:]
    x, v = zb - zw, vb - vw
    linear = KS * x + CS * v
    if law in BODY_ATTACHMENTS:
        body_extra, dq = law(zb, vb, q, p)
        effect = 0.0
    else:
        effect, dq = law(x, v, q, p)
        body_extra = 0.0
    return linear, effect, body_extra, dq


def simulate(law, p, n_internal, road, fs, max_step_divisor=MAX_STEP_DIVISOR):
    """States at the sample times. The road is piecewise linear, so each sample interval is one
    solve_ivp call: its rate jumps only at the samples, never inside a step."""
    n = len(road)
    dt = 1.0 / fs
    y = np.zeros(4 + n_internal)
    states = np.zeros((n, y.size))

    def rhs(t, y, r0, rd):
        zb, zw, vb, vw = y[:4]
        linear, effect, body_extra, dq = forces(y, law, p)
        f_susp = linear + effect
        f_tyre = KT * (zw - (r0 + rd * t)) + CT * (vw - rd)
        return [vb, vw, (-f_susp + body_extra) / MS, (f_susp - f_tyre) / MU, *dq]

    for k in range(n - 1):
        t0, t1 = k * dt, (k + 1) * dt
        rd = (road[k + 1] - road[k]) * fs
        r0 = road[k] - rd * t0
        sol = solve_ivp(rhs, (t0, t1), y, method=METHOD, args=(r0, rd), rtol=RTOL, atol=ATOL,
                        max_step=dt / max_step_divisor)
        if not sol.success:
            raise RuntimeError(sol.message)
        y = sol.y[:, -1]
        states[k + 1] = y
    return states


def outputs(states, law, p):
    """Clean body_acc (full body force balance), travel, and the force pieces for the summary."""
    pieces = np.array([forces(y, law, p)[:3] for y in states])
    linear, effect, body_extra = pieces.T
    body_acc = (-(linear + effect) + body_extra) / MS
    travel = states[:, 0] - states[:, 1]
    return body_acc, travel, linear, effect + body_extra


def rms(a):
    return float(np.sqrt(np.mean(np.square(a))))


def time_format(fs):
    digits = max(4, int(math.ceil(math.log10(fs))) + 1)
    return "%%.%df" % digits


def run_case(index, case, seconds, fs):
    name, law, p, n_internal, _, _ = case
    rng = np.random.default_rng(seed_of(index))
    t = np.arange(int(round(seconds * fs))) / fs
    road = make_road(rng, t)
    states = simulate(law, p, n_internal, road, fs)
    body_acc, travel, linear, effect = outputs(states, law, p)
    # Noise after the road phases, from the same generator: one seed makes the whole record.
    acc_noisy = body_acc + NOISE_FRACTION * rms(body_acc) * rng.standard_normal(len(t))
    travel_noisy = travel + NOISE_FRACTION * rms(travel) * rng.standard_normal(len(t))
    stats = {
        "travel_min": float(travel.min()), "travel_max": float(travel.max()),
        "effect_force_rms": rms(effect), "linear_force_rms": rms(linear),
        "force_share": rms(effect) / rms(linear),
    }
    return t, road, acc_noisy, travel_noisy, stats


def write_csv(path, t, road, acc, travel, fs):
    row = time_format(fs) + ",%.9e,%.9e,%.9e\n"
    with open(path, "w") as out:
        out.write("t,road,body_acc,susp_travel\n")
        for r in zip(t, road, acc, travel):
            out.write(row % r)


def convergence_check(name, seconds, fs):
    index, case = next((i, c) for i, c in enumerate(CASES, 1) if c[0] == name)
    _, law, p, n_internal, _, _ = case
    t = np.arange(int(round(seconds * fs))) / fs
    road = make_road(np.random.default_rng(seed_of(index)), t)
    results = []
    for divisor in (MAX_STEP_DIVISOR, 2 * MAX_STEP_DIVISOR):
        acc, travel, _, _ = outputs(simulate(law, p, n_internal, road, fs, divisor), law, p)
        results.append((acc, travel))
    (a1, x1), (a2, x2) = results
    rel_acc = float(np.max(np.abs(a1 - a2)) / np.max(np.abs(a1)))
    rel_travel = float(np.max(np.abs(x1 - x2)) / np.max(np.abs(x1)))
    print("%s: max_step dt/%d vs dt/%d: max|diff|/max|value| body_acc %.2e, susp_travel %.2e"
          % (name, MAX_STEP_DIVISOR, 2 * MAX_STEP_DIVISOR, rel_acc, rel_travel))
    return max(rel_acc, rel_travel)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--rate", type=float, default=200.0, help="sample rate, Hz")
    ap.add_argument("--out", default=here)
    ap.add_argument("--check", metavar="CASE", nargs="+",
                    help="only compare max_step dt/%d with dt/%d for these cases (or 'all')"
                    % (MAX_STEP_DIVISOR, 2 * MAX_STEP_DIVISOR))
    args = ap.parse_args()

    if args.check:
        names = [c[0] for c in CASES] if args.check == ["all"] else args.check
        worst = max(convergence_check(n, args.seconds, args.rate) for n in names)
        raise SystemExit(0 if worst < 1e-6 else 1)

    os.makedirs(args.out, exist_ok=True)
    started = time.time()
    truth = {
        "generator": "generate.py (scipy.integrate.solve_ivp %s, rtol %g, atol %g, max_step "
                     "= sample interval / %d, one call per sample interval)"
                     % (METHOD, RTOL, ATOL, MAX_STEP_DIVISOR),
        "seconds": args.seconds, "rate_hz": args.rate, "noise_fraction": NOISE_FRACTION,
        "road": {"sines": ROAD_SINES, "band_hz": list(ROAD_BAND), "rms_m": ROAD_RMS,
                 "fade_in_s": FADE_IN, "interpolation": "piecewise linear between samples"},
        "model": {"ms": MS, "mu": MU, "ks": KS, "cs": CS, "kt": KT, "ct": CT},
        "cases": {},
    }
    for index, case in enumerate(CASES, 1):
        name, law, p, _, in_library, description = case
        t0 = time.time()
        t, road, acc, travel, stats = run_case(index, case, args.seconds, args.rate)
        write_csv(os.path.join(args.out, name + ".csv"), t, road, acc, travel, args.rate)
        truth["cases"][name] = {
            "index": index, "seed": seed_of(index), "effect": law.__name__,
            "description": description, "in_lumped_library": in_library,
            "parameters": {"ks": KS, "cs": CS, **p},
            "summary": stats,
        }
        print("%2d %-24s seed %d  travel %+.4f .. %+.4f m  effect/linear force RMS %5.1f %%"
              "  (%.0f / %.0f N)  %.1f s"
              % (index, name, seed_of(index), stats["travel_min"], stats["travel_max"],
                 100 * stats["force_share"], stats["effect_force_rms"],
                 stats["linear_force_rms"], time.time() - t0))
    with open(os.path.join(args.out, "truth.json"), "w") as out:
        json.dump(truth, out, indent=2)
        out.write("\n")
    print("wrote %d records and truth.json to %s in %.1f s"
          % (len(CASES), args.out, time.time() - started))


if __name__ == "__main__":
    main()
