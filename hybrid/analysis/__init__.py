"""Analysis: pure functions on records (arrays in, numbers with intervals out); they know no
solver, so every stage above may judge a record with them (a run judges its own settling).

  rao               the harmonic fit of a regular run, the cross-spectral RAO of an irregular one
  settling          when a regular run has its answer, and what kind (settled, beating, growing)
  grid_convergence  observed order, Richardson's estimate and the GCI of a CFD answer
  impacts           impact statistics of wall-pressure histories
  extremes          statistics of stationary records and most probable maxima, with intervals
"""
