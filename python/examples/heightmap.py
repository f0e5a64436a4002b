"""The README's heightmap example: python examples/heightmap.py [OUT.png] (needs Pillow)."""

import sys

import numpy as np
from PIL import Image

import inoise

fbm = inoise.Fbm(inoise.Perlin.improved(), 8, 2.0, 0.5)
# 768 x 512 texels of 1/128 cell: each value the exact mean of 8-octave fBm over its texel.
height, grad = fbm.ifbm_grid_deriv((0.0, 0.0), 1 / 128, (512, 768), dtype=np.float32)
level = (height - height.min()) / (height.max() - height.min())
shade = np.clip(0.75 + 0.06 * (grad[..., 1] - grad[..., 0]), 0, 1)  # lit from the top left
rgb = np.stack([0.35 + 0.6 * level, 0.3 + 0.55 * level, 0.25 + 0.35 * level], -1) * shade[..., None]
Image.fromarray((255 * rgb).astype(np.uint8)).save(sys.argv[1] if len(sys.argv) > 1 else "heightmap.png")
