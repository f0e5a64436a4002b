"""The README's heightmap example: python examples/heightmap.py [OUT.png] (needs Pillow)."""

import sys

import numpy as np
from PIL import Image

import inoise

fbm = inoise.Fbm(inoise.Perlin.improved(), 8, 2.0, 0.5)
# 576 x 384 texels of 1/48 cell: each value the exact mean of the fBm over its texel.
h, grad = fbm.ifbm_grid_deriv((0.0, 0.0), 1 / 48, (384, 576), dtype=np.float32)
h = (h - h.min()) / np.ptp(h)  # heights in [0, 1]
shade = np.where(h > 0.45, np.clip(1 + 0.05 * (grad[..., 1] - grad[..., 0]), 0.5, 1.3), 1)  # lit from top left
stops = [0, 0.45, 0.47, 0.6, 0.78, 1]  # deep and shallow water, sand, grass, rock, snow
ramp = [[20, 40, 90], [60, 120, 180], [200, 190, 140], [70, 130, 50], [120, 110, 100], [250, 250, 255]]
rgb = np.stack([np.interp(h, stops, [c[k] for c in ramp]) for k in range(3)], -1) * shade[..., None]
Image.fromarray(np.clip(rgb, 0, 255).astype(np.uint8)).save(sys.argv[1] if len(sys.argv) > 1 else "heightmap.png")
