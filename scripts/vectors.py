#!/usr/bin/env python3
"""Independent reference values for inoise's tests, in exact rational arithmetic.

Implements from their documented definitions (crate docs of inoise-core) the noise of
every dimension, the seeded shuffle, and the exact box mean, with Python's Fraction, and
writes tests/data/vectors.txt. The Rust tests compare against these values.
Run: python3 scripts/vectors.py > tests/data/vectors.txt"""
from fractions import Fraction as Fr
import itertools, math, random, struct, sys
from perlin_reference import P as REFERENCE, noise as java_noise

M64 = (1 << 64) - 1

def splitmix(seed):
    state = seed
    while True:
        state = (state + 0x9E3779B97F4A7C15) & M64
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
        yield z ^ (z >> 31)

def shuffled(seed):
    p = list(REFERENCE)
    rng = splitmix(seed)
    for i in range(255, 0, -1):
        j = ((next(rng) >> 32) * (i + 1)) >> 32
        p[i], p[j] = p[j], p[i]
    return p

FADES = {
    "quintic": [Fr(0), Fr(0), Fr(0), Fr(10), Fr(-15), Fr(6)],
    "cubic": [Fr(0), Fr(0), Fr(3), Fr(-2)],
}

def poly_eval(c, t):
    return sum(ck * t ** k for k, ck in enumerate(c))

def poly_mul_t(c):  # t·c(t)
    return [Fr(0)] + list(c)

def poly_integral(c, a, b):  # ∫_a^b c(t) dt
    return sum(ck * (b ** (k + 1) - a ** (k + 1)) / (k + 1) for k, ck in enumerate(c))

def grad(dim, h):
    if dim == 1:
        m = Fr(1 + (h & 7), 8)
        return (m if h & 8 == 0 else -m,)
    if dim == 2:
        return [(1, Fr(1, 2)), (-1, Fr(1, 2)), (1, Fr(-1, 2)), (-1, Fr(-1, 2)),
                (Fr(1, 2), 1), (Fr(-1, 2), 1), (Fr(1, 2), -1), (Fr(-1, 2), -1)][h & 7]
    if dim == 3:
        h &= 15
        # Perlin's grad() applied to the unit axes gives the gradient vector.
        def g(x, y, z):
            u = x if h < 8 else y
            v = y if h < 4 else (x if h in (12, 14) else z)
            return (u if h & 1 == 0 else -u) + (v if h & 2 == 0 else -v)
        return (g(1, 0, 0), g(0, 1, 0), g(0, 0, 1))
    s = [1 if h & b == 0 else -1 for b in (1, 2, 4)]
    zero = (h >> 3) & 3
    v = list(s)
    v.insert(zero, 0)
    return tuple(v)

def lattice_hash(perm, L):
    h = 0
    for l in L:
        h = perm[(h + l) % 256]
    return h

def w_and_psi(fade, s):
    """w(s), ψ(s) = s·w(s) at offset s = x − L (exact)."""
    if abs(s) >= 1:
        return Fr(0), Fr(0)
    w = 1 - poly_eval(FADES[fade], abs(s))
    return w, s * w

def noise(perm, fade, p):
    p = [Fr(x) for x in p]
    cells = [math.floor(x) for x in p]
    total = Fr(0)
    for corner in itertools.product((0, 1), repeat=len(p)):
        L = [c + d for c, d in zip(cells, corner)]
        g = grad(len(p), lattice_hash(perm, L))
        weight = Fr(1)
        for x, l in zip(p, L):
            weight *= w_and_psi(fade, x - l)[0]
        total += weight * sum(gk * (x - l) for gk, x, l in zip(g, p, L))
    return total

def axis_integrals(fade, lo, hi):
    """{L: (∫w(x−L), ∫ψ(x−L))} over [lo, hi] (exact), or point values if lo == hi."""
    f = FADES[fade]
    one_minus_f = [1 - f[0]] + [-c for c in f[1:]]
    out = {}
    if lo == hi:
        c = math.floor(lo)
        for L in (c, c + 1):
            out[L] = w_and_psi(fade, lo - L)
        return out
    for L in range(math.floor(lo) - 1, math.floor(hi) + 2):
        W = PSI = Fr(0)
        # Right half: s = x − L in [0, 1], w = 1 − f(s), ψ = s − s f(s).
        a, b = max(lo - L, Fr(0)), min(hi - L, Fr(1))
        if b > a:
            W += poly_integral(one_minus_f, a, b)
            PSI += poly_integral(poly_mul_t(one_minus_f), a, b)
        # Left half: s in [−1, 0], with u = s + 1 in [0, 1]: w = f(u), ψ = (u − 1) f(u).
        a, b = max(lo - L + 1, Fr(0)), min(hi - L + 1, Fr(1))
        if b > a:
            W += poly_integral(f, a, b)
            PSI += poly_integral(poly_mul_t(f), a, b) - poly_integral(f, a, b)
        if W or PSI:
            out[L] = (W, PSI)
    return out

