"""Figures: how each figure is drawn, from arrays and records (matplotlib, Agg); no solver.

  plots      RAO curves, time histories, radiation kernels, tank runs
  pictures   the VOF sections of a coupled run: animations, frames, wall pressures
  sea_plots  a sea state's spectra, statistics and extremes
"""
