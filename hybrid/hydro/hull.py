"""Parametric hull: a stadium waterplane, wall sides, flat bottom, quarter-circle bilge.

The waterplane is a parallel midbody of length L - B closed by semicircles of radius B/2.
The surface is swept from the waterline curve: every point is P(u) - d n(u) at depth z,
P on the waterline, n its outward normal, (d, z) running down the wall, round the bilge
and in along the bottom to the centreline (d = B/2). The lid is swept the same way from
the same waterline vertices (on the wall-sided part, just below the waterline, on a row of
hull vertices), so it closes the hull exactly, curved ends included (capytaine's
generate_lid() leaves a staircase gap there).

Only the quarter x >= 0, y >= 0 is meshed; the two mirror planes give the rest.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

SPANDREL_CENTROID = (5.0 / 6.0 - np.pi / 4.0) / (1.0 - np.pi / 4.0)   # of the bilge cut, in radii from the wall


@dataclass(frozen=True)
class StadiumHull:
    length: float
    beam: float
    draught: float
    bilge_radius: float

    def __post_init__(self):
        for name in ("length", "beam", "draught"):
            if not getattr(self, name) > 0:
                raise ValueError(f"hull {name} must be > 0 m (got {getattr(self, name)})")
        if self.length < self.beam:
            raise ValueError(f"hull length ({self.length} m) must be at least the beam ({self.beam} m) "
                             "for a stadium waterplane")
        if not 0 <= self.bilge_radius <= min(self.draught, self.beam / 2):
            raise ValueError(f"bilge_radius must be in [0, min(draught, beam/2)] m (got {self.bilge_radius})")

    @property
    def end_radius(self):
        return self.beam / 2

    @property
    def midbody(self):
        return self.length - self.beam

    def waterplane_area(self):
        return self.midbody * self.beam + np.pi * self.end_radius**2

    def volume(self):
        """Exact displaced volume (Pappus for the bilge cut round the semicircular ends)."""
        r, R = self.bilge_radius, self.end_radius
        cut = (1 - np.pi / 4) * r**2
        return self.draught * self.waterplane_area() - cut * (
            2 * self.midbody + 2 * np.pi * (R - SPANDREL_CENTROID * r))

    @classmethod
    def with_displacement(cls, length, beam, draught, volume, panel_size=None):
        """The hull whose bilge radius gives the displaced volume (m^3).

        With panel_size, the volume of the panel mesh is matched (what the BEM solves for),
        not that of the exact surface: polygonal ends and bilge hold less water.
        """
        def vol(r):
            h = cls(length, beam, draught, r)
            return h.volume() if panel_size is None else h.mesh_volume(panel_size)
        r_max = min(draught, beam / 2)
        full, least = vol(0.0), vol(r_max)
        if not least <= volume <= full:
            raise ValueError(f"displacement {volume} m^3 is not reachable with a bilge radius in [0, {r_max}] m: "
                             f"volumes go from {least:.1f} to {full:.1f} m^3")
        r = brentq(lambda r: vol(r) - volume, 0.0, r_max, xtol=1e-8)
        return cls(length, beam, draught, r)

    # ------------------------------------------------------------ geometry
    def _waterline(self, panel_size):
        """Quarter waterline from (0, B/2) to (L/2, 0): points and outward normals."""
        R, half_mid = self.end_radius, self.midbody / 2
        n_mid = max(1, int(np.ceil(half_mid / panel_size))) if half_mid > 0 else 0
        n_arc = max(4, int(np.ceil(0.5 * np.pi * R / panel_size)))
        xs = np.linspace(0.0, half_mid, n_mid + 1)[:-1] if n_mid else np.zeros(0)
        pts = [np.column_stack([xs, np.full_like(xs, R)])]
        nrm = [np.tile([0.0, 1.0], (xs.size, 1))]
        phi = np.linspace(0.5 * np.pi, 0.0, n_arc + 1)
        pts.append(np.column_stack([half_mid + R * np.cos(phi), R * np.sin(phi)]))
        nrm.append(np.column_stack([np.cos(phi), np.sin(phi)]))
        return np.vstack(pts), np.vstack(nrm)

    def _profile(self, panel_size, lid_depth=0.0):
        """(d, z) down the wall, round the bilge, in along the bottom to d = B/2; with a
        vertex row at z = -lid_depth, so that a lid there closes the hull exactly."""
        r, T, R = self.bilge_radius, self.draught, self.end_radius
        wall = T - r
        nw = max(1, int(np.ceil(wall / panel_size)))
        d = [np.zeros(nw + 1)]
        z = [np.linspace(0.0, -wall, nw + 1)]
        if 0 < lid_depth < z[0][1] * -1:
            z[0] = np.insert(z[0], 1, -lid_depth)
            d[0] = np.zeros(nw + 2)
        if r > 0:
            nb = max(3, int(np.ceil(0.5 * np.pi * r / panel_size)))
            th = np.linspace(0.0, 0.5 * np.pi, nb + 1)[1:]
            d.append(r * (1 - np.cos(th)))
            z.append(-wall - r * np.sin(th))
        nbot = max(1, int(np.ceil((R - r) / panel_size)))
        d.append(np.linspace(r, R, nbot + 1)[1:])
        z.append(np.full(nbot, -T))
        return np.concatenate(d), np.concatenate(z)

    @staticmethod
    def _sweep(wl, nrm, d, z):
        """Vertices and quad faces of the surface P(u) - d n(u) at depth z."""
        nu, nv = wl.shape[0], d.size
        xy = wl[:, None, :] - d[None, :, None] * nrm[:, None, :]
        verts = np.concatenate([xy, np.broadcast_to(z[None, :, None], (nu, nv, 1))], axis=2).reshape(-1, 3)
        idx = np.arange(nu * nv).reshape(nu, nv)
        # ordered so that the normal points out of the body, into the water
        faces = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]], axis=-1).reshape(-1, 4)
        return verts, faces

    def quarter_arrays(self, panel_size, lid_depth=0.0):
        """(hull vertices, hull faces, lid vertices, lid faces) of the quarter x, y >= 0."""
        if not panel_size > 0:
            raise ValueError(f"panel_size must be > 0 m (got {panel_size})")
        if lid_depth < 0 or (lid_depth > 0 and lid_depth >= min(panel_size, self.draught - self.bilge_radius)):
            raise ValueError(f"lid_depth must be in [0, min(panel_size, draught - bilge_radius)) m "
                             f"(got {lid_depth})")
        wl, nrm = self._waterline(panel_size)
        d, z = self._profile(panel_size, lid_depth)
        hv, hf = self._sweep(wl, nrm, d, z)
        nl = max(1, int(np.ceil(self.end_radius / panel_size)))
        dl = np.linspace(0.0, self.end_radius, nl + 1)
        lv, lf = self._sweep(wl, nrm, dl, np.full_like(dl, -lid_depth))
        return hv, hf, lv, lf

    def mesh_volume(self, panel_size):
        """Displaced volume of the panel mesh: sum of z_c (vector area)_z over the faces."""
        hv, hf, _, _ = self.quarter_arrays(panel_size)
        q = hv[hf]                                            # (n_faces, 4, 3)
        area = 0.5 * np.cross(q[:, 2] - q[:, 0], q[:, 3] - q[:, 1])
        return 4.0 * float(np.sum(q[:, :, 2].mean(axis=1) * area[:, 2]))   # > 0: normals point out

    def meshes(self, panel_size, lid=True, lid_depth=0.0):
        """Capytaine hull and lid meshes with both mirror symmetries (lid None if lid=False).

        lid_depth: the lid's depth below the waterline (m). A lid exactly at z = 0 put a
        spurious broad hump into the FPSO's B33 near 1.5 rad/s (and B44 above 1.5); at
        0.5 m (0.15 of the panel size), on a vertex row of the hull, the curves are smooth.
        """
        import capytaine as cpt

        hv, hf, lv, lf = self.quarter_arrays(panel_size, lid_depth if lid else 0.0)
        quarter = cpt.Mesh(hv, hf, name="hull_quarter")
        hull = cpt.ReflectionSymmetricMesh(cpt.ReflectionSymmetricMesh(quarter, plane="xOz"),
                                           plane="yOz", name="hull")
        if not lid:
            return hull, None
        lq = cpt.Mesh(lv, lf, name="lid_quarter")
        lid_mesh = cpt.ReflectionSymmetricMesh(cpt.ReflectionSymmetricMesh(lq, plane="xOz"),
                                               plane="yOz", name="lid")
        return hull, lid_mesh