def box_mean(perm, fade, lo, hi):
    lo = [Fr(x) for x in lo]
    hi = [Fr(x) for x in hi]
    axes = []
    for a, b in zip(lo, hi):
        a, b = min(a, b), max(a, b)
        ints = axis_integrals(fade, a, b)
        width = b - a if b > a else Fr(1)
        axes.append({L: (W / width, S / width) for L, (W, S) in ints.items()})
    d = len(lo)
    total = Fr(0)
    for Ls in itertools.product(*[sorted(ax) for ax in axes]):
        g = grad(d, lattice_hash(perm, Ls))
        for k in range(d):
            term = g[k] * axes[k][Ls[k]][1]
            for e in range(d):
                if e != k:
                    term *= axes[e][Ls[e]][0]
            total += term
    return total

def hexf(x):
    return float(x).hex()

def main():
    rng = random.Random(20011)
    fields = [("improved", REFERENCE, "quintic"), ("classic", REFERENCE, "cubic"),
              ("seeded42", shuffled(42), "quintic"), ("seeded0", shuffled(0), "quintic")]
    out = sys.stdout
    out.write("# generated by scripts/vectors.py; values are exact rationals rounded to f64\n")
    out.write("# perm <seed> <first 16 entries of the shuffled table>\n")
    for seed in (0, 42, 2**64 - 1):
        out.write("perm %d %s\n" % (seed, " ".join(map(str, shuffled(seed)[:16]))))
    out.write("# java <x> <y> <z> <ImprovedNoise in double arithmetic>\n")
    for _ in range(200):
        p = [rng.uniform(-1000, 1000) for _ in range(3)]
        out.write("java %s\n" % " ".join(map(repr, p + [java_noise(*p)])))
    out.write("# java32 <x> <y> <z> <ImprovedNoise in double arithmetic at the f32-rounded point>\n")
    for _ in range(100):
        p = [struct.unpack("f", struct.pack("f", rng.uniform(-1000, 1000)))[0] for _ in range(3)]
        out.write("java32 %s\n" % " ".join(map(repr, p + [java_noise(*p)])))
    out.write("# noise <field> <dim> <coords...> <value>\n")
    for name, perm, fade in fields:
        for dim in (1, 2, 3, 4):
            for _ in range(25):
                p = [rng.uniform(-300, 300) for _ in range(dim)]
                out.write("noise %s %d %s %s\n" % (name, dim, " ".join(map(repr, p)), repr(float(noise(perm, fade, p)))))
    out.write("# mean <field> <dim> <lo...> <hi...> <value>\n")
    cases = []
    for dim in (1, 2, 3, 4):
        for _ in range({1: 40, 2: 30, 3: 15, 4: 6}[dim]):
            lo = [rng.uniform(-30, 30) for _ in range(dim)]
            hi = [x + rng.choice([rng.uniform(0, 0.6), rng.uniform(0, 2.5), 1e-7, 0.0]) for x in lo]
            cases.append((lo, hi))
    # Far boxes, exact as given (coordinates with few fraction bits there).
    cases += [([1e15 + 0.125, 0.5], [1e15 + 2.375, 0.75]), ([2.0**53 + 2, -0.25], [2.0**53 + 6, 0.5]),
              ([-1e15 - 1.5, 3.0, 7.25], [-1e15 + 0.25, 3.5, 7.5]), ([0.999999999, -1e-9], [1.000000001, 1e-9])]
    for name, perm, fade in fields[:3]:
        for lo, hi in cases:
            v = box_mean(perm, fade, lo, hi)
            out.write("mean %s %d %s %s %s\n" % (name, len(lo), " ".join(map(repr, lo)), " ".join(map(repr, hi)), repr(float(v))))

if __name__ == "__main__":
    main()
