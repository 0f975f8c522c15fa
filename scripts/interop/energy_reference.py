"""An independent Python integration of the energy the monitor must report: eq. 6.2 power
from measured voltage and current (mechanical part U I - I^2 R only when positive, Joule
part I^2 R always), trapezoidal rule over the sample stamps, power linear between samples
at window edges. Written from the thesis and the .msg documentation, not from the Rust."""


def drawn_power(u, i, r):
    joule = i * i * r
    return max(u * i - joule, 0.0) + joule


class Reference:
    def __init__(self, resistance_of):
        self.resistance_of = resistance_of
        self.t = []       # stamps [s]
        self.p = []       # total power [W]
        self.per_motor = {}
        self.last_p = {}

    def add(self, t, names, u, i):
        total = 0.0
        for n, uk, ik in zip(names, u, i):
            pk = drawn_power(uk, ik, self.resistance_of(n))
            if n in self.last_p:
                self.per_motor[n] += 0.5 * (self.last_p[n] + pk) * (t - self.t[-1])
            else:
                self.per_motor[n] = 0.0
            self.last_p[n] = pk
            total += pk
        self.t.append(t)
        self.p.append(total)

    def energy_until(self, t):
        """Integral of the total power from the first sample to t."""
        e = 0.0
        for k in range(1, len(self.t)):
            t0, t1, p0, p1 = self.t[k - 1], self.t[k], self.p[k - 1], self.p[k]
            if t >= t1:
                e += 0.5 * (p0 + p1) * (t1 - t0)
            elif t > t0:
                dt = t - t0
                e += p0 * dt + 0.5 * (p1 - p0) / (t1 - t0) * dt * dt
                break
            else:
                break
        return e

    def window(self, start, end):
        return self.energy_until(end) - self.energy_until(start)
