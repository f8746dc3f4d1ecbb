# Generates examples/data/quarter-car-bump-stop.csv: an independent (numpy RK4) simulation of the
# ref. 004 quarter car with a hidden compression bump stop, 1 % white measurement noise.
import os
import numpy as np
rng = np.random.default_rng(4)
fs, T = 100.0, 8.0
t = np.arange(int(T * fs)) / fs
f = np.geomspace(0.5, 15.0, 60)
road = np.sum(np.sin(2 * np.pi * f[:, None] * t[None, :] + rng.uniform(0, 2 * np.pi, (60, 1))), axis=0)
road *= 0.015 / np.sqrt(np.mean(road ** 2))
ms, mu, ks, cs, kt, ct = 395.0, 38.0, 29300.0, 3000.0, 290000.0, 3100.0
gap, k, p = 0.012, 4.0e7, 2.0
def u(i, a):
    # The road on sample interval i at fraction a in [0, 1]: each step knows the segment it
    # integrates, so a stage at the interval's end keeps that segment's slope (a time computed
    # as t[n] + s h may land 1 ulp either side of the next sample).
    i = min(i, len(t) - 2)
    return road[i] + a * (road[i + 1] - road[i]), (road[i + 1] - road[i]) * fs
def stop(x):
    return -k * (-x - gap) ** p if x < -gap else 0.0
def rhs(i, a, y):
    zb, zw, vb, vw = y
    r, rd = u(i, a)
    x, v = zb - zw, vb - vw
    fs_ = ks * x + cs * v + stop(x)
    ft = kt * (zw - r) + ct * (vw - rd)
    return [vb, vw, -fs_ / ms, (fs_ - ft) / mu]
# Classic RK4 at 1/20 of the sample interval (independent of the sprung solver).
h, sub = 1.0 / fs / 20, 20
y = np.zeros(4)
ys = [y.copy()]
for n in range(len(t) - 1):
    for s_ in range(sub):
        a0, am, a1 = s_ / sub, (s_ + 0.5) / sub, (s_ + 1.0) / sub
        k1 = np.array(rhs(n, a0, y)); k2 = np.array(rhs(n, am, y + h / 2 * k1))
        k3 = np.array(rhs(n, am, y + h / 2 * k2)); k4 = np.array(rhs(n, a1, y + h * k3))
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    ys.append(y.copy())
Y = np.array(ys).T
zb, zw, vb, vw = Y
acc = np.array([rhs(n, 0.0, yy)[2] for n, yy in enumerate(Y.T)])
travel = zb - zw
acc_n = acc + 0.01 * np.sqrt(np.mean(acc ** 2)) * rng.standard_normal(len(t))
tr_n = travel + 0.01 * np.sqrt(np.mean(travel ** 2)) * rng.standard_normal(len(t))
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), 'quarter-car-bump-stop.csv'), 'w') as out:
    out.write('t,road,body_acc,susp_travel\n')
    for row in zip(t, road, acc_n, tr_n):
        out.write('%.4f,%.6e,%.6e,%.6e\n' % row)
print('travel min', travel.min(), 'max', travel.max())
