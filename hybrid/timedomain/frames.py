"""Pictures of a coupled run's VOF sections, kept while it runs: the liquid volume fraction of each
section with the ship's motion at that instant.

Kept: the last `keep` frames, one every `interval` seconds (what an animation of the settled
motion shows), and the frames a report carries: the instant of the largest heel of the sections
(roll in beam seas, pitch in head seas) and, for each section, that of its own largest wall
pressure (the largest sub-step peak of its pressure probes). Written to the run's HDF5 group "frames" at each flush, so
a run that stops part way keeps the frames it had.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass
class Frame:
    t: float                         # s
    x: np.ndarray                    # (6,) ship motion, m and rad
    heel: float                      # rad, of the sections (ship roll, or -pitch in head seas)
    c: list                          # per VOF section, (n0, n1) liquid volume fraction (float32)
    pressure: np.ndarray             # Pa, the probes' sub-step peak of the row (all tanks, run order)


@dataclass(frozen=True)
class SectionInfo:
    name: str
    breadth: float                   # m, in the section's plane
    height: float
    fill_depth: float
    plane: str
    pressure_probes: np.ndarray      # (k, 2) m, tank coordinates
    first_probe: int                 # index of its first probe among all the run's probes


class Frames:
    def __init__(self, sections, interval, keep):
        if not (interval > 0 and keep >= 1):
            raise ValueError(f"frames: interval {interval} s and keep {keep} must be > 0")
        self.sections, self.interval, self.keep = list(sections), float(interval), int(keep)
        self.recent = deque(maxlen=self.keep)
        self.largest_heel: Frame | None = None
        self.largest_pressure = [None] * len(self.sections)      # per section: Frame of its own largest
        self._next = 0.0

    @classmethod
    def for_run(cls, tanks, omega, per_period, periods=3):
        """per_period frames a wave period, the last `periods` periods kept, of the run's VOF tanks."""
        sections, first = [], 0
        for tk in tanks:
            n = len(tk.pressure_names)
            if tk.kind == "vof":
                t = tk.tank
                sections.append(SectionInfo(tk.name, t.breadth, t.height, t.fill_depth, tk.plane,
                                            np.array(t.pressure_probes), first))
            first += n
        period = 2 * math.pi / omega
        return cls(sections, period / per_period, per_period * periods)

    def add(self, t, x, tanks, peak):
        vof = [tk for tk in tanks if tk.kind == "vof"]
        if not vof:
            return
        heel = float((vof[0].J @ np.asarray(x, float))[2])
        frame = None

        def make():
            return Frame(float(t), np.array(x, float), heel, [tk.tank.vof.c.astype(np.float32) for tk in vof],
                         np.array(peak, float))
        if t >= self._next - 1e-9 * self.interval:
            frame = make()
            self.recent.append(frame)
            # the next nominal time after t (no drift of the phase, and no loop over skipped times)
            self._next = (math.floor(t / self.interval + 1e-9) + 1) * self.interval
        if self.largest_heel is None or abs(heel) > abs(self.largest_heel.heel):
            frame = frame or make()
            self.largest_heel = frame
        for k, info in enumerate(self.sections):
            mine = slice(info.first_probe, info.first_probe + len(info.pressure_probes))
            best = self.largest_pressure[k]
            if len(info.pressure_probes) and (best is None or np.max(peak[mine]) > np.max(best.pressure[mine])):
                frame = frame or make()
                self.largest_pressure[k] = frame

    def write(self, h5):
        """The frames into the HDF5 group "frames" (replacing what an earlier flush wrote)."""
        if "frames" in h5:
            del h5["frames"]
        if not self.sections:
            return
        g = h5.create_group("frames")
        g.attrs["sections"] = ",".join(s.name for s in self.sections)
        g.attrs["interval_s"] = self.interval
        by_section = [(f"largest_pressure_{s.name}", [f]) for s, f in zip(self.sections, self.largest_pressure)]
        for key, frames in (("recent", list(self.recent)), ("largest_heel", [self.largest_heel]), *by_section):
            frames = [f for f in frames if f is not None]
            if not frames:
                continue
            sub = g.create_group(key)
            sub.create_dataset("t", data=[f.t for f in frames]).attrs["units"] = "s"
            sub.create_dataset("x", data=np.array([f.x for f in frames])).attrs["units"] = "m | rad"
            sub.create_dataset("heel", data=[f.heel for f in frames]).attrs["units"] = "rad"
            for k, s in enumerate(self.sections):
                d = sub.create_dataset(f"c_{s.name}", data=np.array([f.c[k] for f in frames]), compression="gzip")
                d.attrs["units"] = "1 (liquid volume fraction, [horizontal, up] cells)"
            if frames[0].pressure.size:
                sub.create_dataset("pressure_max", data=np.array([f.pressure for f in frames])).attrs["units"] = "Pa"
