# Generates examples/data/quarter-car-body-acc.csv: the body acceleration of the ref. 004
# linear quarter car driven by a known band-limited road (40 sines, 1-12 Hz, random phases,
# 8 mm RMS, faded in and out over 1 s), from an independent numpy RK4 simulation. The road is
# saved as a column the spec does not read, so a test can compare the reconstruction with it.
import os
import numpy as np
rng = np.random.default_rng(2)
fs, n = 100.0, 2048
t = np.arange(n) / fs
f = np.geomspace(1.0, 12.0, 40)
road = np.sum(np.sin(2 * np.pi * f[:, None] * t[None, :] + rng.uniform(0, 2 * np.pi, (40, 1))), axis=0)
fade = np.minimum(1.0, np.minimum(t, t[-1] - t) / 1.0)
road *= 0.5 - 0.5 * np.cos(np.pi * fade)
road *= 0.008 / np.sqrt(np.mean(road ** 2))
ms, mu, ks, cs, kt, ct = 395.0, 38.0, 29300.0, 3000.0, 290000.0, 3100.0
def u(i, a):
    # The road on sample interval i at fraction a in [0, 1]: each step knows the segment it
    # integrates, so a stage at the interval's end keeps that segment's slope (a time computed
    # as t[k] + s h may land 1 ulp either side of the next sample).
    i = min(i, n - 2)
    return road[i] + a * (road[i + 1] - road[i]), (road[i + 1] - road[i]) * fs
def rhs(i, a, y):
    zb, zw, vb, vw = y
    r, rd = u(i, a)
    fs_ = ks * (zb - zw) + cs * (vb - vw)
    ft = kt * (zw - r) + ct * (vw - rd)
    return np.array([vb, vw, -fs_ / ms, (fs_ - ft) / mu])
# Classic RK4 at 1/20 of the sample interval (independent of the sprung solver).
h, sub = 1.0 / fs / 20, 20
y = np.zeros(4)
ys = [y.copy()]
for k in range(n - 1):
    for s_ in range(sub):
        a0, am, a1 = s_ / sub, (s_ + 0.5) / sub, (s_ + 1.0) / sub
        k1 = rhs(k, a0, y); k2 = rhs(k, am, y + h / 2 * k1)
        k3 = rhs(k, am, y + h / 2 * k2); k4 = rhs(k, a1, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    ys.append(y.copy())
acc = np.array([rhs(k, 0.0, yy)[2] for k, yy in enumerate(ys)])
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), 'quarter-car-body-acc.csv'), 'w') as out:
    out.write('t,road,body_acc\n')
    for row in zip(t, road, acc):
        out.write('%.4f,%.6e,%.6e\n' % row)
print('road rms %.4f m, body_acc rms %.3f m/s^2' % (np.sqrt(np.mean(road ** 2)), np.sqrt(np.mean(acc ** 2))))
