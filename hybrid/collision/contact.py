"""The bulb crushing the foam of the struck ship's side.

Loading (the penetration beyond the deepest crush so far): the foam crushes at its strength
over the bulb's section at the side, F = sigma pi r(delta)^2 with r^2 = min(2 R delta, r_max^2)
for a paraboloid nose of tip radius R. Unloading and reloading below the deepest crush delta_p:
elastic, F = max(0, F(delta_p) - k_e (delta_p - delta)), so that the contact is lost when the
ships separate by F(delta_p) / k_e and regained when they close again. kind "elastic": the
loading curve both ways (a conservative contact, for the energy test).
"""
from __future__ import annotations

import math

from .case import Bulb


class FoamContact:
    def __init__(self, bulb: Bulb, kind="foam"):
        if kind not in ("foam", "elastic"):
            raise ValueError(f"contact kind must be 'foam' or 'elastic', got {kind!r}")
        self.bulb, self.kind = bulb, kind
        self.deepest = 0.0                  # m, delta_p

    def crushing_force(self, delta):
        if delta <= 0.0:
            return 0.0
        b = self.bulb
        return b.crushing_strength * math.pi * min(2.0 * b.nose_radius * delta, b.radius**2)

    def force(self, delta):
        if self.kind == "elastic" or delta >= self.deepest:
            return self.crushing_force(delta)
        return max(0.0, self.crushing_force(self.deepest) - self.bulb.unloading_stiffness * (self.deepest - delta))

    def accept(self, delta):
        """After an accepted integration step: the deepest crush so far."""
        if self.kind == "foam":
            self.deepest = max(self.deepest, delta)
