#!/usr/bin/env python3
"""Draws docs/wavelets.svg for docs/MATH.md: the per-axis weight w and wavelet psi of one
lattice point (quintic and cubic fades), and which lattice points an interval's mean sees.
Run: python3 scripts/math_figure.py > docs/wavelets.svg"""

def quintic(t): return t * t * t * (t * (t * 6 - 15) + 10)
def cubic(t): return t * t * (3 - 2 * t)

W, H = 720, 300
out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="12">' % (W, H),
       '<rect width="100%" height="100%" fill="white"/>']

def panel(x0, y0, w, h, xr, yr, curves, title):
    sx = lambda x: x0 + (x - xr[0]) / (xr[1] - xr[0]) * w
    sy = lambda y: y0 + h - (y - yr[0]) / (yr[1] - yr[0]) * h
    out.append('<text x="%g" y="%g" font-weight="bold">%s</text>' % (x0, y0 - 8, title))
    out.append('<line x1="%g" y1="%g" x2="%g" y2="%g" stroke="#999"/>' % (sx(xr[0]), sy(0), sx(xr[1]), sy(0)))
    out.append('<line x1="%g" y1="%g" x2="%g" y2="%g" stroke="#999"/>' % (sx(0), sy(yr[0]), sx(0), sy(yr[1])))
    for x in (-1, 1):
        out.append('<text x="%g" y="%g" text-anchor="middle">%d</text>' % (sx(x), sy(0) + 14, x))
    for f, colour, dash, label, ly in curves:
        pts = " ".join("%.1f,%.1f" % (sx(x), sy(f(x))) for x in [xr[0] + i * (xr[1] - xr[0]) / 200 for i in range(201)])
        out.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="2" stroke-dasharray="%s"/>' % (pts, colour, dash))
        out.append('<text x="%g" y="%g" fill="%s">%s</text>' % (x0 + w - 120, y0 + ly, colour, label))

def w_of(fade): return lambda s: (1 - fade(abs(s))) if abs(s) <= 1 else 0.0
def psi_of(fade): return lambda s: s * w_of(fade)(s)

panel(30, 40, 300, 200, (-1.2, 1.2), (-0.35, 1.05), [
    (w_of(quintic), "#1f5fbf", "", "w(s), quintic", 20), (w_of(cubic), "#1f5fbf", "5,4", "w(s), cubic", 36),
    (psi_of(quintic), "#c0392b", "", "ψ(s) = s·w(s), quintic", 52), (psi_of(cubic), "#c0392b", "5,4", "ψ(s), cubic", 68)],
    "One lattice point's weight and wavelet")

# Right panel: lattice points near an interval [a, b]; supports of edge vs interior points.
x0, y0, w = 380, 40, 320
a, b, lo, hi = 0.35, 6.6, -1, 8
sx = lambda x: x0 + (x - lo) / (hi - lo) * w
out.append('<text x="%g" y="%g" font-weight="bold">Which lattice points an interval sees</text>' % (x0, y0 - 8))
out.append('<rect x="%g" y="%g" width="%g" height="14" fill="#f3d37a"/>' % (sx(a), y0 + 6, sx(b) - sx(a)))
out.append('<text x="%g" y="%g">box [a, b]</text>' % (sx(a) + 4, y0 + 17))
for i, L in enumerate(range(lo + 1, hi)):
    y = y0 + 40 + i * 20
    edge = L - 1 < a or L + 1 > b
    inside = L + 1 > a and L - 1 < b
    colour = "#c0392b" if (edge and inside) else ("#1f5fbf" if inside else "#bbb")
    out.append('<line x1="%g" y1="%g" x2="%g" y2="%g" stroke="%s" stroke-width="4"/>' % (sx(L - 1), y, sx(L + 1), y, colour))
    out.append('<circle cx="%g" cy="%g" r="3" fill="black"/>' % (sx(L), y))
    out.append('<text x="%g" y="%g">L=%d</text>' % (x0 + w + 4, y + 4, L))
out.append('<text x="%g" y="%g" fill="#c0392b">support cut by an end: Ŵ partial, Ψ̂ ≠ 0</text>' % (x0, H - 40))
out.append('<text x="%g" y="%g" fill="#1f5fbf">support inside: Ŵ = 1/width, Ψ̂ = 0</text>' % (x0, H - 24))
out.append('</svg>')
print("\n".join(out))
